etank_add_test(cli_test
  SOURCES cli_test.cpp
  LIBS etank_io etank_tank)
add_dependencies(cli_test etank)
etank_add_test(cli_help_test
  SOURCES help_test.cpp
  LIBS etank_io etank_tank)
add_dependencies(cli_help_test etank)
if(TARGET etank_sim)
  etank_add_test(task_energy_cli_test
    SOURCES task_energy_cli_test.cpp
    LIBS etank_io nlohmann_json::nlohmann_json)
  add_dependencies(task_energy_cli_test etank)
  etank_add_test(plot_cli_test
    SOURCES plot_cli_test.cpp
    LIBS etank_io)
  add_dependencies(plot_cli_test etank)
endif()
if(TARGET etank_rl AND TARGET etank_sim)
  etank_add_test(bench_learner_cli_test
    SOURCES bench_learner_cli_test.cpp
    LIBS etank_io)
  add_dependencies(bench_learner_cli_test etank)
endif()
