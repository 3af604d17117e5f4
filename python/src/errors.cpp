// Exceptions: the library's InputError (bad input, with its file/line/field message) becomes
// photogonio.InputError, a ValueError; ComputeError becomes photogonio.ComputeError, a
// RuntimeError. Every other std::exception keeps pybind11's translation.
#include "bindings.h"
#include "photogonio/core/error.h"

namespace photogonio::python {

void bind_errors(py::module_& m) {
  auto input = py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  input.doc() =
      "Bad input: the message names the file (and line, field) it is about, as the command line's "
      "messages do. A subclass of ValueError.";
  auto compute = py::register_exception<ComputeError>(m, "ComputeError", PyExc_RuntimeError);
  compute.doc() =
      "A result that cannot be computed from valid input (no convergence, an impossible geometry). "
      "A subclass of RuntimeError.";
}

}  // namespace photogonio::python
