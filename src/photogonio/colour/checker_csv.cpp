#include "photogonio/colour/checker_csv.h"

#include <algorithm>

#include "photogonio/colour/colorimetry.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"

namespace photogonio::colour {

CheckerInput read_checker_csv(const std::filesystem::path& path, const std::vector<std::string>& channels,
                              const Spectrum& illuminant, Observer observer) {
  const CsvTable t = read_csv(path);
  const std::size_t patch_col = t.column_index("patch");
  std::vector<std::size_t> cols;
  for (const auto& ch : channels) cols.push_back(t.column_index(ch));
  const bool has_xyz = t.has_column("X") || t.has_column("Y") || t.has_column("Z");
  CheckerInput in;
  std::vector<std::vector<double>> cam, ref;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    std::vector<double> c;
    for (std::size_t k : cols) c.push_back(t.number(r, k));
    const std::string& name = t.text(r, patch_col);
    if (name == "perfect_white") {
      in.perfect_white = c;
      continue;
    }
    if (has_xyz) {
      ref.push_back({t.number(r, "X"), t.number(r, "Y"), t.number(r, "Z")});
    } else {
      const auto& patches = colorchecker_patches();
      const auto it =
          std::find_if(patches.begin(), patches.end(), [&](const auto& p) { return p.name == name; });
      if (it == patches.end())
        throw InputError(t.source, t.row_line[r], "patch",
                         "'" + name + "' is no built-in ColorChecker patch; give reference columns X,Y,Z");
      const XYZ x = reflectance_to_xyz(it->spectrum, illuminant, observer);
      ref.push_back({x.X, x.Y, x.Z});
    }
    in.names.push_back(name);
    cam.push_back(c);
  }
  if (in.names.empty()) throw InputError(t.source, 0, "patch", "no patches");
  in.camera.resize(static_cast<Eigen::Index>(cam.size()), static_cast<Eigen::Index>(cols.size()));
  in.xyz.resize(static_cast<Eigen::Index>(cam.size()), 3);
  for (std::size_t i = 0; i < cam.size(); ++i) {
    for (std::size_t k = 0; k < cols.size(); ++k)
      in.camera(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = cam[i][k];
    for (int j = 0; j < 3; ++j) in.xyz(static_cast<Eigen::Index>(i), j) = ref[i][static_cast<std::size_t>(j)];
  }
  return in;
}

CameraScaling parse_camera_scaling(const std::string& s, const CheckerInput& in,
                                   const std::string& white_patch_name) {
  if (s == "auto") {
    if (in.perfect_white) return CameraScaling::perfect_white;
    if (std::find(in.names.begin(), in.names.end(), white_patch_name) != in.names.end())
      return CameraScaling::white_patch;
    return CameraScaling::none;
  }
  if (const auto scaling = find_enum<CameraScaling>(s)) return *scaling;
  throw InputError("option --scale: '" + s + "' is not a scaling (auto, " + enum_names_list<CameraScaling>() +
                   ")");
}

}  // namespace photogonio::colour
