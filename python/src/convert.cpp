// Conversions shared by the binding files.
#include <pybind11/stl.h>

#include "bindings.h"

namespace photogonio::python {

py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

nlohmann::json to_json(const py::handle& object) {
  const auto text = py::module_::import("json").attr("dumps")(object).cast<std::string>();
  return nlohmann::json::parse(text);
}

std::string path_argument(const py::handle& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

Array3 rows_of_three(const py::handle& value, const char* name) {
  auto a = Array3::ensure(value);
  if (!a) throw py::value_error(std::string(name) + ": expected an (N, 3) array of float64");
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + ": expected an (N, 3) array, got shape " +
                          py::str(py::cast<py::object>(a.attr("shape"))).cast<std::string>());
  return a;
}

}  // namespace photogonio::python
