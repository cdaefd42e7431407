etank_add_test(plot_test
  SOURCES plot_test.cpp
  LIBS etank_experiments)
etank_add_test(jobs_test
  SOURCES jobs_test.cpp
  LIBS etank_experiments)
if(TARGET etank_rl)
  # The whole Pendulum study on the smoke profile (a few seconds of training per run).
  etank_add_test(pendulum_study_test
    SOURCES pendulum_study_test.cpp
    LIBS etank_io nlohmann_json::nlohmann_json)
  add_dependencies(pendulum_study_test etank)
endif()
etank_add_test(study_plan_test
  SOURCES study_plan_test.cpp
  LIBS etank_experiments)
etank_add_test(pendulum_claims_test
  SOURCES pendulum_claims_test.cpp
  LIBS etank_experiments)
etank_add_test(budget_plan_test
  SOURCES budget_plan_test.cpp
  LIBS etank_experiments)
if(TARGET etank_rl)
  # The energy-budget study on the smoke profile (seconds of training per run) and its bad input.
  etank_add_test(budget_study_test
    SOURCES budget_study_test.cpp
    LIBS etank_config nlohmann_json::nlohmann_json)
  add_dependencies(budget_study_test etank)
endif()
