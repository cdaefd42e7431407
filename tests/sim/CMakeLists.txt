etank_add_test(sim_test
  SOURCES pendulum_test.cpp energy_accounting_test.cpp tank_modes_test.cpp passivity_test.cpp
  LIBS etank_sim etank_experiments)
