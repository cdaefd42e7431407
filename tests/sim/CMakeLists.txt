etank_add_test(sim_test
  SOURCES pendulum_test.cpp energy_accounting_test.cpp tank_modes_test.cpp passivity_test.cpp
    rollout_test.cpp model_test.cpp tank_ports_env_test.cpp tank_fault_env_test.cpp power_penalty_test.cpp
  LIBS etank_stack etank_experiments)
etank_add_test(evaluate_cli_test
  SOURCES evaluate_cli_test.cpp
  LIBS etank_io)
add_dependencies(evaluate_cli_test etank)
# Replaces global operator new to count allocations: a binary of its own so no other test is affected.
etank_add_test(sim_allocation_test
  SOURCES step_allocation_test.cpp ../support/allocation_counter.cpp
  LIBS etank_stack)
