find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
set(ETANK_CLI_SOURCES
  main.cpp
  tank_command.cpp
  bench_command.cpp
  reproduce_pendulum_command.cpp
  reproduce_door_command.cpp
  reproduce_budget_command.cpp
  task_energy_command.cpp
  evaluate_command.cpp
  film_command.cpp
  plot_command.cpp
  env_options.cpp
  plugin_options.cpp
  launcher_options.cpp
  status_command.cpp
  report_command.cpp
  sweep_command.cpp
  study_task_command.cpp)
add_executable(etank ${ETANK_CLI_SOURCES})
target_compile_definitions(etank PRIVATE ETANK_VERSION="${PROJECT_VERSION}")
# On the one file that needs them: an absolute path on every file's command line would make each a ccache miss
# in another checkout (CI's clean clone).
set_source_files_properties(reproduce_pendulum_command.cpp reproduce_budget_command.cpp PROPERTIES COMPILE_DEFINITIONS
  "ETANK_CONFIG_DIR=\"${PROJECT_SOURCE_DIR}/configs\";ETANK_INSTALLED_CONFIGS_FROM_BIN=\"${ETANK_BIN_TO_DATA}/configs\"")
target_link_libraries(etank PRIVATE etank_tank etank_io etank_runtime etank_envs etank_experiments CLI11::CLI11 fmt::fmt etank_warnings)
# `etank train` needs the libtorch learner.
if(TARGET etank_rl)
  target_sources(etank PRIVATE train_command.cpp budget_flags.cpp bench_learner_command.cpp replay_evaluations_command.cpp)
  target_link_libraries(etank PRIVATE etank_rl etank_config)
  target_compile_definitions(etank PRIVATE ETANK_HAVE_RL)
endif()
install(TARGETS etank RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
