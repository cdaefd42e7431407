# etank_sim: MuJoCo ownership and the base environment (sim/), the tasks and their registry (envs/), the
# agent-step wrappers (wrappers/) and the torch-free scripted policies (rl/scripted_policies).
find_package(mujoco REQUIRED)
# Debian's libmujoco-dev exports /usr/include/libqhull_r/ as an include directory without depending on the
# qhull headers (MuJoCo's public headers do not need them); CMake refuses non-existent imported paths, so
# keep only the directories that exist.
get_target_property(etank_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
if(etank_mujoco_includes)
  set(etank_mujoco_existing_includes "")
  foreach(dir IN LISTS etank_mujoco_includes)
    if(EXISTS "${dir}")
      list(APPEND etank_mujoco_existing_includes "${dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${etank_mujoco_existing_includes}")
endif()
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
  ${PROJECT_SOURCE_DIR}/src/rl/scripted_policies.cpp)
# Tasks added later list their files here, e.g. ${PROJECT_SOURCE_DIR}/src/envs/door.cpp (issue 6).
target_sources(etank_sim PRIVATE joint_velocity_transducer.cpp ${PROJECT_SOURCE_DIR}/src/envs/door.cpp
                                 ${PROJECT_SOURCE_DIR}/src/envs/door_expert.cpp)
target_include_directories(etank_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(etank_sim PRIVATE ETANK_ASSET_DIR="${ETANK_ASSET_DIR}")
target_link_libraries(etank_sim PUBLIC etank_tank etank_io mujoco::mujoco fmt::fmt PRIVATE etank_warnings)
