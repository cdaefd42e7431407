#include "runtime/process.hpp"

#include <mujoco/mujoco.h>

#include <string>

#include "io/error.hpp"
#include "runtime/blas.hpp"

#ifdef ETANK_HAVE_TORCH
#include <ATen/Parallel.h>
#endif

namespace etank::runtime {
namespace {

// MuJoCo expects the error handler not to return (it would carry on with a broken model or data). MuJoCo is C
// built with unwind tables, so an exception passes through its frames to the caller that asked for the work.
[[noreturn]] void throw_mujoco_error(const char* message) {
  throw UserError(std::string("MuJoCo: ") + (message != nullptr ? message : "unknown error"));
}

void drop_mujoco_warning(const char*) {}

void limit_torch_pools() {
#ifdef ETANK_HAVE_TORCH
  at::set_num_threads(1);
  // The inter-op pool can be sized only before its first use; a second call (or a host that used it) is fine
  // as long as it is already 1.
  if (at::get_num_interop_threads() != 1) {
    try {
      at::set_num_interop_threads(1);
    } catch (const std::exception&) {
      // Already started by the host with its own size: leave it (it is not used by etank's code paths).
    }
  }
#endif
}

}  // namespace

void initialize_process(const ProcessOptions& options) {
  mju_user_error = throw_mujoco_error;
  mju_user_warning = drop_mujoco_warning;
  limit_torch_pools();
  if (options.blas_threads > 0) set_blas_threads(options.blas_threads);
}

}  // namespace etank::runtime
