#include "rl/blas_gemm.hpp"

#include <dlfcn.h>

#include <stdexcept>

namespace etank::rl {

Gemm::Gemm() : sgemm_(reinterpret_cast<Sgemm*>(::dlsym(RTLD_DEFAULT, "sgemm_"))) {
  if (sgemm_ == nullptr) throw std::runtime_error("no BLAS sgemm_ in this process (libtorch links one)");
}

void Gemm::operator()(const GemmCall& call) const {
  if (recorded_ != nullptr) recorded_->push_back(call);
  // Fortran BLAS is column-major: a row-major X is the column-major Xᵀ, so row-major C = op(A)·op(B) is
  // column-major Cᵀ = op(B)ᵀ·op(A)ᵀ — the same call with the operands (and their sizes) swapped.
  const char ta = call.transpose_a ? 'T' : 'N', tb = call.transpose_b ? 'T' : 'N';
  const float alpha = 1.0f;
  sgemm_(&tb, &ta, &call.n, &call.m, &call.k, &alpha, call.b, &call.ldb, call.a, &call.lda, &call.beta, call.c,
         &call.ldc);
}

void replay(const Gemm& gemm, std::span<const GemmCall> calls) {
  for (const GemmCall& call : calls) gemm(call);
}

double flops_of(std::span<const GemmCall> calls) {
  double flops = 0.0;
  for (const GemmCall& call : calls) flops += 2.0 * call.m * call.n * call.k;
  return flops;
}

}  // namespace etank::rl
