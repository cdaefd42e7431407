add_library(etank_tank
  energy_tank.cpp
  task_energy.cpp
  tank_mode.cpp
  passivity_monitor.cpp)
target_link_libraries(etank_tank PRIVATE etank_warnings)
etank_library(etank_tank COMPONENT tank)
