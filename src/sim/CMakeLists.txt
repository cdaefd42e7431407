# etank_sim: MuJoCo ownership, asset lookup, transducers and the base environment that runs the one loop.
find_package(fmt REQUIRED)
add_library(etank_sim
  model.cpp
  transducer.cpp
  joint_velocity_transducer.cpp
  robosuite_joint_velocity.cpp
  mujoco_env.cpp
  mujoco_env_checks.cpp)
# The installed assets are found relative to the installed library; the source tree's are the build tree's.
# On model.cpp alone: an absolute path on a file's command line makes it a ccache miss in every other checkout.
set_source_files_properties(model.cpp PROPERTIES COMPILE_DEFINITIONS
  "ETANK_ASSET_DIR=\"${ETANK_ASSET_DIR}\";ETANK_INSTALLED_ASSETS_FROM_LIB=\"${ETANK_LIB_TO_DATA}/assets\"")
target_link_libraries(etank_sim PUBLIC etank_core etank_tank etank_io mujoco::mujoco fmt::fmt PRIVATE etank_warnings)
etank_library(etank_sim COMPONENT sim)
