# The tasks beyond the paper's two (the Pendulum's and the Door's tests live in sim/ and door/).
etank_add_test(envs_test
  SOURCES cheetah_env_test.cpp cheetah_config_test.cpp
  LIBS etank_stack)
# Replaces global operator new to count allocations: a binary of its own so no other test is affected.
etank_add_test(envs_allocation_test
  SOURCES cheetah_allocation_test.cpp ../support/allocation_counter.cpp
  LIBS etank_stack)
etank_add_test(envs_cli_test
  SOURCES cheetah_cli_test.cpp
  LIBS etank_io)
add_dependencies(envs_cli_test etank)
if(TARGET etank_rl)
  etank_add_test(envs_train_cli_test
    SOURCES cheetah_train_cli_test.cpp
    LIBS etank_io)
  add_dependencies(envs_train_cli_test etank)
endif()
