// etank._etank: the C++ side of the Python module — the energy tank, task-energy estimation and the
// environments by name (stack/registry), as thin bindings over the same code the CLI runs: tank_bindings.cpp and
// env_bindings.cpp, sharing bindings.hpp; this file is the module itself (errors, process set-up). The
// Gymnasium-style classes and the policy wrapper are Python (etank/__init__.py) on top of these.
//
// Arguments arrive as anything numpy turns into a 1-D float64 array; anything else (a 2-D array, a string, a
// scalar) is a ValueError, as are the C++ validation errors (std::invalid_argument) and etank::UserError.
#include <pybind11/pybind11.h>

#include <exception>
#include <string>

#include "bindings.hpp"
#include "io/error.hpp"
#include "runtime/process.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_etank, m) {
  using namespace etank;
  m.doc() = "etank's C++ core: the energy tank and the environments (use the etank package, not this module)";

  // User errors (bad names, bad configs, missing models) are bad arguments to Python.
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const UserError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  m.def(
      "initialize_process",
      [](int blas_threads) {
        if (blas_threads < 0) throw py::value_error("blas_threads " + std::to_string(blas_threads) + ": must be >= 0");
        runtime::ProcessOptions options;
        options.blas_threads = blas_threads;
        runtime::initialize_process(options);  // built without torch here: torch's pools are not touched
      },
      py::arg("blas_threads") = 0,
      "MuJoCo's handlers (errors raise, warnings dropped, standard input never read) and, if blas_threads > 0, "
      "OpenBLAS's thread count. Called at import with blas_threads=0 (the handlers only). torch is not linked: "
      "its threads stay the host's.");

  python::bind_tanks(m);
  python::bind_envs(m);
  python::bind_tasks(m);

  m.attr("__version__") = ETANK_VERSION;
}
