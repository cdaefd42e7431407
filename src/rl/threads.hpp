#pragma once
// Threading of the math, decided once per process. Debian's libtorch hands GEMMs to OpenBLAS, which runs
// its own thread pool; torch's intra-op pool on top of it oversubscribes the cores (measured 3× slower
// training on 2 cores). So: torch's intra-op and inter-op pools stay at 1 thread and `threads` goes to
// OpenBLAS (looked up at run time, so another BLAS behind libblas.so.3 is simply left alone).
namespace etank::rl {

// blas_threads 0 leaves OpenBLAS as the environment configured it (OPENBLAS_NUM_THREADS, else all cores).
// Returns false when no OpenBLAS is loaded (its thread count then stays as the environment set it).
bool set_math_threads(int blas_threads);

}  // namespace etank::rl
