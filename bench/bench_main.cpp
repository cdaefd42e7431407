// The main of every benchmark binary: the process settings of the CLI (torch's pools at one thread, MuJoCo's
// handlers), and the platform in the report's context — which BLAS kernel ran decides the figures.
#include <benchmark/benchmark.h>

#include "runtime/blas.hpp"
#include "runtime/platform.hpp"
#include "runtime/process.hpp"

int main(int argc, char** argv) {
  etank::runtime::initialize_process();
  const etank::runtime::BlasInfo blas = etank::runtime::describe_blas();
  benchmark::AddCustomContext("etank", etank::runtime::etank_version() + " (" + etank::runtime::etank_commit() + ")");
  benchmark::AddCustomContext("blas_library", blas.library);
  benchmark::AddCustomContext("openblas_core", blas.is_openblas ? blas.openblas_core : "not OpenBLAS");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
