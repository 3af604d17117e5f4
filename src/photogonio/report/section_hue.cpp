// The hue shift of a goniochromatic sample: the CIELAB hue angle h_ab of every usable sample,
// measured and as each fitted model predicts it, against the in-plane θ_r, one panel per light.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "photogonio/colour/colorimetry.h"
#include "photogonio/core/units.h"
#include "photogonio/fit/fit.h"
#include "photogonio/report/html.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

std::string hue_shift_figure(const RunData& run, const std::vector<FitEvaluation>& fits, PageCounters& page) {
  if (!run.samples || !run.matrix) return "";
  const auto& t = *run.samples;
  const auto& m = run.matrix->matrix;
  if (static_cast<std::size_t>(m.to_xyz.cols()) != t.channel_count()) return "";
  // Lab relative to the white β = 1 in every channel, M̂ · 1, as the ΔE00 figures are.
  const Eigen::Vector3d w = m.to_xyz * Eigen::VectorXd::Ones(m.to_xyz.cols());
  const colour::XYZ white{w.x(), w.y(), w.z()};
  auto hue_of = [&](const double* f, Eigen::Index stride) {
    Eigen::VectorXd beta(static_cast<Eigen::Index>(t.channel_count()));
    for (Eigen::Index c = 0; c < beta.size(); ++c) beta[c] = kPi * f[c * stride];
    const Eigen::Vector3d xyz = m.to_xyz * beta;
    return colour::lab_to_lch(colour::xyz_to_lab({xyz.x(), xyz.y(), xyz.z()}, white)).h_deg;
  };
  const auto rows = fit::select_rows(t, {}, false);
  if (rows.empty()) return "";
  std::vector<double> measured(t.size(), 0.0);
  // The measured hues' circular mean: every hue is drawn within ±180° of it, so that a cloud
  // about 0°/360° (reds) is not torn in two.
  double sx = 0.0, sy = 0.0;
  for (auto i : rows) {
    std::vector<double> f(t.channel_count());
    for (std::size_t c = 0; c < f.size(); ++c) f[c] = t.brdf(i, c);
    measured[i] = hue_of(f.data(), 1);
    sx += std::cos(deg_to_rad(measured[i]));
    sy += std::sin(deg_to_rad(measured[i]));
  }
  const double centre = std::fmod(rad_to_deg(std::atan2(sy, sx)) + 360.0, 360.0);
  auto unwrap = [&](double h) { return centre + std::remainder(h - centre, 360.0); };
  std::vector<const FitEvaluation*> fitted;
  for (const auto& e : fits)
    if (e.values) fitted.push_back(&e);
  Plot p;
  std::ostringstream s;
  const auto ids = t.light_ids();
  std::vector<std::string> panels;
  for (const auto& id : ids) {
    std::vector<std::size_t> light_rows;
    double theta_l = 0.0;
    for (auto i : rows)
      if (t.light_id[i] == id) {
        light_rows.push_back(i);
        theta_l = t.theta_l_deg[i];
      }
    if (light_rows.empty()) continue;
    std::sort(light_rows.begin(), light_rows.end(),
              [&](auto a, auto b) { return t.inplane_r_deg[a] < t.inplane_r_deg[b]; });
    std::ostringstream d;
    for (auto i : light_rows) {
      d << t.inplane_r_deg[i] << " " << unwrap(measured[i]);
      for (const auto* e : fitted)
        d << " " << unwrap(hue_of(&(*e->values)(static_cast<Eigen::Index>(i), 0), e->values->rows()));
      d << "\n";
    }
    const std::string file = "hue" + std::to_string(panels.size()) + ".dat";
    p.data[file] = d.str();
    std::ostringstream panel;
    panel << "set title " << gp_quote("light " + id + " (θ_L = " + fmt(theta_l) + "°)") << "\nplot ";
    for (std::size_t k = 0; k < fitted.size(); ++k)
      panel << "'" << file << "' using 1:" << 3 + k << " with lines lw 2 lt " << k + 1 << " title "
            << gp_quote(fitted[k]->fit->label) << ", ";
    panel << "'" << file << "' using 1:2 with points pt 7 ps 0.35 lc rgb '#000000' title 'measured'\n";
    panels.push_back(panel.str());
  }
  if (panels.empty()) return "";
  const int count = static_cast<int>(panels.size());
  const int cols = std::min(3, count), grid_rows = (count + cols - 1) / cols;
  p.width_px = 1150;
  p.height_px = 330 * grid_rows + 60;
  s << "set xlabel 'signed in-plane θ_r (deg)'\nset ylabel 'hue angle h_{ab} (deg)'\n"
    << "set key outside below center horizontal font ',9' samplen 2 width -3\n"
    << "set multiplot layout " << grid_rows << "," << cols << "\n";
  for (const auto& panel : panels) s << panel;
  s << "unset multiplot\n";
  p.script = s.str();
  return "<h3>Hue angle against θ_r</h3>" +
         paragraph(
             "The CIELAB hue angle h_ab = atan2(b*, a*) of every usable sample (Lab of M̂ · π f_r "
             "relative to M̂ · 1, XYZ from " +
             run.matrix->how +
             "), measured (points) and as each fitted model predicts it (lines), against the in-plane "
             "θ_r, one panel per light. A goniochromatic sample's hue changes with angle; a model whose "
             "colour is fixed by its parameters follows it only through the mix of its diffuse and "
             "specular colours. Hues are drawn within ±180° of the measured hues' circular mean (" +
             fmt(centre, 3) + "°).") +
         plot_figure(p, "Hue angle h_ab against θ_r per light: measured and fitted", page);
}

}  // namespace photogonio::report
