# libFuzzer targets (clang only): configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -DETANK_BUILD_FUZZERS=ON
# (scripts/fuzz does this). The top-level CMakeLists instruments every etank library with
# -fsanitize=fuzzer-no-link,address,undefined; only the targets below link libFuzzer's main.
# The harnesses (*_harness.hpp) are shared with tests/reliability/fuzz_regression_test.cpp, which replays
# fuzz/corpus/ and fuzz/regressions/ in the ordinary test suite.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ETANK_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++")
endif()

function(etank_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} etank_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()

etank_add_fuzzer(fuzz_train_config train_config_fuzzer.cpp etank_config)
if(TARGET etank_sim)
  etank_add_fuzzer(fuzz_force_field force_field_fuzzer.cpp etank_sim)
endif()
if(TARGET etank_experiments AND TARGET etank_sim)
  etank_add_fuzzer(fuzz_policy_spec policy_spec_fuzzer.cpp etank_experiments etank_sim)
endif()
if(TARGET etank_rl)
  etank_add_fuzzer(fuzz_checkpoint checkpoint_fuzzer.cpp etank_rl etank_config)
endif()
