# etank_stack: the one place environments are composed (task + wrappers) from an EnvConfig or a training config.
find_package(fmt REQUIRED)
add_library(etank_stack registry.cpp)
target_link_libraries(etank_stack PUBLIC etank_envs etank_wrappers etank_config PRIVATE fmt::fmt etank_warnings)
etank_library(etank_stack COMPONENT sim)
