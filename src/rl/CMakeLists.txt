find_package(Torch REQUIRED)
find_package(fmt REQUIRED)
# Torch's imported targets are local to this directory; tests and benchmarks link etank_rl from elsewhere.
foreach(torch_target torch torch_cpu torch_library torch_cpu_library c10)
  if(TARGET ${torch_target})
    set_target_properties(${torch_target} PROPERTIES IMPORTED_GLOBAL TRUE)
  endif()
endforeach()
# Torch's exported flags carry -D_GLIBCXX_USE_CXX11_ABI; keep them on this library only.
add_library(etank_rl
  mlp.cpp
  actor.cpp
  adam.cpp
  sac.cpp
  sac_reference.cpp)
target_include_directories(etank_rl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(etank_rl PUBLIC ${TORCH_LIBRARIES} etank_tank etank_io etank_config fmt::fmt PRIVATE etank_warnings)
