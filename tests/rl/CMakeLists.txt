etank_add_test(rl_sac_test
  SOURCES sac_reference_test.cpp
  LIBS etank_rl)
