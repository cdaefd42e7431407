# etank_sim: MuJoCo ownership and the base environment (sim/), the tasks and their registry (envs/), the
# agent-step wrappers (wrappers/) and the torch-free scripted policies (rl/scripted_policies).
find_package(fmt REQUIRED)
add_library(etank_sim
  model.cpp
  transducer.cpp
  mujoco_env.cpp
  ${PROJECT_SOURCE_DIR}/src/envs/pendulum.cpp
  ${PROJECT_SOURCE_DIR}/src/envs/registry.cpp
  ${PROJECT_SOURCE_DIR}/src/wrappers/time_limit.cpp
  ${PROJECT_SOURCE_DIR}/src/wrappers/extended_termination.cpp
  ${PROJECT_SOURCE_DIR}/src/wrappers/extended_state.cpp
  ${PROJECT_SOURCE_DIR}/src/wrappers/force_field.cpp
  ${PROJECT_SOURCE_DIR}/src/wrappers/periodic_force_field.cpp
  ${PROJECT_SOURCE_DIR}/src/wrappers/force_text.cpp
  ${PROJECT_SOURCE_DIR}/src/rl/scripted_policies.cpp)
# Tasks added later list their files here, e.g. ${PROJECT_SOURCE_DIR}/src/envs/door.cpp (issue 6).
target_sources(etank_sim PRIVATE joint_velocity_transducer.cpp ${PROJECT_SOURCE_DIR}/src/envs/door.cpp
                                 ${PROJECT_SOURCE_DIR}/src/envs/door_expert.cpp)
target_include_directories(etank_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(etank_sim PRIVATE ETANK_ASSET_DIR="${ETANK_ASSET_DIR}")
target_link_libraries(etank_sim PUBLIC etank_tank etank_io etank_config mujoco::mujoco fmt::fmt PRIVATE etank_warnings)
