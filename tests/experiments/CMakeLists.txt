etank_add_test(plot_test
  SOURCES plot_test.cpp
  LIBS etank_experiments)
