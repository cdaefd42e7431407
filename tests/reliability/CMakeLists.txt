# Reliability: malformed inputs end to end, kill -9 during training, and the fuzz corpora replayed.
if(TARGET etank_rl AND TARGET etank_sim)
  etank_add_test(bad_input_test
    SOURCES bad_input_test.cpp
    LIBS etank_rl etank_stack etank_config)
  add_dependencies(bad_input_test etank)
  etank_use_torch_pch(bad_input_test)
endif()
if(TARGET etank_rl AND TARGET etank_sim)
  etank_add_test(crash_resume_test
    SOURCES crash_resume_test.cpp
    LIBS etank_rl etank_stack etank_config)
  add_dependencies(crash_resume_test etank)
  etank_use_torch_pch(crash_resume_test)
endif()
if(TARGET etank_rl AND TARGET etank_experiments)
  etank_add_test(fuzz_regression_test
    SOURCES fuzz_regression_test.cpp
    LIBS etank_rl etank_experiments etank_stack etank_config)
  target_include_directories(fuzz_regression_test PRIVATE ${PROJECT_SOURCE_DIR})
  etank_use_torch_pch(fuzz_regression_test)
  # The checkpoint loader under blind seeded mutation for a given time (scripts/fuzz), where libFuzzer
  # cannot be built: not a test, a tool.
  add_executable(checkpoint_mutation_fuzzer ${PROJECT_SOURCE_DIR}/fuzz/checkpoint_mutation_driver.cpp)
  target_include_directories(checkpoint_mutation_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(checkpoint_mutation_fuzzer PRIVATE etank_rl etank_config etank_warnings)
  etank_use_torch_pch(checkpoint_mutation_fuzzer)
endif()
if(TARGET etank_experiments AND TARGET etank_sim)
  etank_add_test(numerical_guard_test
    SOURCES numerical_guard_test.cpp
    LIBS etank_experiments etank_stack)
endif()
# The faults a lab cluster throws at a long study: a full disk, stop signals arriving together, two writers on
# one directory, a damaged newest checkpoint, a replay buffer larger than the memory (the Slurm ones, a requeue
# and a lost node, are in tests/slurm).
if(TARGET etank_rl AND TARGET etank_experiments)
  etank_add_test(reliability_faults_test
    SOURCES stop_signal_test.cpp disk_full_test.cpp run_state_test.cpp
    LIBS etank_rl etank_experiments etank_stack etank_config)
  add_dependencies(reliability_faults_test etank)
  etank_use_torch_pch(reliability_faults_test)
endif()
