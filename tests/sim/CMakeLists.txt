etank_add_test(sim_test
  SOURCES pendulum_test.cpp
  LIBS etank_sim)
