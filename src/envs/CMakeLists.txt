# etank_envs: one file per task beside its MJCF in assets/, the task registry (built-in tasks, tasks registered
# from outside, task plugins), and the Door's scripted expert.
find_package(fmt REQUIRED)
add_library(etank_envs
  pendulum.cpp
  door.cpp
  door_robosuite.cpp
  door_expert.cpp
  cheetah.cpp
  tasks.cpp
  task_registry.cpp
  task_plugin.cpp)
target_link_libraries(etank_envs PUBLIC etank_sim PRIVATE ${CMAKE_DL_LIBS} etank_warnings)
etank_library(etank_envs COMPONENT sim)
