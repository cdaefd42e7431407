#pragma once
// What a result depends on besides its inputs: the etank build (version, commit), the libraries, the BLAS and
// the GEMM kernel it picked, and the thread counts. Two runs give identical files only when these match
// (README, "Determinism"); every run directory, evaluation summary and benchmark records them.
#include <nlohmann/json.hpp>
#include <string>

namespace etank::runtime {

std::string etank_version();  // e.g. "0.2.0"
std::string etank_commit();   // git commit of the build, "+dirty" when the tree had changes; "unknown" outside git

// {"etank": {version, commit, build_type, compiler}, "mujoco": version, "torch": {version, intra_op_threads,
//  inter_op_threads}, "blas": {library, openblas_core, openblas_config, threads}, "environment": {OPENBLAS_*, ETANK_PLUGINS}}
nlohmann::json describe_platform();

// One line for logs and `etank bench`: "etank 0.2.0 (abc1234), OpenBLAS core Haswell, 1 BLAS thread(s), ..."
std::string platform_summary_line();

}  // namespace etank::runtime
