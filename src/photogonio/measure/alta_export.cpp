#include "photogonio/measure/alta_export.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "photogonio/brdf/merl.h"
#include "photogonio/core/error.h"
#include "photogonio/core/units.h"

namespace photogonio::measure {
namespace {

std::string param_out_name(const std::vector<std::string>& channels, const std::string& source) {
  if (channels.size() == 1) return "INV_STERADIAN";
  if (channels.size() == 3) {
    if (channels[0] == "X" && channels[1] == "Y" && channels[2] == "Z") return "XYZ_COLOR";
    return "RGB_COLOR";
  }
  throw InputError(source, 0, "channels",
                   std::to_string(channels.size()) +
                       " channels: ALTA's outputs are 1 value (INV_STERADIAN) or 3 (RGB_COLOR, XYZ_COLOR)");
}

// Shortest text that reads back to the same double.
void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, r.ptr);
}

std::string header(int n_in, AltaParamIn param_in, const std::vector<std::string>& channels,
                   const std::string& source, const std::string& description, const std::string& extra) {
  const std::string out_name = param_out_name(channels, source);
  std::string h = "#DIM " + std::to_string(n_in) + " " + std::to_string(channels.size()) + "\n";
  h += std::string("#PARAM_IN ") + (param_in == AltaParamIn::cartesian ? "CARTESIAN" : "RUSIN_TH_TD_PD") +
       "\n";
  h += "#PARAM_OUT " + out_name + "\n";
  h += "# photogonio: " + description + "\n";
  h += "# values: f_r in 1/sr per channel (";
  for (std::size_t c = 0; c < channels.size(); ++c) h += (c ? ", " : "") + channels[c];
  h += ")\n";
  h += param_in == AltaParamIn::cartesian
           ? "# inputs: l_x l_y l_z v_x v_y v_z (unit vectors, surface frame, z = normal)\n"
           : "# inputs: theta_h theta_d phi_d in radians (Rusinkiewicz half/difference angles)\n";
  if (!extra.empty()) h += "# " + extra + "\n";
  h += "#ALTA END HEADER\n";
  return h;
}

void append_row(std::string& out, AltaParamIn param_in, const Eigen::Vector3d& l, const Eigen::Vector3d& v,
                const double* values, std::size_t n_values, std::ptrdiff_t stride) {
  if (param_in == AltaParamIn::cartesian) {
    for (int k = 0; k < 3; ++k) append_number(out, l[k]), out += ' ';
    for (int k = 0; k < 3; ++k) append_number(out, v[k]), out += ' ';
  } else {
    const auto a = brdf::half_diff_angles(l, v);
    append_number(out, a.theta_h), out += ' ';
    append_number(out, a.theta_d), out += ' ';
    append_number(out, a.phi_d), out += ' ';
  }
  for (std::size_t c = 0; c < n_values; ++c) {
    if (c) out += ' ';
    append_number(out, values[static_cast<std::ptrdiff_t>(c) * stride]);
  }
  out += '\n';
}

int input_count(AltaParamIn p) { return p == AltaParamIn::cartesian ? 6 : 3; }

}  // namespace

std::string alta_from_table(const SampleTable& table, AltaParamIn param_in, const std::string& description) {
  std::string out = header(input_count(param_in), param_in, table.channels, description, description,
                           std::to_string(table.size()) + " samples, one row each, in the table's order");
  const std::size_t nc = table.channel_count();
  std::vector<double> f(nc);
  const auto d = table.directions();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    for (std::size_t c = 0; c < nc; ++c) f[c] = table.brdf(i, c);
    append_row(out, param_in, {d.lx[r], d.ly[r], d.lz[r]}, {d.vx[r], d.vy[r], d.vz[r]}, f.data(), nc, 1);
  }
  return out;
}

std::string alta_from_model(const brdf::Model& model, AltaParamIn param_in, const AltaGrid& grid,
                            const std::string& description) {
  if (grid.theta_h < 1 || grid.theta_d < 1 || grid.phi_d < 1)
    throw InputError("--grid", 0, "", "every grid count must be at least 1");
  brdf::DirectionBatch dirs;
  dirs.resize(static_cast<std::size_t>(grid.theta_h) * grid.theta_d * grid.phi_d);
  std::size_t n = 0;
  for (int i = 0; i < grid.theta_h; ++i)
    for (int j = 0; j < grid.theta_d; ++j)
      for (int k = 0; k < grid.phi_d; ++k) {
        const brdf::HalfDiffAngles a{(i + 0.5) / grid.theta_h * kPi / 2, 0.0,
                                     (j + 0.5) / grid.theta_d * kPi / 2, (k + 0.5) / grid.phi_d * kPi};
        Eigen::Vector3d l, v;
        brdf::from_half_diff(a, l, v);
        if (!(l.z() > 0.0 && v.z() > 0.0)) continue;
        dirs.set(n++, l.normalized(), v.normalized());
      }
  {
    brdf::DirectionBatch used;
    used.resize(n);
    for (std::size_t r = 0; r < n; ++r)
      used.set(r, {dirs.lx[r], dirs.ly[r], dirs.lz[r]}, {dirs.vx[r], dirs.vy[r], dirs.vz[r]});
    dirs = std::move(used);
  }
  Eigen::ArrayXXd f(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(model.channel_count()));
  model.eval(dirs, f);
  const std::string grid_text = "grid: theta_h " + std::to_string(grid.theta_h) + " x theta_d " +
                                std::to_string(grid.theta_d) + " x phi_d " + std::to_string(grid.phi_d) +
                                " cell centres over [0, pi/2) x [0, pi/2) x [0, pi), phi_h = 0; " +
                                std::to_string(n) + " pairs above the surface";
  std::string out =
      header(input_count(param_in), param_in, model.channels(), description, description, grid_text);
  out.reserve(out.size() + n * 80);
  for (std::size_t r = 0; r < n; ++r) {
    const auto ri = static_cast<Eigen::Index>(r);
    append_row(out, param_in, {dirs.lx[ri], dirs.ly[ri], dirs.lz[ri]},
               {dirs.vx[ri], dirs.vy[ri], dirs.vz[ri]}, &f(ri, 0), model.channel_count(), f.rows());
  }
  return out;
}

}  // namespace photogonio::measure
