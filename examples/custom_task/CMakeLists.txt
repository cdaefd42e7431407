# A downstream project: a task of its own (reacher.xml and its reward in reacher_task.cpp) for the stock etank CLI,
# built as a plugin against the installed etank. Not part of etank's build; scripts/check-install builds and
# runs it against an installed etank:
#   cmake -S examples/custom_task -B build/custom_task -DCMAKE_PREFIX_PATH=<etank prefix>
#   cmake --build build/custom_task
#   etank --plugin build/custom_task/libreacher_task.so evaluate --env reacher --policy random --out eval
#   etank --plugin build/custom_task/libreacher_task.so task-energy --env reacher --episodes 5 --out energy
#   etank --plugin build/custom_task/libreacher_task.so train --config examples/custom_task/reacher.yaml --out run
cmake_minimum_required(VERSION 3.20)
project(etank_custom_task_example LANGUAGES CXX)

# COMPONENTS sim: etank::envs (the task registry, MujocoEnv) and MuJoCo, found for us.
find_package(etank 0.2 CONFIG REQUIRED COMPONENTS sim)

# MODULE: a library to be loaded (dlopen), not linked. It links etank::envs, which the etank binary has loaded
# already, so the plugin registers into that binary's registry.
add_library(reacher_task MODULE reacher_task.cpp)
target_link_libraries(reacher_task PRIVATE etank::envs)
# The plugin finds its model where this project keeps it; an installed plugin would point at its install path.
target_compile_definitions(reacher_task PRIVATE REACHER_MJCF="${CMAKE_CURRENT_SOURCE_DIR}/reacher.xml")
target_compile_options(reacher_task PRIVATE -Wall -Wextra)
