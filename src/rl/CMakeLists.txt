find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
# Torch-free data structures (replay buffer, running normalisation): testable and usable without libtorch.
add_library(etank_rl_data replay_buffer.cpp normalization.cpp)
target_link_libraries(etank_rl_data PUBLIC etank_io fmt::fmt PRIVATE etank_warnings)
add_library(etank_rl
  networks.cpp
  distributions.cpp
  sac.cpp
  sac_reference.cpp
  learner_state.cpp
  blas_gemm.cpp
  flat_parameters.cpp
  fused_mlp.cpp
  fused_actor.cpp
  fused_critic.cpp
  fused_sac.cpp
  fused_sac_state.cpp
  agent.cpp
  checkpoint.cpp
  torchscript.cpp
  sac_policy.cpp
  trainer.cpp
  epoch_stats.cpp
  loop_state.cpp
  policy_evaluation.cpp
  evaluation_replay.cpp
  run_files.cpp
  divergence_guard.cpp
  learner_speed.cpp
  memory_budget.cpp)
target_link_libraries(etank_rl PUBLIC ${TORCH_LIBRARIES} etank_core etank_rl_data etank_tank etank_io etank_config etank_runtime fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} PRIVATE etank_warnings)

# <torch/torch.h> is most of the compile time of every file that includes it (15–25 s of parsing each,
# more than the file's own code). Precompiled once here and reused by the torch-heavy test and bench
# targets, it cut the CPU time of building the learner and its tests under sanitizers from 664 s to 418 s.
# With the precompiled header GCC 12 also reports -Wstringop-overflow and -Warray-bounds inside libstdc++'s
# inlined std::string code (the false positives of GCC bugs 105651 and 105329's family): off for these
# targets only, so that -Werror builds stay green.
function(etank_use_torch_pch target)
  if(ETANK_PRECOMPILE_TORCH)
    if(target STREQUAL "etank_rl")
      target_precompile_headers(etank_rl PRIVATE <torch/torch.h>)
      # GCC refuses a precompiled header when a macro of the command line that made it is missing: the
      # etank_rl_EXPORTS that CMake defines for a shared library would make every reuser parse torch again.
      set_target_properties(etank_rl PROPERTIES DEFINE_SYMBOL "")
    else()
      target_precompile_headers(${target} REUSE_FROM etank_rl)
      # GCC uses a precompiled header only with the same -fpic/-fpie setting it was made with (else it parses
      # the header again, silently): the shared learner is built -fPIC, so its reusers are too (PIC code links
      # into a PIE executable as it is).
      if(BUILD_SHARED_LIBS)
        target_compile_options(${target} PRIVATE -fPIC)
      endif()
    endif()
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${target} PRIVATE -Wno-stringop-overflow -Wno-array-bounds)
    endif()
  endif()
endfunction()
etank_use_torch_pch(etank_rl)
# ccache and the precompiled header: GCC writes different bytes each time it compiles the same .gch, so files
# compiled against one would never hit ccache in another checkout (CI's clean clone). With
# pch_external_checksum (scripts/build sets it) ccache hashes this .sum instead of the .gch: what the header's
# content depends on beyond its users' own command lines (which carry every flag) — the header it
# precompiles, the compiler, and libtorch's package version.
if(ETANK_PRECOMPILE_TORCH)
  execute_process(COMMAND dpkg-query -W -f=\${Version} libtorch-dev OUTPUT_VARIABLE etank_libtorch_package
                  ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/etank_rl.dir/cmake_pch.hxx.gch.sum"
       "<torch/torch.h> Torch ${Torch_VERSION} libtorch-dev ${etank_libtorch_package} "
       "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_COMPILER}\n")
endif()
etank_library(etank_rl_data COMPONENT rl HEADERS rl)
etank_library(etank_rl COMPONENT rl HEADERS NONE)
