#pragma once
// Row-major single-precision matrix products, C = op(A)·op(B) + β·C, for the fused learner. They go to the
// process's own `sgemm_` (looked up once, the symbol libtorch's products resolve to), so they run on the same
// BLAS library, kernel and thread count as torch's — the thread count stays what runtime::set_blas_threads
// says. Calls can be recorded: a benchmark replays exactly one update's products to time its floor.
#include <span>
#include <vector>

namespace etank::rl {

struct GemmCall {
  bool transpose_a = false, transpose_b = false;
  int m = 0, n = 0, k = 0;  // C is m × n, the inner dimension k
  const float* a = nullptr;
  int lda = 0;
  const float* b = nullptr;
  int ldb = 0;
  float beta = 0.0f;        // 0: overwrite C, 1: accumulate into it
  float* c = nullptr;
  int ldc = 0;
};

class Gemm {
 public:
  Gemm();  // throws std::runtime_error when the process has no sgemm_
  void operator()(const GemmCall& call) const;
  // Every later call is appended to `calls` (nullptr: stop recording).
  void record_into(std::vector<GemmCall>* calls) { recorded_ = calls; }

 private:
  using Sgemm = void(const char*, const char*, const int*, const int*, const int*, const float*, const float*,
                     const int*, const float*, const int*, const float*, float*, const int*);
  Sgemm* sgemm_ = nullptr;
  std::vector<GemmCall>* recorded_ = nullptr;
};

// Runs the recorded calls again, in order (their buffers must still be alive).
void replay(const Gemm& gemm, std::span<const GemmCall> calls);

// Multiply-adds of the calls × 2: their floating-point operations.
double flops_of(std::span<const GemmCall> calls);

}  // namespace etank::rl
