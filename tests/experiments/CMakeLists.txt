etank_add_test(plot_test
  SOURCES plot_test.cpp
  LIBS etank_experiments)
etank_add_test(jobs_test
  SOURCES jobs_test.cpp
  LIBS etank_experiments)
