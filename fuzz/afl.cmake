# The AFL++ fuzz build, without a change to the top-level CMakeLists.txt (which adds fuzz/ only with
# ETANK_BUILD_FUZZERS, and then with clang-only flags). Pass this file as the project's include hook:
#   cmake -S . -B build/afl -DCMAKE_PROJECT_etank_INCLUDE=$PWD/fuzz/afl.cmake \
#     -DETANK_SANITIZE=ON -DETANK_BUILD_TESTS=OFF -DETANK_BUILD_BENCH=OFF
# CMake includes it right after project(etank). It instruments every etank target for coverage and defers
# fuzz/CMakeLists.txt to the end of the top-level file, when etank_rl and the other libraries exist,
# with ETANK_FUZZ_ENGINE=afl. scripts/fuzz uses it.
# Instrumentation: with CXX=afl-g++-fast (or afl-clang-fast++) the AFL++ compiler wrapper does it. With a
# plain compiler (the default: Debian 12's afl-g++-fast refuses its own GCC, see fuzz/afl_trace_pc.cpp),
# GCC's -fsanitize-coverage=trace-pc, fed to AFL++'s runtime by fuzz/afl_trace_pc.cpp.
if(ETANK_BUILD_FUZZERS)
  message(FATAL_ERROR "fuzz/afl.cmake adds fuzz/ itself: configure with ETANK_BUILD_FUZZERS=OFF")
endif()
set(ETANK_FUZZ_ENGINE afl CACHE STRING "Fuzzing engine for fuzz/: libfuzzer (clang) or afl (AFL++ driver)" FORCE)
if(CMAKE_CXX_COMPILER MATCHES "afl-")
  set(ETANK_AFL_TRACE_PC OFF)
else()
  set(ETANK_AFL_TRACE_PC ON)
  add_compile_options(-fsanitize-coverage=trace-pc)
endif()
# A deferred call may not add a subdirectory, so fuzz/CMakeLists.txt is included (its targets land in the
# top-level binary directory: build/afl/fuzz_checkpoint). The call's arguments are expanded when it runs.
cmake_language(DEFER DIRECTORY "${CMAKE_SOURCE_DIR}" CALL include "${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt")
