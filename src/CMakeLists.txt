# One library per folder, each linking only the layers below it (ARCHITECTURE.md draws the order; the
# layering test in tests/ checks every #include against it):
#   etank_core (interfaces) · etank_tank (the energy tank, dependency-free) · etank_io · etank_config · etank_runtime
#   etank_sim → etank_envs, etank_wrappers → etank_stack;  etank_sim → etank_render (offscreen frames, videos);  etank_policies;  etank_rl_data → etank_rl
#   etank_experiments → the `etank` CLI
add_subdirectory(core)
add_subdirectory(tank)
add_subdirectory(io)
add_subdirectory(config)
add_subdirectory(runtime)
if(ETANK_WITH_SIM)
  add_subdirectory(sim)
  add_subdirectory(render)
  add_subdirectory(envs)
  add_subdirectory(wrappers)
  add_subdirectory(stack)
endif()
add_subdirectory(policies)
if(ETANK_WITH_RL)
  add_subdirectory(rl)
endif()
add_subdirectory(experiments)
add_subdirectory(cli)
