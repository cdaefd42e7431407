# etank_experiments: the paper's studies and the pieces they share (rollouts, policies by name, figures).
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(etank_experiments
  jobs.cpp
  run_metrics.cpp
  command_output.cpp
  study_plan.cpp
  study_files.cpp
  study_identity.cpp
  study_status.cpp
  task_runner.cpp
  local_launcher.cpp
  slurm_launcher.cpp
  sweep_study.cpp
  sweep_report.cpp
  pendulum_report.cpp
  pendulum_study.cpp
  pendulum_profiles.cpp
  pendulum_claims.cpp
  budget_profiles.cpp
  budget_study.cpp
  budget_report.cpp
  plot.cpp
  steps_plot.cpp)
target_link_libraries(etank_experiments PUBLIC etank_tank etank_io etank_runtime fmt::fmt nlohmann_json::nlohmann_json PRIVATE etank_warnings)
# Rollouts, policies by name and the Door study (Fig. 5) need the simulator.
if(TARGET etank_sim)
  target_sources(etank_experiments PRIVATE rollout.cpp rollout_files.cpp policy_factory.cpp)
  target_sources(etank_experiments PRIVATE door_study.cpp door_report.cpp rollout_video.cpp paired_video.cpp study_video.cpp)
  target_link_libraries(etank_experiments PUBLIC etank_stack etank_policies etank_render)
endif()
# Trained SAC runs and TorchScript modules as policies.
if(TARGET etank_rl)
  target_link_libraries(etank_experiments PUBLIC etank_rl)
  target_compile_definitions(etank_experiments PRIVATE ETANK_HAVE_RL)
endif()
if(TARGET etank_rl)
  etank_library(etank_experiments COMPONENT rl)
else()
  etank_library(etank_experiments COMPONENT sim)
endif()
