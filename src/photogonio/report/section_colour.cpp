// The colour chain: camera sensitivities → M̂ [PaperII, Eq 5] → the ColorChecker evaluation
// [PaperII]; and the u'v' chromaticity of measured and fitted samples [PaperVI, Fig 8, Eq 13].
#include <sstream>

#include "photogonio/colour/colorimetry.h"
#include "photogonio/colour/observer.h"
#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/fit/fit.h"
#include "photogonio/report/html.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

namespace {

std::string matrix_table(const colour::ColourMatrix& m) {
  std::vector<std::string> head{""};
  for (const auto& c : m.channels) head.push_back(c);
  std::vector<std::vector<std::string>> rows;
  const char* xyz[3] = {"X", "Y", "Z"};
  for (int r = 0; r < 3; ++r) {
    std::vector<std::string> row{xyz[r]};
    for (Eigen::Index c = 0; c < m.to_xyz.cols(); ++c) row.push_back(fmt(m.to_xyz(r, c), 5));
    rows.push_back(row);
  }
  return html_table(head, rows);
}

std::string sensitivity_plot(const colour::Camera& camera, const colour::ColourMatrix& m,
                             PageCounters& page) {
  const auto& cmf = colour::cmf(colour::parse_observer(m.observer.empty() ? "1931-2" : m.observer));
  std::ostringstream d;
  const auto& grid = camera.sensitivity.front().wavelength_nm;
  for (double wl : grid) {
    d << wl;
    std::vector<double> q;
    for (const auto& s : camera.sensitivity) q.push_back(s.at(wl));
    for (double v : q) d << " " << v;
    const double target[3] = {cmf.x.at(wl), cmf.y.at(wl), cmf.z.at(wl)};
    for (int r = 0; r < 3; ++r) {
      double fitted = 0.0;
      for (std::size_t k = 0; k < q.size() && k < static_cast<std::size_t>(m.to_xyz.cols()); ++k)
        fitted += m.to_xyz(r, static_cast<Eigen::Index>(k)) * q[k];
      d << " " << target[r] << " " << fitted;
    }
    d << "\n";
  }
  Plot p;
  p.width_px = 1150;
  p.height_px = 420;
  p.data["ssf.dat"] = d.str();
  const std::size_t n = camera.channel_count();
  std::ostringstream s;
  s << "set multiplot layout 1,2\nset bmargin 7\nset xlabel 'wavelength λ (nm)'\nset key outside below "
       "center horizontal\n"
    << "set title 'camera spectral sensitivities'\nset ylabel 'relative sensitivity Q_k(λ)'\nplot ";
  const char* colours[] = {"#d62728", "#2ca02c", "#1f77b4", "#9467bd", "#ff7f0e", "#8c564b"};
  for (std::size_t k = 0; k < n; ++k)
    s << (k ? ", " : "") << "'ssf.dat' using 1:" << 2 + k << " with lines lw 2 lc rgb '" << colours[k % 6]
      << "' title " << gp_quote(camera.channels[k]);
  s << "\nset bmargin 7\nset title 'colour-matching functions and M̂ applied to the sensitivities'\n"
    << "set ylabel 'tristimulus weight (1)'\nplot ";
  const char* names[3] = {"x̄", "ȳ", "z̄"};
  const char* cols3[3] = {"#d62728", "#2ca02c", "#1f77b4"};
  for (int r = 0; r < 3; ++r)
    s << (r ? ", " : "") << "'ssf.dat' using 1:" << 2 + n + 2 * r << " with lines lw 2 lc rgb '" << cols3[r]
      << "' title '" << names[r] << " (CIE)', 'ssf.dat' using 1:" << 3 + n + 2 * r
      << " with lines lw 2 dt 2 lc rgb '" << cols3[r] << "' title '" << names[r] << " ≈ Σ_k M̂ Q_k'";
  s << "\nunset multiplot\n";
  p.script = s.str();
  return plot_figure(p,
                     "Left: the camera's spectral sensitivities Q_k(λ). Right: the CIE colour-matching "
                     "functions (solid) and their least-squares estimate from the sensitivities through M̂ "
                     "(dashed) [PaperII, Eq 5]",
                     page);
}

std::string checker_plot(const CsvTable& t, PageCounters& page) {
  if (!t.has_column("patch") || !t.has_column("dE00") || !t.has_column("dE_ab")) return "";
  std::ostringstream d;
  for (std::size_t r = 0; r < t.row_count(); ++r)
    d << r << " " << t.number(r, "dE_ab") << " " << t.number(r, "dE00") << " \""
      << t.text(r, t.column_index("patch")) << "\"\n";
  Plot p;
  p.width_px = 1150;
  p.height_px = 430;
  p.data["checker.dat"] = d.str();
  p.script =
      "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.7 border -1\n"
      "set boxwidth 0.9\nset xtics rotate by -45 font ',9' noenhanced\nset grid y\nset grid noxtics\n"
      "set ylabel 'colour difference'\nset xlabel 'ColorChecker patch'\nset yrange [0:*]\n"
      "plot 'checker.dat' using 2:xtic(4) title 'ΔE*_{ab}', '' using 3 title 'ΔE_{00}'\n";
  return plot_figure(p,
                     "ColorChecker: ΔE*ab and ΔE00 of every patch between its reference and its camera "
                     "values through M̂",
                     page);
}

}  // namespace

std::string colour_section(const RunData& run, PageCounters& page) {
  std::string body;
  if (!run.matrix) return unavailable("the run has no colour matrix M̂ and the channels are not three");
  const auto& m = run.matrix->matrix;
  if (!run.matrix->measured) {
    body += unavailable(
        "no colour calibration in the run directory (DIR/colour) and no M̂: every XYZ figure takes the "
        "channels as linear sRGB (D65)");
    return body;
  }
  body += paragraph(
      "The camera → CIE XYZ matrix M̂ (XYZ = M̂ · camera values) used for every XYZ-derived figure "
      "of this report: " +
      run.matrix->how + "; method " + (m.method.empty() ? "–" : m.method) + ", observer " + m.observer +
      ", relative residual " + fmt(100.0 * m.residual_relative, 3) + " %.");
  body += matrix_table(m);
  if (run.camera && run.camera->channels == m.channels) body += sensitivity_plot(*run.camera, m, page);
  if (run.checker_patches && !run.checker_summary.is_null()) {
    const auto& s = run.checker_summary;
    auto stat = [&](const char* key, const char* what) -> std::vector<std::string> {
      if (!s.contains(key)) return {what, "–", "–", "–", "–"};
      const auto& v = s[key];
      return {what, fmt(v.value("mean", 0.0), 3), fmt(v.value("median", 0.0), 3), fmt(v.value("max", 0.0), 3),
              v.value("max_patch", std::string())};
    };
    body += "<h3>ColorChecker evaluation</h3>" +
            paragraph(
                "The 24 patches of the ColorChecker Classic [Pascale2006] under the capture's light, "
                "their camera values mapped by M̂ to XYZ and compared with the reference XYZ in CIELAB "
                "(camera values scaled by " +
                s.value("camera_scaling", std::string("–")) + "), Paper II.") +
            html_table({"difference", "mean", "median", "max", "worst patch"},
                       {stat("dE_ab", "ΔE*ab"), stat("dE00", "ΔE00")});
    try {
      body += checker_plot(*run.checker_patches, page);
    } catch (const InputError& e) {
      page.notes.push_back(std::string("ColorChecker plot: ") + e.what());
    }
  } else {
    body += paragraph("No ColorChecker evaluation in the run directory (DIR/colour/checker_summary.json).");
  }
  return body;
}

std::string chromaticity_section(const RunData& run, const std::vector<FitEvaluation>& fits,
                                 PageCounters& page) {
  if (!run.samples) return unavailable("no samples.csv in the run directory");
  const auto& t = *run.samples;
  if (!run.matrix)
    return unavailable("the samples have " + std::to_string(t.channel_count()) +
                       " channels and no colour matrix");
  const auto& m = run.matrix->matrix;
  const auto rows = fit::select_rows(t, {}, false);
  auto uv_of = [&](const double* f, Eigen::Index stride) {
    Eigen::VectorXd beta(t.channel_count());
    for (Eigen::Index c = 0; c < beta.size(); ++c) beta[c] = kPi * f[c * stride];
    const Eigen::Vector3d xyz = m.to_xyz * beta;
    return colour::xyz_to_uv({xyz.x(), xyz.y(), xyz.z()});
  };
  Plot p;
  p.width_px = 820;
  p.height_px = 620;
  // The measured cloud first (grey), the fits' chromaticities over it: they lie along a curve
  // inside the measured scatter and would be hidden under it.
  std::string cmd =
      "plot 'measured.dat' using 1:2 with points pt 7 ps 0.35 lc rgb '#9a9a9a' title 'measured'";
  int k = 0;
  std::vector<std::vector<std::string>> table;
  for (const auto& e : fits) {
    if (!e.values) continue;
    std::ostringstream d;
    for (auto i : rows) {
      const auto uv = uv_of(&(*e.values)(static_cast<Eigen::Index>(i), 0), e.values->rows());
      d << uv.u_prime << " " << uv.v_prime << "\n";
    }
    const std::string file = "fit" + std::to_string(k) + ".dat";
    p.data[file] = d.str();
    cmd += ", '" + file + "' using 1:2 with points pt 7 ps 0.5 lt " + std::to_string(k + 1) + " title " +
           gp_quote(e.fit->label + " (fitted)");
    if (e.metrics && e.metrics->colour)
      table.push_back({e.fit->label, fmt(e.metrics->colour->duv_mean), fmt(e.metrics->colour->duv_median),
                       fmt(e.metrics->colour->duv_max), fmt(e.metrics->colour->de00_mean)});
    ++k;
  }
  std::ostringstream md;
  for (auto i : rows) {
    std::vector<double> f(t.channel_count());
    for (std::size_t c = 0; c < f.size(); ++c) f[c] = t.brdf(i, c);
    const auto uv = uv_of(f.data(), 1);
    md << uv.u_prime << " " << uv.v_prime << "\n";
  }
  p.data["measured.dat"] = md.str();
  p.script = "set xlabel \"CIE 1976 u'\"\nset ylabel \"CIE 1976 v'\"\nset size ratio -1\n" + cmd;
  std::string body =
      paragraph(
          "CIE 1976 u'v' chromaticity of every usable sample, measured (black) and as each fitted model "
          "predicts it (circles), Paper VI Fig 8; XYZ from " +
          run.matrix->how + ".") +
      plot_figure(p, "u'v' chromaticity of every usable sample: measured and fitted", page);
  if (!table.empty())
    body += "<h3>ΔE_u'v' between measured and fitted chromaticity [PaperVI, Eq 13]</h3>" +
            html_table({"model", "mean ΔE_u'v'", "median ΔE_u'v'", "max ΔE_u'v'", "mean ΔE00"}, table);
  return body;
}

}  // namespace photogonio::report
