etank_add_test(rl_sac_test
  SOURCES sac_reference_test.cpp
  LIBS etank_rl)
etank_use_torch_pch(rl_sac_test)
# Torch-free parts: configuration, replay buffer, normalisation.
etank_add_test(rl_config_test
  SOURCES config_test.cpp buffer_test.cpp
  LIBS etank_config etank_rl_data)
etank_add_test(rl_unit_test
  SOURCES learner_test.cpp checkpoint_test.cpp trainer_test.cpp trainer_guard_test.cpp epoch_stats_test.cpp
          evaluation_replay_test.cpp
  LIBS etank_rl)
etank_use_torch_pch(rl_unit_test)
if(TARGET etank_sim)
  etank_add_test(rl_train_cli_test
    SOURCES train_cli_test.cpp
    LIBS etank_io etank_rl)
  add_dependencies(rl_train_cli_test etank)
  etank_use_torch_pch(rl_train_cli_test)
endif()
if(TARGET etank_sim)
  etank_add_test(rl_learning_test LONG
    SOURCES learning_test.cpp
    LIBS etank_rl etank_stack)
endif()
etank_add_test(rl_fused_test
  SOURCES fused_learner_test.cpp
  LIBS etank_rl)
etank_use_torch_pch(rl_fused_test)
# Replaces malloc and its family to count allocations: a binary of its own so no other test is affected. Not
# under sanitizers: ASan owns malloc there, and a second definition crashed the binary (SegFault in 0.4 s).
if(NOT ETANK_SANITIZE)
  etank_add_test(rl_fused_allocation_test
    SOURCES fused_allocation_test.cpp ../support/heap_counter.cpp
    LIBS etank_rl)
  etank_use_torch_pch(rl_fused_allocation_test)
endif()
