etank_add_test(tank_test
  SOURCES energy_tank_test.cpp task_energy_test.cpp passivity_monitor_test.cpp tank_variants_test.cpp
    tank_ports_test.cpp gate_shaping_test.cpp tank_fields_test.cpp recharge_test.cpp
  LIBS etank_tank)
etank_add_test(tank_property_test
  SOURCES tank_property_test.cpp recharge_property_test.cpp
  LIBS etank_tank rapidcheck)
# The tick's fail-closed contract: faults at random ticks, the latch, noexcept (static checks).
etank_add_test(tank_fault_test
  SOURCES tank_fault_test.cpp
  LIBS etank_tank rapidcheck)
etank_add_test(tank_theory_test
  SOURCES exactness_test.cpp pbc_theorem_test.cpp
  LIBS etank_tank)
# Replaces global operator new to count allocations: a binary of its own so no other test is affected.
etank_add_test(tank_allocation_test
  SOURCES allocation_test.cpp ../support/allocation_counter.cpp
  LIBS etank_tank)
# The largest outflow over any window of N intervals (what an energy budget bounds).
etank_add_test(tank_window_test
  SOURCES energy_window_test.cpp
  LIBS etank_tank rapidcheck)
