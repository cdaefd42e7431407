# etank_runtime: what the program owning the process sets once (MuJoCo handlers, thread pools) and what every
# result records about the platform (build, BLAS kernel, threads). Used by the CLI, the Python module and test mains.
find_package(mujoco REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)

# The commit is read at every build (not only at configure time), and the header rewritten only when it changes.
set(etank_build_info_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(etank_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${etank_build_info_dir}/runtime/build_info.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${etank_build_info_dir}/runtime/build_info.hpp
  COMMENT "" VERBATIM)

add_library(etank_runtime blas.cpp process.cpp platform.cpp interrupt.cpp memory.cpp)
add_dependencies(etank_runtime etank_build_info)
target_include_directories(etank_runtime PRIVATE ${etank_build_info_dir})
target_compile_definitions(etank_runtime PRIVATE ETANK_VERSION_STRING="${PROJECT_VERSION}"
                                                 ETANK_BUILD_TYPE_STRING="${CMAKE_BUILD_TYPE}")
target_link_libraries(etank_runtime PUBLIC etank_io nlohmann_json::nlohmann_json
                                    PRIVATE mujoco::mujoco fmt::fmt ${CMAKE_DL_LIBS} etank_warnings)
if(ETANK_WITH_RL)
  target_link_libraries(etank_runtime PRIVATE ${TORCH_LIBRARIES})
  target_compile_definitions(etank_runtime PRIVATE ETANK_HAVE_TORCH)
endif()
etank_library(etank_runtime COMPONENT sim)
