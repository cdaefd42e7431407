cmake_minimum_required(VERSION 3.25)
project(etank VERSION 0.2.0 LANGUAGES CXX)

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
option(ETANK_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; instruments every library)" OFF)
option(ETANK_PRECOMPILE_TORCH "Precompile <torch/torch.h> once for the learner and its tests" ON)
option(ETANK_BUILD_PYTHON "Build the Python module (python/) when Python 3 and pybind11 are found" ON)
# Shared libraries: what the installed package ships (SONAME libetank_<folder>.so.<major>.<minor>) and what the
# Python module links. The tests and the CLI link the same libraries through the build tree's RPATH.
option(BUILD_SHARED_LIBS "Build the etank libraries as shared libraries" ON)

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
# Debug information names directories relative to the source root: with -g, ccache hashes the compiler's
# working directory unless a prefix map relocates it (ccache manual, "Compiling in different directories"),
# so without this a clean clone elsewhere (CI's) recompiles every file of the Debug/sanitizer build.
add_compile_options($<$<CONFIG:Debug,RelWithDebInfo>:-fdebug-prefix-map=${CMAKE_SOURCE_DIR}=.>)
if(ETANK_BUILD_FUZZERS)
  # Coverage feedback for libFuzzer in every etank library; the fuzz targets add -fsanitize=fuzzer (main).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# MuJoCo, found once here (the runtime installs its handlers; sim/ simulates with it).
find_package(mujoco REQUIRED)
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_GLOBAL TRUE)
include(cmake/etank-mujoco-includes.cmake)  # drops the include directory Debian's package lacks

# libtorch, found once here: its imported targets are directory-local unless promoted, and the runtime, learner,
# tests and benchmarks all link them.
if(ETANK_WITH_RL)
  find_package(Torch REQUIRED)
  foreach(torch_target torch torch_cpu torch_library torch_cpu_library c10)
    if(TARGET ${torch_target})
      set_target_properties(${torch_target} PROPERTIES IMPORTED_GLOBAL TRUE)
    endif()
  endforeach()
endif()

# Where the MJCF assets are found at run time (overridable with ETANK_ASSETS): next to the installed
# libraries (<prefix>/share/etank/assets, see cmake/EtankInstall.cmake), else the source tree's.
set(ETANK_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")
include(cmake/EtankInstall.cmake)

# Before any add_subdirectory: add_test() is ignored in directories processed before enable_testing()
# (python/ registers its pytest files as CTest tests).
if(ETANK_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(src)
if(ETANK_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ETANK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ETANK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ETANK_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
etank_install_package()
