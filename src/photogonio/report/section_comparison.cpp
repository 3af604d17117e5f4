// Our samples against a (virtual) gonio-spectrophotometer: CIE Y of ours and of the instrument
// against the in-plane θ_r per light ([PaperVI, Fig 6], [PaperIII, Eq 15]) and the per-light
// differences (gonio/compare_run.h writes the files).
#include <algorithm>
#include <map>
#include <sstream>

#include "photogonio/core/error.h"
#include "photogonio/report/html.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

std::string comparison_section(const RunData& run, PageCounters& page) {
  if (!run.comparison_samples)
    return unavailable(
        "no comparison with a reference instrument in the run directory (photogonio compare … --out "
        "DIR/comparison)");
  const auto& t = *run.comparison_samples;
  const auto& s = run.comparison_summary;
  std::string instrument = "the reference instrument";
  if (s.is_object() && s.contains("reference") && s["reference"].is_object())
    instrument = s["reference"].value("instrument", instrument);
  // A name cut at a comma of its comment line ("… (virtual"): close the bracket.
  if (std::count(instrument.begin(), instrument.end(), '(') >
      std::count(instrument.begin(), instrument.end(), ')'))
    instrument += ")";
  std::string body;
  if (t.has_column("Y_ours") && t.has_column("Y_ref")) {
    std::map<std::string, std::ostringstream> per_light;
    std::vector<std::string> order;
    try {
      const auto li = t.column_index("light_id"), ui = t.column_index("used");
      for (std::size_t r = 0; r < t.row_count(); ++r) {
        if (t.text(r, ui) != "1" && t.text(r, ui) != "true") continue;
        const std::string id = t.text(r, li);
        if (!per_light.count(id)) order.push_back(id);
        per_light[id] << t.number(r, "inplane_r_deg") << " " << t.number(r, "Y_ours") << " "
                      << (t.has_column("u_Y_ours") ? t.number(r, "u_Y_ours") : 0.0) << " "
                      << t.number(r, "Y_ref") << "\n";
      }
    } catch (const InputError& e) {
      page.notes.push_back(std::string("comparison plot: ") + e.what());
      per_light.clear();
    }
    if (!per_light.empty()) {
      Plot p;
      p.width_px = 1150;
      p.height_px = 560;
      std::ostringstream cmd;
      cmd << "plot ";
      int k = 0;
      for (const auto& id : order) {
        const std::string f = "light" + std::to_string(k) + ".dat";
        p.data[f] = per_light[id].str();
        cmd << (k ? ", " : "") << "'" << f << "' using 1:4 with lines lt " << k + 1 << " title "
            << gp_quote(instrument + ", light " + id);
        ++k;
      }
      k = 0;
      for (const auto& id : order) {
        cmd << ", 'light" << k << ".dat' using 1:2:3 with yerrorbars pt 7 ps 0.4 lt " << k + 1 << " title "
            << gp_quote("ours ± u, light " + id);
        ++k;
      }
      p.script =
          "set xlabel 'signed in-plane θ_r (deg)'\nset ylabel 'CIE Y (perfect diffuser = 1)'\n"
          "set logscale y\nset format y '10^{%L}'\nset key outside right top font ',9'\n" +
          cmd.str() + "\n";
      body +=
          paragraph(
              "CIE Y of every compared sample: ours (points with ± u) and the reference instrument's (" +
              instrument + ", interpolated onto the same (θ_i, θ_r); lines), per light (Paper VI Fig 6).") +
          plot_figure(p, "CIE Y against the in-plane θ_r: ours and " + instrument + ", per light", page);
    }
  }
  if (run.comparison_lights) {
    const auto& l = *run.comparison_lights;
    std::vector<std::string> cols{"light_id", "theta_l_deg", "compared"};
    for (const auto& h : l.header)
      if (h.rfind("delta_err_p_", 0) == 0 || h == "mean_abs_rel_dy_pct" || h == "mean_delta_uv" ||
          h == "mean_delta_e00")
        cols.push_back(h);
    std::vector<std::vector<std::string>> rows;
    for (std::size_t r = 0; r < l.row_count(); ++r) {
      std::vector<std::string> row;
      for (const auto& c : cols) {
        if (!l.has_column(c)) {
          row.push_back("–");
          continue;
        }
        const std::string& v = l.text(r, l.column_index(c));
        try {
          row.push_back(c == "light_id" ? v : fmt(l.number(r, c), 4));
        } catch (const InputError&) {
          row.push_back(v.empty() || v == "nan" ? "–" : v);
        }
      }
      rows.push_back(row);
    }
    std::vector<std::string> head;
    for (const auto& c : cols) {
      if (c == "light_id")
        head.push_back("light");
      else if (c == "theta_l_deg")
        head.push_back("θ_L (deg)");
      else if (c == "mean_abs_rel_dy_pct")
        head.push_back("mean |ΔY|/Y (%)");
      else if (c == "mean_delta_uv")
        head.push_back("mean ΔE_u'v'");
      else if (c == "mean_delta_e00")
        head.push_back("mean ΔE00");
      else if (c.rfind("delta_err_p_", 0) == 0)
        head.push_back("ΔErr_p " + c.substr(12) + " (%)");
      else
        head.push_back(c);
    }
    body += "<h3>Differences per light (ours against " + html_escape(instrument) + ")</h3>" +
            html_table(head, rows);
  }
  return body;
}

}  // namespace photogonio::report
