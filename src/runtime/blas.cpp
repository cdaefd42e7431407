#include "runtime/blas.hpp"

#include <dlfcn.h>

namespace etank::runtime {
namespace {

template <class Function>
Function* find_symbol(const char* name) {
  return reinterpret_cast<Function*>(::dlsym(RTLD_DEFAULT, name));
}

std::string library_of(const void* symbol) {
  Dl_info info{};
  if (symbol == nullptr || ::dladdr(symbol, &info) == 0 || info.dli_fname == nullptr) return "";
  return info.dli_fname;
}

}  // namespace

BlasInfo describe_blas() {
  BlasInfo info;
  info.library = library_of(::dlsym(RTLD_DEFAULT, "sgemm_"));
  auto* corename = find_symbol<char*()>("openblas_get_corename");
  auto* config = find_symbol<char*()>("openblas_get_config");
  auto* threads = find_symbol<int()>("openblas_get_num_threads");
  info.is_openblas = corename != nullptr;
  if (corename != nullptr) info.openblas_core = corename();
  if (config != nullptr) info.openblas_config = config();
  if (threads != nullptr) info.threads = threads();
  return info;
}

bool set_blas_threads(int threads) {
  auto* set_threads = find_symbol<void(int)>("openblas_set_num_threads");
  if (set_threads == nullptr || threads <= 0) return false;
  set_threads(threads);
  return true;
}

}  // namespace etank::runtime
