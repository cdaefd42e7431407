etank_add_test(cli_test
  SOURCES cli_test.cpp
  LIBS etank_io)
add_dependencies(cli_test etank)
