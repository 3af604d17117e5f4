// The fitted parameters with their standard uncertainties, what the data do not determine, and
// how well each model describes the material (χ²/dof, ΔErr_p, ΔE figures).
#include <cmath>

#include "photogonio/report/html.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

namespace {

std::string json_number(const nlohmann::json& j) {
  if (j.is_number_integer()) return std::to_string(j.get<long long>());
  if (j.is_number()) return fmt(j.get<double>());
  if (j.is_null()) return "–";
  if (j.is_string()) return j.get<std::string>();
  return j.dump();
}

std::string cell(const std::string& metric, const std::string& text) {
  return "<td data-metric=\"" + metric + "\">" + html_escape(text) + "</td>";
}

// The overview: one row per fit, the figures summary.md prints (same digits: 4 significant).
std::string quality_table(const RunData& run, const std::vector<FitEvaluation>& fits) {
  std::string s =
      "<table class=\"fits\"><thead><tr><th>model</th><th>file</th><th>cost</th><th>cost value</th>"
      "<th>ΔErr_p mean (%)</th>";
  if (run.samples)
    for (const auto& c : run.samples->channels) s += "<th>ΔErr_p " + html_escape(c) + " (%)</th>";
  s += "<th>ΔE00 mean</th><th>ΔE_u'v' mean</th><th>χ²/dof</th><th>evaluations</th><th>time "
       "(s)</th></tr></thead>"
       "<tbody>";
  for (const auto& e : fits) {
    const auto& j = e.fit->json;
    std::string cost = "–", value = "–";
    if (j.contains("cost") && j["cost"].is_object()) {
      cost = j["cost"].value("name", std::string("–"));
      if (j["cost"].contains("value")) value = json_number(j["cost"]["value"]);
    }
    s += "<tr data-model=\"" + html_escape(e.fit->label) + "\"><td>" + html_escape(e.fit->label) +
         "</td><td>" + html_escape(e.fit->path.filename().string()) + "</td><td>" + html_escape(cost) +
         "</td>" + cell("cost_value", value);
    const auto* m = e.metrics ? &*e.metrics : nullptr;
    s += cell("delta_err_p_mean", m ? fmt(m->delta_err_p_mean) : "–");
    if (run.samples)
      for (std::size_t c = 0; c < run.samples->channel_count(); ++c)
        s += cell("delta_err_p_" + run.samples->channels[c],
                  m && c < m->delta_err_p.size() ? fmt(m->delta_err_p[c]) : "–");
    s += cell("de00_mean", m && m->colour ? fmt(m->colour->de00_mean) : "–");
    s += cell("duv_mean", m && m->colour ? fmt(m->colour->duv_mean) : "–");
    s += cell("chi2_per_dof", e.chi2_per_dof ? fmt(*e.chi2_per_dof) : "–");
    s += cell("evaluations", j.contains("evaluations") ? json_number(j["evaluations"]) : "–");
    s += cell("time_s", j.contains("time_s") ? json_number(j["time_s"]) : "–");
    s += "</tr>";
  }
  return s + "</tbody></table>";
}

}  // namespace

std::string parameters_section(const RunData& run, const std::vector<FitEvaluation>& fits) {
  if (run.fits.empty()) return unavailable("no FitResult JSON in the run directory");
  std::string body = paragraph(
      "How well each fitted model describes the measurement, on every usable sample (ΔErr_p [Sole2019, "
      "Eq 3.5] in percent; ΔE00 and ΔE_u'v' of the colours through " +
      (run.matrix ? run.matrix->how : std::string("– (no M̂)")) +
      "; χ²/dof = Σ((f_m − f_e)/u)²/(n·C − free parameters), ≈ 1 when the model describes the material "
      "within the measurement's uncertainty).");
  body += quality_table(run, fits);
  const FitEvaluation* best = best_fit(fits);
  for (const auto& e : fits) {
    const auto& f = *e.fit;
    const auto& j = f.json;
    body += "<h3>" + html_escape(f.label) + "</h3>";
    if (e.chi2_per_dof && chi2_far_above_one(*e.chi2_per_dof, e.dof)) {
      std::string text = "The model " + f.label +
                         " cannot describe this material within the measurement's "
                         "uncertainty: χ²/dof = " +
                         fmt(*e.chi2_per_dof, 3) + ", its residuals are about " +
                         fmt(std::sqrt(*e.chi2_per_dof), 2) + " times the samples' standard uncertainties.";
      if (best && best != &e && best->chi2_per_dof)
        text += " The best model of this run is " + best->fit->label +
                " (χ²/dof = " + fmt(*best->chi2_per_dof, 3) + ").";
      else if (best == &e)
        text +=
            " It is nevertheless the best model of this run: none describes the material within its "
            "uncertainty.";
      body += "<p class=\"verdict\">" + html_escape(text) + "</p>";
    }
    std::vector<std::vector<std::string>> rows;
    if (j.contains("parameters") && j["parameters"].is_array()) {
      for (const auto& p : j["parameters"]) {
        if (!p.is_object()) continue;
        const std::string label = p.value("label", p.value("name", std::string("?")));
        const bool has_value = p.contains("value") && p["value"].is_number();
        const double value = has_value ? p["value"].get<double>() : NAN;
        const bool has_u = p.contains("u") && p["u"].is_number();
        const double u = has_u ? p["u"].get<double>() : NAN;
        const double lower = p.value("lower", NAN), upper = p.value("upper", NAN);
        const std::string status = p.value("status", std::string("free"));
        std::string estimate = has_value ? fmt(value) : "–", note;
        // A uniform distribution over the bounds has standard deviation (upper − lower)/√12: a u
        // as large says the data leave the parameter anywhere in its range.
        const bool beyond_range =
            has_u && std::isfinite(upper - lower) && u > (upper - lower) / std::sqrt(12.0);
        if (status != "free") {
          note = "not fitted (" + status + ")";
        } else if (p.value("ill_conditioned", false) || beyond_range) {
          note = "not determined by the data: the samples constrain it too weakly to give an uncertainty";
        } else if (p.value("at_bound", false)) {
          estimate += has_u ? " ± " + fmt(u, 2) : "";
          note =
              "at its bound: the optimum lies outside the allowed range, its uncertainty is not meaningful";
        } else if (has_u) {
          estimate += " ± " + fmt(u, 2);
        } else {
          note = "no uncertainty estimated";
        }
        rows.push_back({label, estimate, fmt(lower) + " … " + fmt(upper), note});
      }
    } else {
      const auto& specs = f.model->param_specs();
      for (std::size_t k = 0; k < specs.size(); ++k) {
        const std::size_t count = specs[k].per_channel ? f.model->channel_count() : 1;
        for (std::size_t c = 0; c < count; ++c)
          rows.push_back({specs[k].name + (specs[k].per_channel ? "[" + f.model->channels()[c] + "]" : ""),
                          fmt(f.model->params()[f.model->param_offset(k) + c]),
                          fmt(specs[k].lower) + " … " + fmt(specs[k].upper),
                          "the file holds the model only: no uncertainty"});
      }
    }
    body += html_table({"parameter", "value ± standard uncertainty", "bounds", "note"}, rows);
  }
  if (run.summary) {
    const auto& s = *run.summary;
    body += "<details><summary>Summary table (" +
            html_escape(std::filesystem::path(s.source).filename().string()) + ")</summary>" +
            html_table(s.header, s.rows) + "</details>";
  }
  return body;
}

}  // namespace photogonio::report
