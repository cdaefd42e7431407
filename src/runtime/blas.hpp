#pragma once
// What the BLAS behind libtorch is and how many threads it runs, asked of the library itself at run time.
// Debian's libtorch calls whatever libblas.so.3 resolves to; etank needs OpenBLAS (scripts/setup checks it) and
// the GEMM kernel OpenBLAS picks decides the float rounding of every learned result — so runs record it.
// Symbols are looked up with dlsym, so another BLAS behind libblas.so.3 is reported as such and left alone.
#include <optional>
#include <string>

namespace etank::runtime {

struct BlasInfo {
  std::string library;                  // path of the shared object that provides the BLAS ("" if unknown)
  bool is_openblas = false;
  std::string openblas_core;            // openblas_get_corename(): the GEMM kernel in use, e.g. "Haswell"
  std::string openblas_config;          // openblas_get_config(): build options and version
  std::optional<int> threads;           // openblas_get_num_threads()
};

BlasInfo describe_blas();

// Sets OpenBLAS's thread count (> 0). Returns false when no OpenBLAS is loaded (then nothing changes).
bool set_blas_threads(int threads);

}  // namespace etank::runtime
