find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# etank_add_test(NAME SOURCES... LIBS ...): one gtest binary, its tests discovered into CTest.
function(etank_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main etank_warnings)
  target_compile_definitions(${name} PRIVATE ETANK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              ETANK_BINARY="$<TARGET_FILE:etank>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "ETANK_ASSETS=${ETANK_ASSET_DIR}")
endfunction()

add_subdirectory(tank)
add_subdirectory(cli)
if(TARGET etank_experiments)
  add_subdirectory(experiments)
endif()
if(TARGET etank_sim)
  add_subdirectory(sim)
endif()
