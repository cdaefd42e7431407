#include "rl/threads.hpp"

#include <dlfcn.h>
#include <torch/torch.h>

namespace etank::rl {

bool set_math_threads(int blas_threads) {
  at::set_num_threads(1);
  using SetThreads = void (*)(int);
  auto* openblas_set_num_threads = reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (!openblas_set_num_threads) return false;
  if (blas_threads == 0) return true;
  openblas_set_num_threads(blas_threads);
  return true;
}

}  // namespace etank::rl
