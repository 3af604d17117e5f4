// Colour (docs/colour.md): CIELAB and CIEDE2000 vectorised over NumPy arrays, white points, and
// the camera → XYZ matrix M̂ from spectral sensitivities [PaperII, Eq 5].
#include <array>
#include <optional>

#include <pybind11/stl.h>

#include "bindings.h"
#include "photogonio/colour/camera.h"
#include "photogonio/colour/colorimetry.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/colour/difference.h"
#include "photogonio/colour/illuminant.h"
#include "photogonio/colour/observer.h"

namespace photogonio::python {
namespace {

// An (N, 3) or (3,) array argument, its rows as triples.
struct Triples {
  Array3 array;
  bool single = false;  // a (3,) vector was given
  py::ssize_t rows() const { return array.shape(0); }
  const double* row(py::ssize_t i) const { return array.data() + 3 * i; }
};

Triples triples(const py::handle& value, const char* name) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (a && a.ndim() == 1 && a.shape(0) == 3)
    return {a.reshape(std::vector<py::ssize_t>{1, 3}).cast<Array3>(), true};
  return {rows_of_three(value, name), false};
}

py::array_t<double> shaped(const Triples& like, py::ssize_t columns) {
  if (like.single && columns == 3) return py::array_t<double>(3);
  if (like.single) return py::array_t<double>(std::vector<py::ssize_t>{});
  if (columns == 1) return py::array_t<double>(like.rows());
  return py::array_t<double>(std::vector<py::ssize_t>{like.rows(), columns});
}

colour::XYZ xyz_of(const double* p) { return {p[0], p[1], p[2]}; }
colour::Lab lab_of(const double* p) { return {p[0], p[1], p[2]}; }

// Maps every row of `in` (N×3 or one triple) to a triple, relative to one white point, with
// the GIL released: the shared loop of xyz_to_lab and lab_to_xyz.
template <class Map>
py::array_t<double> map_triples(const py::handle& in_arg, const char* name, const py::handle& white_arg,
                                Map map) {
  const Triples in = triples(in_arg, name), white = triples(white_arg, "white");
  if (!white.single) throw py::value_error("white: expected one XYZ triple, shape (3,)");
  auto out = shaped(in, 3);
  double* o = out.mutable_data();
  const colour::XYZ w = xyz_of(white.row(0));
  py::gil_scoped_release release;
  for (py::ssize_t i = 0; i < in.rows(); ++i) {
    const auto t = map(in.row(i), w);
    o[3 * i] = t[0];
    o[3 * i + 1] = t[1];
    o[3 * i + 2] = t[2];
  }
  return out;
}

py::array_t<double> xyz_to_lab(const py::handle& xyz_arg, const py::handle& white_arg) {
  return map_triples(xyz_arg, "xyz", white_arg, [](const double* p, const colour::XYZ& w) {
    const colour::Lab lab = colour::xyz_to_lab(xyz_of(p), w);
    return std::array<double, 3>{lab.L, lab.a, lab.b};
  });
}

py::array_t<double> lab_to_xyz(const py::handle& lab_arg, const py::handle& white_arg) {
  return map_triples(lab_arg, "lab", white_arg, [](const double* p, const colour::XYZ& w) {
    const colour::XYZ xyz = colour::lab_to_xyz(lab_of(p), w);
    return std::array<double, 3>{xyz.X, xyz.Y, xyz.Z};
  });
}

template <class Difference>
py::array_t<double> pairwise(const py::handle& a_arg, const py::handle& b_arg, Difference difference) {
  const Triples a = triples(a_arg, "lab1"), b = triples(b_arg, "lab2");
  if (a.rows() != b.rows() || a.single != b.single)
    throw py::value_error("lab1 and lab2: expected arrays of the same shape");
  auto out = shaped(a, 1);
  double* o = out.mutable_data();
  py::gil_scoped_release release;
  for (py::ssize_t i = 0; i < a.rows(); ++i) o[i] = difference(lab_of(a.row(i)), lab_of(b.row(i)));
  return out;
}

py::array_t<double> vector3(const colour::XYZ& xyz) {
  py::array_t<double> out(3);
  double* o = out.mutable_data();
  o[0] = xyz.X;
  o[1] = xyz.Y;
  o[2] = xyz.Z;
  return out;
}

}  // namespace

void bind_colour(py::module_& m) {
  m.def("xyz_to_lab", &xyz_to_lab, py::arg("xyz"), py::arg("white"),
        R"(CIELAB of tristimulus values relative to the reference white ([CIE015:2018, Eq 8.1-8.2]).

xyz: an (N, 3) array (or one (3,) triple) of X, Y, Z; white: the white's (3,)
XYZ on the same scale. Returns L*, a*, b* in the same shape.)");
  m.def("lab_to_xyz", &lab_to_xyz, py::arg("lab"), py::arg("white"),
        "The inverse of xyz_to_lab: XYZ of (N, 3) (or (3,)) CIELAB values relative to WHITE.");
  m.def(
      "delta_e_2000",
      [](const py::handle& a, const py::handle& b, double k_l, double k_c, double k_h) {
        return pairwise(a, b, [=](const colour::Lab& x, const colour::Lab& y) {
          return colour::delta_e_2000(x, y, k_l, k_c, k_h);
        });
      },
      py::arg("lab1"), py::arg("lab2"), py::arg("k_l") = 1.0, py::arg("k_c") = 1.0, py::arg("k_h") = 1.0,
      R"(CIEDE2000 colour difference ([CIE142:2001] as formulated by [Sharma2005, Eq 1-22]) of
the rows of two (N, 3) CIELAB arrays (or two (3,) triples), with the parametric
factors k_L, k_C, k_H. Returns an (N,) array (a number for two triples).)");
  m.def(
      "delta_e_76",
      [](const py::handle& a, const py::handle& b) { return pairwise(a, b, colour::delta_e_76); },
      py::arg("lab1"), py::arg("lab2"),
      "CIE 1976 Delta E*ab = sqrt(dL^2 + da^2 + db^2) [CIE015:2018, Eq 8.6] of the rows of two (N, 3) "
      "CIELAB arrays.");
  m.def(
      "white_point",
      [](const std::string& illuminant, const std::string& observer) {
        return vector3(
            colour::white_point(colour::illuminant_from_spec(illuminant), colour::parse_observer(observer)));
      },
      py::arg("illuminant") = "D65", py::arg("observer") = "1931-2",
      "The XYZ (Y = 100) of the perfect diffuser under ILLUMINANT ('A', 'D50', 'D65', 'E' or a spectrum "
      "CSV) for OBSERVER ('1931-2' or '1964-10').");

  py::class_<colour::ColourMatrix>(m, "ColourMatrix",
                                   R"(M-hat: the linear map from camera channels to CIE XYZ [PaperII, Eq 5].

XYZ = to_xyz . c for the N camera values c; to_xyz is a 3 x N array. Made by
camera_to_xyz (from sensitivities) or ColourMatrix.read (an M.json).)")
      .def_static(
          "read", [](const py::object& path) { return colour::read_matrix_json(path_argument(path)); },
          py::arg("path"), "Read an M.json (photogonio calibrate colour); InputError naming the file.")
      .def_static(
          "from_json", [](const py::dict& d) { return colour::matrix_from_json(to_json(d), "matrix"); },
          py::arg("description"), "A matrix from its M.json form as a dict.")
      .def_property_readonly(
          "to_xyz",
          [](const colour::ColourMatrix& mat) {
            py::array_t<double> out(std::vector<py::ssize_t>{3, mat.to_xyz.cols()});
            auto o = out.mutable_unchecked<2>();
            for (py::ssize_t r = 0; r < 3; ++r)
              for (py::ssize_t c = 0; c < mat.to_xyz.cols(); ++c) o(r, c) = mat.to_xyz(r, c);
            return out;
          },
          "The 3 x N matrix (a copy): XYZ = to_xyz @ camera.")
      .def_readonly("channels", &colour::ColourMatrix::channels, "The camera channels, in column order.")
      .def_readonly("observer", &colour::ColourMatrix::observer, "The observer of the XYZ ('1931-2', ...).")
      .def_readonly("method", &colour::ColourMatrix::method,
                    "How it was fitted: 'sensitivities', 'sensitivities+white', 'patches', 'patches+white'.")
      .def_readonly("residual_rms", &colour::ColourMatrix::residual_rms, "The fit's RMS residual.")
      .def_readonly("residual_relative", &colour::ColourMatrix::residual_relative,
                    "The RMS residual relative to the RMS of the target.")
      .def(
          "apply",
          [](const colour::ColourMatrix& mat,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& c) {
            const auto n_ch = static_cast<py::ssize_t>(mat.channels.size());
            if (c.ndim() != 2 || c.shape(1) != n_ch)
              throw py::value_error("camera: expected an (N, " + std::to_string(n_ch) + ") array");
            py::array_t<double> out(std::vector<py::ssize_t>{c.shape(0), 3});
            double* o = out.mutable_data();
            const double* p = c.data();
            py::gil_scoped_release release;
            for (py::ssize_t i = 0; i < c.shape(0); ++i) {
              const colour::XYZ xyz = mat.apply(p + n_ch * i);
              o[3 * i] = xyz.X;
              o[3 * i + 1] = xyz.Y;
              o[3 * i + 2] = xyz.Z;
            }
            return out;
          },
          py::arg("camera"), "XYZ (N, 3) of camera values (N, C).")
      .def(
          "to_json", [](const colour::ColourMatrix& mat) { return to_python(colour::matrix_json(mat)); },
          "The M.json form as a dict.");

  m.def(
      "camera_to_xyz",
      [](const std::string& sensitivities, const std::string& observer_name, const std::string& white,
         const std::string& weight_illuminant) {
        const colour::Observer observer = colour::parse_observer(observer_name);
        const colour::Camera camera = colour::camera_from_spec(sensitivities);
        colour::MatrixFitOptions o;
        colour::Spectrum weight;
        if (!weight_illuminant.empty()) {
          weight = colour::illuminant_from_spec(weight_illuminant);
          o.illuminant = &weight;
        }
        if (!white.empty()) {
          const colour::WhitePair w =
              colour::raw_white(camera, colour::illuminant_from_spec(white), observer);
          o.white_camera = w.camera;
          o.white_xyz = w.xyz;
        }
        py::gil_scoped_release release;
        return colour::fit_matrix_from_sensitivities(camera, observer, o);
      },
      py::arg("sensitivities") = "generic", py::arg("observer") = "1931-2", py::arg("white") = "",
      py::arg("weight_illuminant") = "",
      R"(The camera -> XYZ matrix fitted to spectral sensitivities, as
`photogonio calibrate colour --sensitivities` does ([PaperII, Eq 5]): least
squares [x y z](lambda) ~ Q(lambda) M-hat on the sensitivities' grid.

sensitivities: 'generic' (the built-in camera) or an SSF CSV (wavelength_nm,
one column per channel). white: an illuminant ('A', 'D50', 'D65', 'E' or a CSV)
whose white is mapped exactly. weight_illuminant: fit the colour signals under
this light. Returns a ColourMatrix.)");
}

}  // namespace photogonio::python
