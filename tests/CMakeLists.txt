find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(nlohmann_json REQUIRED)
include(GoogleTest)

# The main of test binaries that run MuJoCo or torch: it initialises the process as the CLI does.
add_library(etank_test_main STATIC support/test_main.cpp)
target_link_libraries(etank_test_main PUBLIC etank_runtime GTest::gtest PRIVATE etank_warnings)

# The source tree's and the etank binary's paths (support/test_paths.hpp says why they are a generated file).
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp" CONTENT
"#include \"support/test_paths.hpp\"
namespace etank::test {
const char* source_dir() { return \"${PROJECT_SOURCE_DIR}\"; }
const char* etank_binary() { return \"$<TARGET_FILE:etank>\"; }
}  // namespace etank::test
")
add_library(etank_test_paths STATIC "${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp")
target_include_directories(etank_test_paths PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

# etank_add_test(NAME SOURCES... LIBS ... [LONG]): one gtest binary. It is one CTest test: a test process
# that links libtorch takes ~1 s to start (~3 s under ASan), more than most of our tests take to run, so one
# process per binary instead of one per test case saves most of the suite's time. LONG binaries (minutes per
# case) have each case discovered as its own CTest test, started first, so that their cases run in parallel.
function(etank_add_test name)
  cmake_parse_arguments(ARG "LONG" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(ARG_LIBS MATCHES "etank_(sim|envs|wrappers|stack|rl|experiments|runtime)")
    set(test_main etank_test_main)
  else()
    set(test_main GTest::gtest_main)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} ${test_main} GTest::gtest etank_test_paths etank_warnings)
  if(ARG_LONG)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "ETANK_ASSETS=${ETANK_ASSET_DIR}" COST 1000)
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "ETANK_ASSETS=${ETANK_ASSET_DIR}")
  endif()
endfunction()

add_subdirectory(layering)
add_subdirectory(tank)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(scripts)
if(TARGET etank_experiments)
  add_subdirectory(experiments)
  add_subdirectory(readme)
  if(TARGET etank_rl)
    add_subdirectory(slurm)
  endif()
endif()
if(TARGET etank_sim)
  add_subdirectory(sim)
  add_subdirectory(door)
  add_subdirectory(envs)
endif()
if(TARGET etank_rl)
  add_subdirectory(rl)
  if(TARGET etank_stack)
    add_subdirectory(runtime)
  endif()
endif()
add_subdirectory(reliability)
if(TARGET etank_render)
  add_subdirectory(render)
endif()
