# The Slurm launcher against a real cluster (scripts/slurm-start); skipped when none is reachable, except
# under scripts/test, which starts one and requires it.
etank_add_test(slurm_launcher_test
  SOURCES slurm_launcher_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(slurm_launcher_test etank)
