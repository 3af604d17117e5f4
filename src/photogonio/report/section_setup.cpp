// The setup and capture (the setup file as TOML, the capture per light, provenance collapsed)
// and the (θ_i, θ_r) coverage.
#include <algorithm>
#include <sstream>

#include "photogonio/report/html.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

namespace {

std::string toml_value(const nlohmann::json& v) {
  if (v.is_string()) return nlohmann::json(v.get<std::string>()).dump();
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + toml_value(v[k]);
    return s + "]";
  }
  return v.dump();
}

// A JSON object as TOML: scalars and arrays as `key = value`, objects as [tables].
void to_toml(const nlohmann::json& j, const std::string& prefix, std::string& out) {
  for (const auto& [key, val] : j.items())
    if (!val.is_object()) out += key + " = " + toml_value(val) + "\n";
  for (const auto& [key, val] : j.items())
    if (val.is_object()) {
      const std::string name = prefix.empty() ? key : prefix + "." + key;
      out += "\n[" + name + "]\n";
      to_toml(val, name, out);
    }
}

std::string provenance_details(const std::string& what, const nlohmann::json& provenance) {
  std::string command = provenance.is_object() ? provenance.value("command", std::string()) : "";
  if (command.empty()) command = "(no command recorded)";
  return "<details class=\"provenance\"><summary>" + html_escape(what) + ": <code>" + html_escape(command) +
         "</code></summary><pre>" + html_escape(provenance.dump(2)) + "</pre></details>";
}

}  // namespace

std::string setup_section(const RunData& run, const ReportOptions& options) {
  std::string body;
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"run directory", options.run_label.empty() ? run.dir.string() : options.run_label});
  if (run.samples) {
    const auto& t = *run.samples;
    std::string ch;
    for (const auto& c : t.channels) ch += (ch.empty() ? "" : ", ") + c;
    std::size_t flagged = 0;
    for (auto f : t.flags) flagged += f != 0;
    rows.push_back({"samples", std::to_string(t.size()) + " (" + std::to_string(t.size() - flagged) +
                                   " usable, " + std::to_string(flagged) + " flagged)"});
    rows.push_back({"channels", ch});
    rows.push_back({"quantity", t.quantity});
    rows.push_back({"lights", std::to_string(t.light_ids().size())});
  }
  rows.push_back({"fits", std::to_string(run.fits.size())});
  if (run.matrix) rows.push_back({"camera → XYZ", run.matrix->how});
  body += html_table({"item", "value"}, rows);
  if (run.samples) {
    const auto& t = *run.samples;
    std::vector<std::vector<std::string>> per_light;
    for (const auto& id : t.light_ids()) {
      std::size_t n = 0, good = 0;
      double theta_l = 0.0, lo = 1e9, hi = -1e9;
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (t.light_id[i] != id) continue;
        ++n;
        good += t.flags[i] == 0;
        theta_l = t.theta_l_deg[i];
        lo = std::min(lo, t.inplane_r_deg[i]);
        hi = std::max(hi, t.inplane_r_deg[i]);
      }
      per_light.push_back(
          {id, fmt(theta_l), std::to_string(n), std::to_string(good), fmt(lo, 3) + " … " + fmt(hi, 3)});
    }
    body += "<h3>Capture per light</h3>" +
            html_table({"light", "θ_L (deg)", "samples", "usable", "in-plane θ_r range (deg)"}, per_light);
    const auto& meta = t.metadata;
    if (meta.is_object() && meta.contains("setup")) {
      std::string toml;
      if (meta["setup"].is_string())
        toml = meta["setup"].get<std::string>();
      else if (meta["setup"].is_object())
        to_toml(meta["setup"], "", toml);
      else
        toml = meta["setup"].dump(2);
      body += "<h3>Setup (TOML, as the extraction read it)</h3><pre class=\"toml\"><code>" +
              html_escape(toml) + "</code></pre>";
    }
    if (meta.is_object() && meta.contains("provenance"))
      body += provenance_details("Capture provenance", meta["provenance"]);
  }
  for (const auto& f : run.fits)
    if (f.json.contains("provenance") && f.json["provenance"].is_object()) {
      body += provenance_details("Fit provenance", f.json["provenance"]);
      break;
    }
  if (!options.command.empty()) {
    std::string cmd;
    for (const auto& w : options.command) cmd += (cmd.empty() ? "" : " ") + w;
    body += provenance_details("This report", nlohmann::json{{"command", cmd}});
  }
  return body;
}

std::string coverage_section(const RunData& run, PageCounters& page) {
  if (!run.samples) return unavailable("no samples.csv in the run directory");
  const auto& t = *run.samples;
  Plot p;
  p.width_px = 820;
  p.height_px = 620;
  std::string cmd = "plot ";
  int k = 0;
  for (const auto& id : t.light_ids()) {
    std::ostringstream d;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t.light_id[i] == id) d << t.inplane_i_deg[i] << " " << t.inplane_r_deg[i] << "\n";
    const std::string file = "light" + std::to_string(k) + ".dat";
    p.data[file] = d.str();
    cmd += std::string(k ? ", " : "") + "'" + file + "' using 1:2 with points pt 7 ps 0.45 title " +
           gp_quote("light " + id);
    ++k;
  }
  p.script =
      "set xlabel 'signed in-plane incidence angle θ_i (deg)'\n"
      "set ylabel 'signed in-plane reflection angle θ_r (deg)'\n"
      "set size ratio -1\nset xrange [-90:90]\nset yrange [-90:90]\nset xtics 30\nset ytics 30\n"
      "set arrow from -90,90 to 90,-90 nohead dt 2 lc rgb '#888888'\n"
      "set label 'specular θ_r = −θ_i' at 40,-60 textcolor rgb '#666666'\n" +
      cmd;
  return paragraph(
             "Each light's samples in the plane of incidence: every point is one sample (one column of "
             "one light's image); the dashed line is the specular direction (thesis Fig 3.11, Paper VI "
             "Fig 5).") +
         plot_figure(p, "Coverage: signed in-plane θ_r against θ_i of every sample, one colour per light",
                     page);
}

}  // namespace photogonio::report
