#include "photogonio/geometry/uncertainty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "photogonio/core/error.h"
#include "photogonio/core/input_file.h"
#include "photogonio/core/units.h"
#include "photogonio/geometry/camera_model.h"
#include "photogonio/geometry/pixel_geometry.h"
#include "photogonio/geometry/surface_kernel.h"
#include "photogonio/geometry/toml_fields.h"

namespace photogonio::geometry {

namespace {

constexpr int kInputs = 7;  // R, d_C, f, d_p, θ_L, d_L, e
using Inputs = std::array<double, kInputs>;

// A setup specialised to one light, with its inputs as a vector: the measurement model.
struct Model {
  Setup base;
  int light_index;
  double row_px;

  Inputs nominal() const {
    const Light& l = base.lights[light_index];
    return {base.cylinder.radius_mm, base.camera.distance_mm, base.camera.focal_px, 0.0, l.theta_deg,
            l.distance_mm,           l.elevation_deg};
  }
  Inputs sigmas(const SetupSigmas& s) const {
    const LightSigmas ls = s.for_light(base.lights[light_index].id);
    return {s.radius_mm,  s.camera_distance_mm, s.focal_px,      s.pixel_px,
            ls.theta_deg, ls.distance_mm,       ls.elevation_deg};
  }
  // The prepared camera and light for one set of inputs.
  struct Prepared {
    CameraModel camera;
    double radius_mm;
    Eigen::Vector3d light_mm;
    double pixel_shift_px;
  };
  Prepared prepare(const Inputs& x) const {
    Camera cam = base.camera;
    cam.distance_mm = x[1];
    cam.focal_px = x[2];
    Light l = base.lights[light_index];
    l.theta_deg = x[4];
    l.distance_mm = x[5];
    l.elevation_deg = x[6];
    return {CameraModel(cam), x[0], light_position_mm(l), x[3]};
  }
  // θ_S, in-plane i, in-plane r in radians; nullopt when the ray misses.
  static std::optional<std::array<double, 3>> eval(const Prepared& p, double column_px, double row_px) {
    const Eigen::Vector2d u = p.camera.undistort(column_px + p.pixel_shift_px, row_px);
    detail::SurfaceHit h;
    if (p.radius_mm <= 0.0 || !detail::surface_hit(p.camera, p.radius_mm, u.x(), u.y(), h))
      return std::nullopt;
    const Eigen::Vector3d l = detail::to_local((p.light_mm - h.point).normalized(), h.normal);
    return std::array<double, 3>{h.theta_s_rad, std::atan2(l.x(), l.z()),
                                 std::atan2(h.v_local.x(), h.v_local.z())};
  }
};

Model make_model(const Setup& setup, int light_index, double row_px) {
  if (light_index < 0 || light_index >= static_cast<int>(setup.lights.size()))
    throw InputError("uncertainty: light index " + std::to_string(light_index) + " out of range");
  return Model{setup, light_index, row_px};
}

}  // namespace

LightSigmas SetupSigmas::for_light(const std::string& id) const {
  const LightSigmas* any = nullptr;
  for (const LightSigmas& l : lights) {
    if (l.id == id) return l;
    if (l.id == "*") any = &l;
  }
  LightSigmas out = any ? *any : LightSigmas{};
  out.id = id;
  return out;
}

SetupSigmas parse_sigmas(const toml::table& root, const std::string& source, const Setup& setup) {
  SetupSigmas s;
  const auto sigma = [](detail::FieldReader& f, const std::string& key) {
    if (!f.has(key)) return 0.0;
    const double v = f.number(key);
    if (v < 0) f.fail(key, "must be >= 0 (a standard uncertainty)");
    return v;
  };
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k != "cylinder" && k != "camera" && k != "light")
      throw InputError(source, detail::line_of(node), k,
                       "unknown table (expected [cylinder], [camera], [[light]])");
  }
  if (const toml::table* t = root["cylinder"].as_table()) {
    detail::FieldReader f(*t, source, "cylinder");
    s.radius_mm = sigma(f, "radius_mm");
    f.reject_unknown();
  }
  if (const toml::table* t = root["camera"].as_table()) {
    detail::FieldReader f(*t, source, "camera");
    s.camera_distance_mm = sigma(f, "distance_mm");
    s.focal_px = sigma(f, "focal_px");
    s.pixel_px = sigma(f, "pixel_px");
    f.reject_unknown();
  }
  if (const toml::node* lights = root.get("light")) {
    const toml::array* arr = lights->as_array();
    if (!arr || !arr->is_array_of_tables())
      throw InputError(source, detail::line_of(*lights), "light", "must be an array of tables [[light]]");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < arr->size(); ++i) {
      detail::FieldReader f(*arr->get(i)->as_table(), source, "light[" + std::to_string(i) + "]");
      LightSigmas l;
      l.id = f.text("id");
      if (l.id != "*") {
        bool known = false;
        for (const Light& sl : setup.lights) known = known || sl.id == l.id;
        if (!known) f.fail("id", "'" + l.id + "' is not a light of the setup (use \"*\" for every light)");
      }
      if (!ids.insert(l.id).second) f.fail("id", "'" + l.id + "' is listed twice");
      l.theta_deg = sigma(f, "theta_deg");
      l.distance_mm = sigma(f, "distance_mm");
      l.elevation_deg = sigma(f, "elevation_deg");
      f.reject_unknown();
      s.lights.push_back(l);
    }
  }
  return s;
}

SetupSigmas load_sigmas(const std::filesystem::path& path, const Setup& setup) {
  const std::string text = read_input_file(path, "a sigmas TOML file");
  try {
    const toml::table root = toml::parse(text, path.string());
    if (root.empty())
      throw InputError(path.string(), 0, "",
                       "states no uncertainty (an empty sigmas file; docs/geometry.md)");
    return parse_sigmas(root, path.string(), setup);
  } catch (const toml::parse_error& e) {
    throw InputError(path.string(), static_cast<long>(e.source().begin.line), "",
                     "TOML syntax error: " + std::string(e.description()));
  }
}

SetupSigmas thesis_table_3_1_sigmas() {
  SetupSigmas s;
  s.radius_mm = 5.0;
  s.camera_distance_mm = 10.0;
  s.pixel_px = 5.0;
  s.lights.push_back(LightSigmas{"*", 4.0, 20.0, 0.0});
  return s;
}

std::vector<AngleUncertainty> gum_angle_uncertainty(const Setup& setup, const SetupSigmas& sigmas,
                                                    int light_index, const std::vector<int>& columns,
                                                    double row_px) {
  const Model m = make_model(setup, light_index, row_px);
  const Inputs x0 = m.nominal();
  const Inputs u = m.sigmas(sigmas);
  const Model::Prepared p0 = m.prepare(x0);
  // Perturbed models x0 ± h_k e_k with h_k = 1e-3 u_k (central differences).
  std::vector<std::pair<Model::Prepared, Model::Prepared>> plus_minus;
  std::vector<double> steps;
  for (int k = 0; k < kInputs; ++k) {
    Inputs a = x0, b = x0;
    const double h = 1e-3 * u[k];
    a[k] += h;
    b[k] -= h;
    plus_minus.emplace_back(m.prepare(a), m.prepare(b));
    steps.push_back(h);
  }
  std::vector<AngleUncertainty> out(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    AngleUncertainty& r = out[c];
    r.column = columns[c];
    const auto f0 = Model::eval(p0, columns[c], row_px);
    if (!f0) continue;
    r.valid = true;
    std::array<double, 3> var{0, 0, 0}, lin{0, 0, 0};
    std::array<std::vector<double>*, 3> budget{&r.budget_theta_s_deg, &r.budget_inplane_i_deg,
                                               &r.budget_inplane_r_deg};
    for (int k = 0; k < kInputs; ++k) {
      std::array<double, 3> cu{0, 0, 0};
      if (u[k] > 0) {
        const auto fp = Model::eval(plus_minus[k].first, columns[c], row_px);
        const auto fm = Model::eval(plus_minus[k].second, columns[c], row_px);
        if (!fp || !fm) {
          r.valid = false;
          break;
        }
        // [JCGM100:2008, Eq 10] with c_k = ∂f/∂x_k by central differences.
        for (int q = 0; q < 3; ++q) cu[q] = ((*fp)[q] - (*fm)[q]) / (2.0 * steps[k]) * u[k];
      }
      for (int q = 0; q < 3; ++q) {
        var[q] += cu[q] * cu[q];
        lin[q] += std::abs(cu[q]);
        budget[q]->push_back(rad_to_deg(cu[q]));
      }
    }
    if (!r.valid) continue;
    r.theta_s_deg = rad_to_deg((*f0)[0]);
    r.inplane_i_deg = rad_to_deg((*f0)[1]);
    r.inplane_r_deg = rad_to_deg((*f0)[2]);
    r.u_theta_s_deg = rad_to_deg(std::sqrt(var[0]));
    r.u_inplane_i_deg = rad_to_deg(std::sqrt(var[1]));
    r.u_inplane_r_deg = rad_to_deg(std::sqrt(var[2]));
    r.linear_theta_s_deg = rad_to_deg(lin[0]);
    r.linear_inplane_i_deg = rad_to_deg(lin[1]);
    r.linear_inplane_r_deg = rad_to_deg(lin[2]);
  }
  return out;
}

std::vector<AngleUncertainty> mc_angle_uncertainty(const Setup& setup, const SetupSigmas& sigmas,
                                                   int light_index, const std::vector<int>& columns,
                                                   double row_px, const MonteCarloOptions& options) {
  if (options.draws < 2 || options.draws > 100000000)
    throw InputError("uncertainty: draws must be in [2, 1e8]");
  const Model m = make_model(setup, light_index, row_px);
  const Inputs x0 = m.nominal();
  const Inputs u = m.sigmas(sigmas);
  // The same draws for every light: inputs shared by all lights come first, then θ_L, d_L, e
  // of each light in setup order (so light j's draws do not depend on which light is asked).
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Model::Prepared> draws;
  draws.reserve(options.draws);
  for (int d = 0; d < options.draws; ++d) {
    Inputs x = x0;
    for (int k = 0; k < 4; ++k) x[k] += u[k] * normal(rng);
    for (std::size_t j = 0; j < setup.lights.size(); ++j) {
      const double z0 = normal(rng), z1 = normal(rng), z2 = normal(rng);
      if (static_cast<int>(j) != light_index) continue;
      x[4] += u[4] * z0;
      x[5] += u[5] * z1;
      x[6] += u[6] * z2;
    }
    draws.push_back(m.prepare(x));
  }
  std::vector<AngleUncertainty> out(columns.size());
  const auto one = [&](std::size_t c) {
    AngleUncertainty& r = out[c];
    r.column = columns[c];
    std::array<std::vector<double>, 3> v;
    for (auto& e : v) e.reserve(draws.size());
    for (const Model::Prepared& p : draws) {
      const auto f = Model::eval(p, columns[c], row_px);
      if (!f) {
        ++r.missed_draws;
        continue;
      }
      for (int q = 0; q < 3; ++q) v[q].push_back(rad_to_deg((*f)[q]));
    }
    if (v[0].size() < 2 || 100 * r.missed_draws > static_cast<int>(draws.size())) return;
    r.valid = true;
    const auto summarise = [&](std::vector<double>& s, double& mean, double& sd, double& lo, double& hi) {
      const double n = static_cast<double>(s.size());
      double sum = 0;
      for (double e : s) sum += e;
      mean = sum / n;
      double ss = 0;
      for (double e : s) ss += (e - mean) * (e - mean);
      sd = std::sqrt(ss / (n - 1.0));  // [JCGM101:2008, Eq 23]
      // [JCGM101:2008, §7.7]: the 2.5 % and 97.5 % quantiles of the sorted draws.
      std::sort(s.begin(), s.end());
      const auto q = [&](double p) {
        const double pos = p * (n - 1.0);
        const std::size_t i = static_cast<std::size_t>(std::floor(pos));
        const double t = pos - static_cast<double>(i);
        return i + 1 < s.size() ? s[i] * (1 - t) + s[i + 1] * t : s[i];
      };
      lo = q(0.025);
      hi = q(0.975);
    };
    summarise(v[0], r.theta_s_deg, r.u_theta_s_deg, r.lo95_theta_s_deg, r.hi95_theta_s_deg);
    summarise(v[1], r.inplane_i_deg, r.u_inplane_i_deg, r.lo95_inplane_i_deg, r.hi95_inplane_i_deg);
    summarise(v[2], r.inplane_r_deg, r.u_inplane_r_deg, r.lo95_inplane_r_deg, r.hi95_inplane_r_deg);
  };
  if (options.parallel) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, columns.size()), [&](const auto& br) {
      for (std::size_t c = br.begin(); c != br.end(); ++c) one(c);
    });
  } else {
    for (std::size_t c = 0; c < columns.size(); ++c) one(c);
  }
  return out;
}

}  // namespace photogonio::geometry
