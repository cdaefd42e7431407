add_library(etank_tank
  energy_tank.cpp
  task_energy.cpp
  tank_mode.cpp
  passivity_monitor.cpp
  energy_books.cpp
  gate_shaping.cpp
  multi_port_tank.cpp)
target_link_libraries(etank_tank PRIVATE etank_warnings)
etank_library(etank_tank COMPONENT tank)
