# Debian's libmujoco-dev exports /usr/include/libqhull_r/ as an include directory without depending on the
# qhull headers (MuJoCo's public headers do not need them); CMake refuses non-existent imported paths, so keep
# only the directories that exist. Used by etank's own build and by its installed package config.
if(TARGET mujoco::mujoco)
  get_target_property(_etank_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  if(_etank_mujoco_includes)
    set(_etank_mujoco_existing_includes "")
    foreach(_etank_dir IN LISTS _etank_mujoco_includes)
      if(EXISTS "${_etank_dir}")
        list(APPEND _etank_mujoco_existing_includes "${_etank_dir}")
      endif()
    endforeach()
    set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_etank_mujoco_existing_includes}")
  endif()
endif()
