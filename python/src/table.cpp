// photogonio.SampleTable: the library's SampleTable (docs/measure.md) read from and written to
// its CSV + JSON sidecar, its columns as read-only NumPy views of the table's own storage.
#include <filesystem>
#include <memory>
#include <type_traits>

#include <pybind11/stl.h>

#include "bindings.h"
#include "photogonio/measure/sample_table.h"

namespace photogonio::python {
namespace {

using measure::SampleTable;
using TablePtr = std::shared_ptr<SampleTable>;

// A column without a copy (a list of str for the text column).
template <class T>
py::object column_view(const measure::SampleColumn<T>& column, py::handle owner) {
  if constexpr (std::is_same_v<T, std::string>) {
    return py::cast(column.values());
  } else {
    return readonly_view(column.data(), {static_cast<py::ssize_t>(column.size())},
                         {static_cast<py::ssize_t>(sizeof(T))}, owner);
  }
}

// β or u_β as an (N, C) view of the table's column-major channel storage.
py::object channel_view(const measure::SampleChannelColumns& values, py::handle owner) {
  const py::ssize_t rows = values.rows(), cols = values.cols();
  if (rows == 0 || cols == 0) return py::array_t<double>(std::vector<py::ssize_t>{rows, cols});
  const double* first = values.col(0).data();
  const py::ssize_t column_step = cols > 1 ? values.col(1).data() - first : rows;
  return readonly_view(
      first, {rows, cols},
      {static_cast<py::ssize_t>(sizeof(double)), column_step * static_cast<py::ssize_t>(sizeof(double))},
      owner);
}

// The (N, 3) array of three columns (a copy: the table holds them apart).
py::array_t<double> stack3(const measure::SampleColumn<double>& x, const measure::SampleColumn<double>& y,
                           const measure::SampleColumn<double>& z) {
  const auto n = static_cast<py::ssize_t>(x.size());
  py::array_t<double> out(std::vector<py::ssize_t>{n, 3});
  auto o = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    o(i, 0) = x[static_cast<std::size_t>(i)];
    o(i, 1) = y[static_cast<std::size_t>(i)];
    o(i, 2) = z[static_cast<std::size_t>(i)];
  }
  return out;
}

}  // namespace

void bind_table(py::module_& m) {
  py::class_<SampleTable, TablePtr> cls(
      m, "SampleTable", R"(A SampleTable: one row per observation (a light and a pixel column).

The hub every source of reflectance data becomes and every consumer reads
(docs/measure.md): angles in degrees, the unit vectors l (to the light) and v
(to the camera) in the local surface frame (z = normal, x = in-plane tangent,
y = cylinder axis), per channel the table's quantity (radiance factor beta, or
f_r = beta/pi in 1/sr) and its standard uncertainty, and sample flags.

Read one with SampleTable.read(path); every column is an attribute (a
read-only NumPy array sharing the table's memory: copy it to change it).
beta and u_beta are (N, C) arrays, C = len(table.channels).)");

  cls.def_static(
         "read",
         [](const py::object& path) {
           const std::string p = path_argument(path);
           py::gil_scoped_release release;
           return std::make_shared<SampleTable>(measure::read_sample_table(p));
         },
         py::arg("path"),
         R"(Read a SampleTable CSV and its sidecar PATH.json (optional), validating every row.

Raises InputError naming the file, line and column of a bad value.)")
      .def(
          "write",
          [](const SampleTable& t, const py::object& path) {
            const std::string p = path_argument(path);
            py::gil_scoped_release release;
            measure::write_sample_table(t, p);
          },
          py::arg("path"),
          R"(Validate the table and write PATH and its sidecar PATH.json, both or neither.

Raises InputError naming the table's bad row and field, or a failed write.)")
      .def("__len__", &SampleTable::size, "The number of rows.")
      .def_property_readonly(
          "channels", [](const SampleTable& t) { return t.channels; },
          "The channel names, in the order of the columns of beta (e.g. ['r', 'g', 'b']).")
      .def_property_readonly(
          "quantity", [](const SampleTable& t) { return t.quantity; },
          "What beta holds: 'radiance_factor' (beta, 1) or 'brdf' (f_r = beta/pi, 1/sr).")
      .def_property_readonly(
          "metadata", [](const SampleTable& t) { return to_python(t.metadata); },
          "The sidecar's content (setup, units, provenance) as a dict (a copy).")
      .def_property_readonly(
          "beta",
          [](const py::object& self) { return channel_view(self.cast<const SampleTable&>().beta, self); },
          "Per row and channel the table's quantity: an (N, C) read-only view.")
      .def_property_readonly(
          "u_beta",
          [](const py::object& self) { return channel_view(self.cast<const SampleTable&>().u_beta, self); },
          "The standard uncertainty of beta: an (N, C) read-only view.")
      .def(
          "brdf",
          [](const SampleTable& t) {
            const auto n = static_cast<py::ssize_t>(t.size()),
                       c = static_cast<py::ssize_t>(t.channel_count());
            py::array_t<double> out(std::vector<py::ssize_t>{n, c});
            auto o = out.mutable_unchecked<2>();
            for (py::ssize_t i = 0; i < n; ++i)
              for (py::ssize_t k = 0; k < c; ++k)
                o(i, k) = t.brdf(static_cast<std::size_t>(i), static_cast<std::size_t>(k));
            return out;
          },
          "f_r in 1/sr per row and channel, an (N, C) array (beta/pi when quantity is radiance_factor).")
      .def(
          "directions",
          [](const SampleTable& t) {
            return py::make_tuple(stack3(t.lx, t.ly, t.lz), stack3(t.vx, t.vy, t.vz));
          },
          "The pair (l, v) of (N, 3) arrays of unit vectors towards the light and the camera (copies of "
          "lx, ly, lz and vx, vy, vz): Model.eval(*table.directions()) evaluates a model at every row.")
      .def("light_ids", &SampleTable::light_ids, "The distinct light ids in order of first appearance.")
      .def(
          "select",
          [](const SampleTable& t, const std::vector<std::size_t>& rows) {
            return std::make_shared<SampleTable>(t.select(rows));
          },
          py::arg("rows"), "The sub-table of the given row indices.")
      .def(
          "validate", [](const SampleTable& t, const std::string& name) { t.validate(name); },
          py::arg("name") = "table",
          "Check every column's rule (docs/measure.md); InputError naming NAME, the row and the field.")
      .def(
          "columns",
          [](const py::object& self) {
            py::list names;
#define PHOTOGONIO_COLUMN_NAME(type, member, csv_name, unit, rule, required, fallback) names.append(#member);
            PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_COLUMN_NAME)
            PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_COLUMN_NAME)
#undef PHOTOGONIO_COLUMN_NAME
            (void)self;
            return names;
          },
          "The names of the one-value-per-row columns, in CSV order (beta and u_beta aside).")
      .def(
          "to_pandas",
          [](const py::object& self) {
            const auto& t = self.cast<const SampleTable&>();
            const py::module_ pandas = py::module_::import("pandas");
            py::dict data;
#define PHOTOGONIO_COLUMN_FRAME(type, member, csv_name, unit, rule, required, fallback) \
  data[csv_name] = column_view(t.member, self);
            PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_COLUMN_FRAME)
            const std::string prefix = t.quantity == "brdf" ? "f_" : "beta_";
            for (std::size_t c = 0; c < t.channel_count(); ++c) {
              const auto col = static_cast<Eigen::Index>(c);
              data[py::str(prefix + t.channels[c])] =
                  py::array_t<double>(t.beta.rows(), t.beta.col(col).data());
              data[py::str("u_" + prefix + t.channels[c])] =
                  py::array_t<double>(t.u_beta.rows(), t.u_beta.col(col).data());
            }
            PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_COLUMN_FRAME)
#undef PHOTOGONIO_COLUMN_FRAME
            return pandas.attr("DataFrame")(data, py::arg("copy") = true);
          },
          "The table as a pandas DataFrame with the CSV's column names (a copy). Needs pandas.");

#define PHOTOGONIO_COLUMN_PROPERTY(type, member, csv_name, unit, rule, required, fallback)              \
  cls.def_property_readonly(                                                                            \
      #member,                                                                                          \
      [](const py::object& self) { return column_view(self.cast<const SampleTable&>().member, self); }, \
      "Column '" csv_name "' (unit: " unit "), one value per row; a read-only view of the table.");
  PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_COLUMN_PROPERTY)
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_COLUMN_PROPERTY)
#undef PHOTOGONIO_COLUMN_PROPERTY
}

}  // namespace photogonio::python
