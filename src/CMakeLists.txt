# Libraries, from the dependency-free heart outwards:
#   etank_tank  — pure C++ energy tank (no MuJoCo, no torch): usable alone in a robot controller
#   etank_io    — config, CSV/JSON output, atomic files
#   etank_sim   — MuJoCo ownership, transducers, environments, wrappers, scripted policies
#   etank_rl    — libtorch learner (SAC, gSDE, buffers, checkpoints, TorchScript policies)
#   etank_experiments — the paper's studies
add_subdirectory(tank)
add_subdirectory(io)
add_subdirectory(config)
add_subdirectory(runtime)
if(ETANK_WITH_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
if(ETANK_WITH_RL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rl/CMakeLists.txt)
  add_subdirectory(rl)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/experiments/CMakeLists.txt)
  add_subdirectory(experiments)
endif()
add_subdirectory(cli)
