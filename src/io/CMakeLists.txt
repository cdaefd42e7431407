find_package(fmt REQUIRED)
add_library(etank_io
  atomic_file.cpp
  output_dir.cpp
  csv.cpp)
target_include_directories(etank_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(etank_io PUBLIC fmt::fmt PRIVATE etank_warnings)
