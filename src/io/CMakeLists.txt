find_package(fmt REQUIRED)
add_library(etank_io
  atomic_file.cpp
  output_dir.cpp
  csv.cpp
  install_location.cpp
  directory_lock.cpp)
target_link_libraries(etank_io PUBLIC fmt::fmt PRIVATE ${CMAKE_DL_LIBS} etank_warnings)
etank_library(etank_io COMPONENT sim)
