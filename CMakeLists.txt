cmake_minimum_required(VERSION 3.25)
project(etank VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ETANK_WITH_SIM "Build the MuJoCo layer (sim/, envs/, wrappers/)" ON)
option(ETANK_WITH_RL "Build the libtorch learner (rl/)" ON)
option(ETANK_BUILD_TESTS "Build the test suite" ON)
option(ETANK_BUILD_BENCH "Build the Google Benchmark benchmarks" ON)
option(ETANK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ETANK_WERROR "Treat warnings as errors" OFF)

add_library(etank_warnings INTERFACE)
target_compile_options(etank_warnings INTERFACE -Wall -Wextra)
# GCC 12 reports -Wrestrict inside libstdc++ for ordinary `"literal" + std::string` (GCC bug 105329):
# a false positive that -Werror would turn into a broken build.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(etank_warnings INTERFACE -Wno-restrict)
endif()
if(ETANK_WERROR)
  target_compile_options(etank_warnings INTERFACE -Werror)
endif()
if(ETANK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the MJCF assets are found at run time (overridable with ETANK_ASSETS).
set(ETANK_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(src)
if(ETANK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ETANK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
