#include <cmath>

#include "photogonio/core/error.h"
#include "photogonio/fit/cost.h"
#include "photogonio/fit/fit.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

std::vector<FitEvaluation> evaluate_fits(const RunData& run) {
  std::vector<FitEvaluation> out;
  for (const auto& f : run.fits) {
    FitEvaluation e;
    e.fit = &f;
    const auto& j = f.json;
    std::size_t free = 0;
    if (j.contains("parameters") && j["parameters"].is_array())
      for (const auto& p : j["parameters"])
        if (p.is_object() && p.value("status", std::string("free")) == "free") ++free;
    if (run.samples && f.model->channels() == run.samples->channels) {
      const auto& t = *run.samples;
      Eigen::ArrayXXd v(static_cast<Eigen::Index>(t.size()), static_cast<Eigen::Index>(t.channel_count()));
      f.model->eval(t.directions(), v);
      e.values = v;
      const auto rows = fit::select_rows(t, {}, false);
      if (!rows.empty()) {
        std::optional<colour::ColourMatrix> m;
        if (run.matrix) m = run.matrix->matrix;
        const fit::SampleSet set = fit::make_sample_set(t, rows, m);
        Eigen::ArrayXXd fe(static_cast<Eigen::Index>(rows.size()), v.cols());
        for (std::size_t k = 0; k < rows.size(); ++k)
          fe.row(static_cast<Eigen::Index>(k)) = v.row(static_cast<Eigen::Index>(rows[k]));
        e.metrics = fit::compute_metrics(set, fe, t.channels, free);
        e.dof = static_cast<long>(rows.size() * t.channel_count()) - static_cast<long>(free);
      }
    }
    if (j.contains("all") && j["all"].is_object()) {
      const auto& m = j["all"].contains("metrics") ? j["all"]["metrics"] : j["all"];
      if (m.is_object() && m.contains("chi2_per_dof") && m["chi2_per_dof"].is_number())
        e.chi2_per_dof = m["chi2_per_dof"].get<double>();
    }
    if (!e.chi2_per_dof && e.metrics && e.metrics->chi2_per_dof) e.chi2_per_dof = e.metrics->chi2_per_dof;
    out.push_back(std::move(e));
  }
  return out;
}

bool chi2_far_above_one(double chi2_per_dof, long dof) {
  const double spread = dof > 0 ? 5.0 * std::sqrt(2.0 / static_cast<double>(dof)) : 0.0;
  return std::isfinite(chi2_per_dof) && chi2_per_dof > 2.0 && chi2_per_dof > 1.0 + spread;
}

const FitEvaluation* best_fit(const std::vector<FitEvaluation>& fits) {
  const FitEvaluation* best = nullptr;
  for (const auto& e : fits)
    if (e.chi2_per_dof && (!best || !best->chi2_per_dof || *e.chi2_per_dof < *best->chi2_per_dof)) best = &e;
  if (best) return best;
  for (const auto& e : fits)
    if (e.metrics && (!best || e.metrics->delta_err_p_mean < best->metrics->delta_err_p_mean)) best = &e;
  return best;
}

}  // namespace photogonio::report
