#include "runtime/platform.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cstdlib>

#include "runtime/blas.hpp"
#include "runtime/build_info.hpp"  // generated at build time: ETANK_GIT_COMMIT

#ifdef ETANK_HAVE_TORCH
#include <ATen/Parallel.h>
#include <torch/version.h>
#endif

namespace etank::runtime {
namespace {

nlohmann::json environment_variable(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json describe_torch() {
#ifdef ETANK_HAVE_TORCH
  return {{"version", TORCH_VERSION},
          {"intra_op_threads", at::get_num_threads()},
          {"inter_op_threads", at::get_num_interop_threads()}};
#else
  return nullptr;
#endif
}

}  // namespace

std::string etank_version() { return ETANK_VERSION_STRING; }
std::string etank_commit() { return ETANK_GIT_COMMIT; }

nlohmann::json describe_platform() {
  const BlasInfo blas = describe_blas();
  nlohmann::json blas_json = {{"library", blas.library}, {"is_openblas", blas.is_openblas}};
  if (blas.is_openblas) {
    blas_json["openblas_core"] = blas.openblas_core;
    blas_json["openblas_config"] = blas.openblas_config;
  }
  blas_json["threads"] = blas.threads ? nlohmann::json(*blas.threads) : nlohmann::json(nullptr);
  return {{"etank",
           {{"version", etank_version()},
            {"commit", etank_commit()},
            {"build_type", ETANK_BUILD_TYPE_STRING},
            {"compiler", __VERSION__}}},
          {"mujoco", fmt::format("{}.{}.{}", mj_version() / 100, mj_version() / 10 % 10, mj_version() % 10)},
          {"torch", describe_torch()},
          {"blas", blas_json},
          {"environment",
           {{"OPENBLAS_CORETYPE", environment_variable("OPENBLAS_CORETYPE")},
            {"OPENBLAS_L2_SIZE", environment_variable("OPENBLAS_L2_SIZE")},
            {"OPENBLAS_NUM_THREADS", environment_variable("OPENBLAS_NUM_THREADS")},
            // the task plugins loaded (the CLI exports its --plugin paths here): where a task outside etank came from
            {"ETANK_PLUGINS", environment_variable("ETANK_PLUGINS")}}}};
}

std::string platform_summary_line() {
  const BlasInfo blas = describe_blas();
  const std::string blas_text =
      blas.is_openblas ? fmt::format("OpenBLAS core {}, {} BLAS thread(s)", blas.openblas_core, blas.threads.value_or(0))
                       : fmt::format("BLAS {} (not OpenBLAS)", blas.library.empty() ? "unknown" : blas.library);
#ifdef ETANK_HAVE_TORCH
  const std::string torch_text = fmt::format("torch {} ({} intra-op thread(s))", TORCH_VERSION, at::get_num_threads());
#else
  const std::string torch_text = "no torch";
#endif
  return fmt::format("etank {} ({}), {}, {}", etank_version(), etank_commit(), blas_text, torch_text);
}

}  // namespace etank::runtime
