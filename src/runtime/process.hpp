#pragma once
// Process-wide settings, made once by the program that owns the process — the `etank` CLI, the Python module,
// a test main — and never by library code: inside a Python host or a robot's controller, a constructor that
// swapped MuJoCo's handlers or resized torch's thread pools would change the host's behaviour behind its back.
//
// initialize_process():
//   - MuJoCo's error handler: MuJoCo's default prints "Press Enter to exit", reads standard input and writes
//     MUJOCO_LOG.TXT in the working directory (a hang in CI). Replaced by one that throws UserError("MuJoCo: …").
//   - MuJoCo's warning handler: its default prints to stdout and appends to MUJOCO_LOG.TXT. Replaced by one that
//     drops the text: the warnings that matter are counted in mjData::warning and become errors where the
//     environment checks the simulation's health.
//   - torch's intra-op and inter-op pools: 1 thread each. Debian's libtorch hands GEMMs to OpenBLAS, whose own
//     pool does the parallel work; torch's pool on top oversubscribed the cores (measured 3× slower training).
//   - OpenBLAS threads: `blas_threads` if > 0, else as the environment says (OPENBLAS_NUM_THREADS, else all
//     cores). Parallel runs are processes, each with its share of the cores.
namespace etank::runtime {

struct ProcessOptions {
  int blas_threads = 0;  // 0: leave OpenBLAS as the environment configured it
};

void initialize_process(const ProcessOptions& options = {});

}  // namespace etank::runtime
