# etank_wrappers: one agent-step behaviour each — tank modes, force fields, time limit.
find_package(fmt REQUIRED)
add_library(etank_wrappers
  time_limit.cpp
  extended_termination.cpp
  extended_state.cpp
  force_text.cpp
  force_field.cpp
  periodic_force_field.cpp
  power_penalty.cpp)
target_link_libraries(etank_wrappers PUBLIC etank_sim PRIVATE fmt::fmt etank_warnings)
etank_library(etank_wrappers COMPONENT sim)
