# Fuzz targets, for one of two engines (ETANK_FUZZ_ENGINE):
#   libfuzzer (default): clang only. Configure a separate build with
#     CC=clang CXX=clang++ cmake -S . -B build/fuzz -DETANK_BUILD_FUZZERS=ON
#   The top-level CMakeLists instruments every etank library with -fsanitize=fuzzer-no-link,address,undefined;
#   only the targets below link libFuzzer's main.
#   afl: AFL++, with GCC, which can build libtorch's headers in C++20 where clang cannot. Configure with
#   fuzz/afl.cmake, which adds this directory and the coverage instrumentation (see there):
#     cmake -S . -B build/afl -DCMAKE_PROJECT_etank_INCLUDE=$PWD/fuzz/afl.cmake \
#       -DETANK_SANITIZE=ON -DETANK_BUILD_TESTS=OFF -DETANK_BUILD_BENCH=OFF
#   ETANK_SANITIZE adds ASan + UBSan; the targets link AFL++'s libAFLDriver.a, which runs the same
#   LLVMFuzzerTestOneInput under afl-fuzz (persistent mode).
# Sources are named from this file's directory: fuzz/afl.cmake include()s it into the top-level directory.
# scripts/fuzz does both. The harnesses (*_harness.hpp) are shared with
# tests/reliability/fuzz_regression_test.cpp, which replays fuzz/corpus/ and fuzz/regressions/ in the
# ordinary test suite.
set(ETANK_FUZZ_ENGINE libfuzzer CACHE STRING "Fuzzing engine for fuzz/: libfuzzer (clang) or afl (AFL++ driver)")
set_property(CACHE ETANK_FUZZ_ENGINE PROPERTY STRINGS libfuzzer afl)
if(ETANK_FUZZ_ENGINE STREQUAL "libfuzzer")
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ETANK_FUZZ_ENGINE=libfuzzer needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  set(etank_fuzz_engine_link -fsanitize=fuzzer)
elseif(ETANK_FUZZ_ENGINE STREQUAL "afl")
  set(ETANK_AFL_LIB_DIR /usr/lib/afl CACHE PATH "AFL++'s libAFLDriver.a and afl-compiler-rt.o")
  if(NOT EXISTS "${ETANK_AFL_LIB_DIR}/libAFLDriver.a")
    message(FATAL_ERROR "ETANK_FUZZ_ENGINE=afl: ${ETANK_AFL_LIB_DIR}/libAFLDriver.a not found (apt-get install afl++)")
  endif()
  set(etank_fuzz_engine_link "${ETANK_AFL_LIB_DIR}/libAFLDriver.a")
  if(ETANK_AFL_TRACE_PC)  # fuzz/afl.cmake: GCC's trace-pc coverage, fed to AFL++'s runtime
    add_library(etank_afl_trace_pc OBJECT ${CMAKE_CURRENT_LIST_DIR}/afl_trace_pc.cpp)
    list(APPEND etank_fuzz_engine_link etank_afl_trace_pc "${ETANK_AFL_LIB_DIR}/afl-compiler-rt.o")
  elseif(NOT CMAKE_CXX_COMPILER MATCHES "afl-")
    message(FATAL_ERROR "ETANK_FUZZ_ENGINE=afl: configure through fuzz/afl.cmake (coverage instrumentation)")
  endif()
else()
  message(FATAL_ERROR "ETANK_FUZZ_ENGINE must be libfuzzer or afl, not '${ETANK_FUZZ_ENGINE}'")
endif()

function(etank_add_fuzzer name source)
  add_executable(${name} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/${source})
  target_link_libraries(${name} PRIVATE ${ARGN} etank_warnings)
  if(ETANK_FUZZ_ENGINE STREQUAL "libfuzzer")
    target_link_options(${name} PRIVATE ${etank_fuzz_engine_link})
  else()
    target_link_libraries(${name} PRIVATE ${etank_fuzz_engine_link})
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()

etank_add_fuzzer(fuzz_train_config train_config_fuzzer.cpp etank_config)
if(TARGET etank_sim)
  etank_add_fuzzer(fuzz_force_field force_field_fuzzer.cpp etank_wrappers)
endif()
if(TARGET etank_experiments AND TARGET etank_sim)
  etank_add_fuzzer(fuzz_policy_spec policy_spec_fuzzer.cpp etank_experiments etank_stack)
endif()
if(TARGET etank_rl)
  etank_add_fuzzer(fuzz_checkpoint checkpoint_fuzzer.cpp etank_rl etank_config)
endif()
