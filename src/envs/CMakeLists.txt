# etank_envs: one file per task beside its MJCF in assets/, the task list, and the Door's scripted expert.
find_package(fmt REQUIRED)
add_library(etank_envs
  pendulum.cpp
  door.cpp
  door_robosuite.cpp
  door_expert.cpp
  cheetah.cpp
  tasks.cpp)
target_link_libraries(etank_envs PUBLIC etank_sim PRIVATE etank_warnings)
etank_library(etank_envs COMPONENT sim)
