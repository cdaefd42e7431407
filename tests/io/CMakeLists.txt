etank_add_test(io_test
  SOURCES atomic_file_test.cpp install_location_test.cpp
  LIBS etank_io)
