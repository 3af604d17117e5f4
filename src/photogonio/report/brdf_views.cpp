#include "photogonio/report/brdf_views.h"

#include <cmath>
#include <sstream>

#include "photogonio/core/units.h"
#include "photogonio/report/html.h"

namespace photogonio::report {

namespace {

// Weights that turn a model's channels into one luminance-like f_r: the Y row of M̂ normalised so
// that equal channels keep their value; the plain mean without M̂.
Eigen::VectorXd luminance_weights(const RunData& run, const brdf::Model& model) {
  const auto n = static_cast<Eigen::Index>(model.channel_count());
  Eigen::VectorXd w = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
  if (run.matrix && run.matrix->matrix.channels == model.channels()) {
    const Eigen::VectorXd y = run.matrix->matrix.to_xyz.row(1).transpose();
    if (std::abs(y.sum()) > 0.0) w = y / y.sum();
  }
  return w;
}

double luminance(const brdf::Model& m, const Eigen::VectorXd& w, const Eigen::Vector3d& l,
                 const Eigen::Vector3d& v) {
  const Eigen::ArrayXd f = m.eval_one(l, v);
  return f.matrix().dot(w);
}

}  // namespace

std::string brdf_views(const RunData& run, PageCounters& page) {
  std::string body;
  std::size_t k = 0;
  for (const auto& f : run.fits) {
    const auto& m = *f.model;
    const Eigen::VectorXd w = luminance_weights(run, m);
    // The in-plane lobe: l at signed θ_i in the x–z plane, v swept over θ_r ∈ [−89°, 89°]; in polar
    // form the angle from the surface (x axis) is 90° − θ_r and the radius f_r.
    Plot polar;
    polar.width_px = 1150;
    polar.height_px = 420;
    std::ostringstream s;
    s << "set multiplot layout 1,3 title " << gp_quote(f.label + ": in-plane lobe") << "\n"
      << "unset grid\nset polar\nset angles degrees\nset size ratio -1\nset border 0\nunset xtics\nunset "
         "ytics\n"
      << "set grid polar 30 lc rgb '#d8d8d8'\nset rtics axis scale 0.5 font ',9'\nset key off\n";
    for (const double theta_i : {0.0, 30.0, 60.0}) {
      std::ostringstream d;
      const Eigen::Vector3d l(std::sin(deg_to_rad(theta_i)), 0.0, std::cos(deg_to_rad(theta_i)));
      double peak = 0.0;
      for (double tr = -89.0; tr <= 89.0; tr += 0.5) {
        const Eigen::Vector3d v(std::sin(deg_to_rad(tr)), 0.0, std::cos(deg_to_rad(tr)));
        const double fr = luminance(m, w, l, v);
        peak = std::max(peak, fr);
        d << 90.0 - tr << " " << fr << "\n";
      }
      const std::string file = "lobe" + std::to_string(static_cast<int>(theta_i)) + ".dat";
      polar.data[file] = d.str();
      const double r = peak > 0.0 ? 1.05 * peak : 1.0;
      s << "set title " << gp_quote("θ_i = " + fmt(theta_i) + "°") << "\nset rrange [0:" << r << "]\n"
        << "set xrange [" << -r << ":" << r << "]\nset yrange [0:" << r << "]\n"
        << "set arrow 1 from " << r * std::sin(deg_to_rad(theta_i)) << ","
        << r * std::cos(deg_to_rad(theta_i)) << " to 0,0 lc rgb '#888888' dt 2 filled\n"
        << "plot '" << file << "' using 1:2 with lines lw 2 lt " << k + 1 << "\n";
    }
    s << "unset multiplot\n";
    polar.script = s.str();
    body += plot_figure(
        polar,
        f.label +
            ": the in-plane lobe f_r(θ_i, θ_r) in polar form at θ_i = 0°, 30°, 60° "
            "(radius f_r in sr⁻¹ on the axis' scale, angle θ_r from the normal pointing up; dashed arrow: "
            "the incident direction; luminance-weighted over the channels)",
        page);
    // f_r over (θ_h, θ_d) at φ_d = 90° [Rusinkiewicz1998]: with h = (sin θ_h, 0, cos θ_h),
    // l = (sin θ_h cos θ_d, sin θ_d, cos θ_h cos θ_d) and v its mirror image in y.
    Plot map;
    map.width_px = 760;
    map.height_px = 600;
    std::ostringstream d;
    for (int td = 0; td < 90; ++td) {
      for (int th = 0; th < 90; ++th) {
        const double h = deg_to_rad(th + 0.5), dd = deg_to_rad(td + 0.5);
        const Eigen::Vector3d l(std::sin(h) * std::cos(dd), std::sin(dd), std::cos(h) * std::cos(dd));
        const Eigen::Vector3d v(l.x(), -l.y(), l.z());
        const double fr = luminance(m, w, l, v);
        d << th + 0.5 << " " << td + 0.5 << " " << (fr > 0.0 ? std::log10(fr) : -6.0) << "\n";
      }
      d << "\n";
    }
    map.data["map.dat"] = d.str();
    map.script =
        "unset grid\nset xlabel 'half-vector angle θ_h (deg)'\nset ylabel 'difference angle θ_d (deg)'\n"
        "set cblabel 'log_{10} f_r (sr^{-1})'\nset xrange [0:90]\nset yrange [0:90]\nset size ratio -1\n"
        "set xtics 15\nset ytics 15\nset palette defined (0 '#000004', 1 '#51127c', 2 '#b73779', 3 "
        "'#fc8961', "
        "4 '#fcfdbf')\nset key off\nplot 'map.dat' using 1:2:3 with image\n";
    body += plot_figure(map,
                        f.label +
                            ": log₁₀ f_r over the half-vector angle θ_h and the difference angle θ_d "
                            "(φ_d = 90°), as BRDF Explorer and the MERL database show it",
                        page);
    ++k;
  }
  if (body.empty()) return "";
  return "<h3>BRDF views of each fitted model</h3>" +
         paragraph(
             "Each model as a graphics user looks at it: the in-plane lobe in polar form at three "
             "incidence angles, and f_r over (θ_h, θ_d) [Rusinkiewicz1998]. Values are the channels "
             "weighted by the Y row of M̂ (a luminance-like f_r).") +
         body;
}

}  // namespace photogonio::report
