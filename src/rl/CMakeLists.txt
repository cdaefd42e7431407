find_package(Torch REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
# Torch's imported targets are local to this directory; tests and benchmarks link etank_rl from elsewhere.
foreach(torch_target torch torch_cpu torch_library torch_cpu_library c10)
  if(TARGET ${torch_target})
    set_target_properties(${torch_target} PROPERTIES IMPORTED_GLOBAL TRUE)
  endif()
endforeach()
# Torch-free data structures (replay buffer, running normalisation): testable and usable without libtorch.
add_library(etank_rl_data replay_buffer.cpp normalization.cpp)
target_include_directories(etank_rl_data PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(etank_rl_data PUBLIC etank_io fmt::fmt PRIVATE etank_warnings)
add_library(etank_rl
  networks.cpp
  distributions.cpp
  sac.cpp
  sac_reference.cpp
  agent.cpp
  checkpoint.cpp
  torchscript.cpp
  sac_policy.cpp
  threads.cpp
  trainer.cpp)
target_include_directories(etank_rl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(etank_rl PUBLIC ${TORCH_LIBRARIES} etank_rl_data etank_tank etank_io etank_config fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} PRIVATE etank_warnings)
