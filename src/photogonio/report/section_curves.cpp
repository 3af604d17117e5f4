// Measured and fitted f_r against the in-plane θ_r per light ([Sole2019, Fig 9–12]) and the
// residuals normalised by the samples' uncertainty.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "photogonio/report/html.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

std::string curves_section(const RunData& run, const std::vector<FitEvaluation>& fits, PageCounters& page) {
  if (!run.samples) return unavailable("no samples.csv in the run directory");
  const auto& t = *run.samples;
  std::vector<const FitEvaluation*> fitted;
  for (const auto& e : fits)
    if (e.values) fitted.push_back(&e);
  std::string body = paragraph(
      "Per light: the measured BRDF f_r (black points, with ± one standard uncertainty u) and every "
      "fitted model (lines) against the signed in-plane reflection angle θ_r, one panel per camera "
      "channel, on a logarithmic f_r axis (thesis Fig 9–12).");
  const std::size_t nc = t.channel_count();
  for (const auto& id : t.light_ids()) {
    std::vector<std::size_t> rows;
    double theta_l = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t.light_id[i] == id && t.flags[i] == 0) {
        rows.push_back(i);
        theta_l = t.theta_l_deg[i];
      }
    std::sort(rows.begin(), rows.end(),
              [&](auto a, auto b) { return t.inplane_r_deg[a] < t.inplane_r_deg[b]; });
    if (rows.empty()) continue;
    Plot p;
    p.width_px = nc > 1 ? 1150 : 760;
    p.height_px = 470;
    std::ostringstream d;
    for (auto i : rows) {
      d << t.inplane_r_deg[i];
      for (std::size_t c = 0; c < nc; ++c) d << " " << t.brdf(i, c) << " " << t.u_brdf(i, c);
      for (const auto* e : fitted)
        for (std::size_t c = 0; c < nc; ++c)
          d << " " << (*e->values)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c));
      d << "\n";
    }
    p.data["curve.dat"] = d.str();
    std::ostringstream s;
    s << "set multiplot layout 1," << nc << " title "
      << gp_quote("light " + id + " (θ_L = " + fmt(theta_l) + "°)") << "\n"
      << "set logscale y\nset format y '10^{%L}'\nset xlabel 'signed in-plane θ_r (deg)'\n"
      << "set ylabel 'f_r (sr^{-1})'\nset key outside below center horizontal font ',10'\n";
    for (std::size_t c = 0; c < nc; ++c) {
      s << "set title " << gp_quote("channel " + t.channels[c]) << "\n";
      s << "plot ";
      for (std::size_t k = 0; k < fitted.size(); ++k)
        s << "'curve.dat' using 1:" << 2 + 2 * nc + k * nc + c << " with lines lt " << k + 1 << " title "
          << gp_quote(fitted[k]->fit->label) << ", ";
      s << "'curve.dat' using 1:" << 2 + 2 * c << ":" << 3 + 2 * c
        << " with yerrorbars pt 7 ps 0.35 lc rgb '#000000' title 'measured ± u'\n";
    }
    s << "unset multiplot\n";
    p.script = s.str();
    body += plot_figure(p,
                        "Light " + id +
                            ": measured f_r ± u (points) and the fitted models (lines) against "
                            "the in-plane θ_r, per channel",
                        page);
  }
  if (fitted.empty()) body += "<p class=\"note\">No fitted model with the samples' channels.</p>";
  return body;
}

std::string residuals_section(const RunData& run, const std::vector<FitEvaluation>& fits,
                              PageCounters& page) {
  if (!run.samples) return unavailable("no samples.csv in the run directory");
  const auto& t = *run.samples;
  if (run.fits.empty()) return unavailable("no fitted models in the run directory");
  std::size_t with_u = 0, usable = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!t.flags[i])
      for (std::size_t c = 0; c < t.channel_count(); ++c) {
        ++usable;
        with_u += t.u_brdf(i, c) > 0.0;
      }
  const bool z = with_u > 0;
  Plot p;
  std::ostringstream script;
  std::vector<std::vector<std::string>> table;
  int k = 0;
  std::vector<std::string> panels;
  for (const auto& e : fits) {
    if (!e.values) continue;
    std::vector<double> res;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t.flags[i]) continue;
      for (std::size_t c = 0; c < t.channel_count(); ++c) {
        const double fm = t.brdf(i, c),
                     fe = (*e.values)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c));
        const double u = t.u_brdf(i, c);
        if (z) {
          if (u > 0.0) res.push_back((fm - fe) / u);
        } else if (fm > 0.0) {
          res.push_back((fm - fe) / fm);
        }
      }
    }
    if (res.empty()) continue;
    std::vector<double> sorted = res;
    std::sort(sorted.begin(), sorted.end());
    double ss = 0.0;
    std::size_t within = 0;
    for (double r : res) {
      ss += r * r;
      within += std::abs(r) <= 2.0;
    }
    const double n = static_cast<double>(res.size());
    if (z)
      table.push_back({e.fit->label, std::to_string(res.size()), fmt(std::sqrt(ss / n), 3),
                       fmt(100.0 * static_cast<double>(within) / n, 3), fmt(sorted[res.size() / 2], 3)});
    const double lo = sorted[sorted.size() / 100], hi = sorted[sorted.size() - 1 - sorted.size() / 100];
    const int bins = 40;
    const double width = std::max(1e-12, (hi - lo) / bins);
    std::vector<int> counts(bins, 0);
    for (double r : res) {
      const int b = static_cast<int>((r - lo) / width);
      if (b >= 0 && b < bins) ++counts[static_cast<std::size_t>(b)];
    }
    std::ostringstream d;
    for (int b = 0; b < bins; ++b)
      d << lo + (b + 0.5) * width << " " << counts[static_cast<std::size_t>(b)] << "\n";
    const std::string file = "hist" + std::to_string(k) + ".dat";
    p.data[file] = d.str();
    const int top = *std::max_element(counts.begin(), counts.end());
    std::ostringstream panel;
    panel << "set title " << gp_quote(e.fit->label) << "\nset xrange [" << lo << ":" << hi << "]\n"
          << "set yrange [0:" << std::max(1.0, 1.2 * top) << "]\n"
          << "plot '" << file << "' using 1:2 with boxes lt " << k + 1 << " title 'residuals'";
    if (z)  // the standard normal density scaled to the histogram: what honest u and a good model give
      panel << ", " << n * width
            << "*exp(-x*x/2)/sqrt(2*pi) with lines lc rgb '#000000' lw 1.5 dt 2 title 'N(0,1)'";
    panel << "\n";
    panels.push_back(panel.str());
    ++k;
  }
  if (k == 0) return unavailable("no fitted model with the samples' channels");
  const int cols = std::min(3, k), rows = (k + cols - 1) / cols;
  p.width_px = 1150;
  p.height_px = 330 * rows;
  script << "set style fill solid 0.45 noborder\nset boxwidth 0.95 relative\nset samples 400\n"
         << "set key inside top right font ',9'\nset ylabel 'samples × channels'\nset xlabel "
         << (z ? "'z = (f_m − f_e) / u(f_m)'" : "'(f_m − f_e) / f_m'") << "\n"
         << "set multiplot layout " << rows << "," << cols << "\n";
  for (const auto& s : panels) script << s;
  script << "unset multiplot\n";
  p.script = script.str();
  std::string text =
      z ? "Histograms of the residuals of every usable sample and channel normalised by the sample's "
          "standard uncertainty, z = (f_m − f_e)/u(f_m) (" +
              std::to_string(with_u) + " of " + std::to_string(usable) +
              " carry u; those without are left out). A model that describes the material within the "
              "measurement's uncertainty gives z ≈ N(0, 1) (dashed). Each panel shows its model's "
              "central 98 %."
        : "Histograms of the residuals of every usable sample and channel relative to the measured value, "
          "(f_m − f_e)/f_m: no sample carries a standard uncertainty. Each panel shows its model's central "
          "98 %.";
  std::string body =
      paragraph(text) + plot_figure(p,
                                    z ? "Residuals z = (f_m − f_e)/u per model, with N(0,1) for reference"
                                      : "Relative residuals (f_m − f_e)/f_m per model",
                                    page);
  if (z) body += html_table({"model", "residuals", "rms z", "|z| ≤ 2 (%)", "median z"}, table);
  return body;
}

}  // namespace photogonio::report
