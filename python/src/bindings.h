#pragma once
// Shared by the binding files of the Python module (one per area): the functions that add each
// area's classes and functions to the module, and the conversions they all use.
#include <cstddef>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

namespace photogonio::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_table(py::module_& m);
void bind_models(py::module_& m);
void bind_fit(py::module_& m);
void bind_geometry(py::module_& m);
void bind_colour(py::module_& m);
void bind_jobs(py::module_& m);

// JSON values to and from Python objects (dict, list, str, float, int, bool, None), through
// Python's json module.
py::object to_python(const nlohmann::json& j);
nlohmann::json to_json(const py::handle& object);
// A path argument: str or os.PathLike.
std::string path_argument(const py::handle& path);

// A read-only NumPy view of `count` values of T at `data`, `stride_bytes` apart, that keeps
// `owner` alive.
template <class T>
py::array readonly_view(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                        py::handle owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// An (N, 3) float64 array argument (any array-like NumPy converts), checked: InputError-like
// ValueError naming `name` otherwise.
using Array3 = py::array_t<double, py::array::c_style | py::array::forcecast>;
Array3 rows_of_three(const py::handle& value, const char* name);

}  // namespace photogonio::python
