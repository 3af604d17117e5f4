#pragma once
// The report's sections, one function each (report.cpp puts them in page order).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "photogonio/fit/metrics.h"
#include "photogonio/report/figure.h"
#include "photogonio/report/report.h"
#include "photogonio/report/run_data.h"

namespace photogonio::report {

// One fit evaluated on the run's samples: the model's f_r at every sample (when its channels
// are the samples') and the metrics on every usable sample, computed by fit::compute_metrics
// with the run's M̂ (the figures summary.md prints).
struct FitEvaluation {
  const FitFile* fit = nullptr;
  std::optional<Eigen::ArrayXXd> values;  // n × C, every table row
  std::optional<fit::Metrics> metrics;
  std::optional<double> chi2_per_dof;  // the FIT JSON's (all samples), else the metrics'
  long dof = 0;                        // n·C − free parameters (0: unknown)
};
std::vector<FitEvaluation> evaluate_fits(const RunData& run);

// χ²/dof "far above 1": beyond 1 + 5·√(2/ν), five standard deviations of χ²_ν/ν for a model
// that describes the data within their uncertainty, and above 2 (residuals > √2·u on average).
bool chi2_far_above_one(double chi2_per_dof, long dof);
// The fit with the smallest χ²/dof (else the smallest ΔErr_p); null when there is none.
const FitEvaluation* best_fit(const std::vector<FitEvaluation>& fits);

std::string setup_section(const RunData& run, const ReportOptions& options);
std::string colour_section(const RunData& run, PageCounters& page);
std::string coverage_section(const RunData& run, PageCounters& page);
std::string curves_section(const RunData& run, const std::vector<FitEvaluation>& fits, PageCounters& page);
std::string chromaticity_section(const RunData& run, const std::vector<FitEvaluation>& fits,
                                 PageCounters& page);
// The hue angle h_ab of measured and fitted samples against θ_r, per light (part of the
// chromaticity section); empty without samples or a colour matrix for their channels.
std::string hue_shift_figure(const RunData& run, const std::vector<FitEvaluation>& fits, PageCounters& page);
std::string study_section(const RunData& run, PageCounters& page);
std::string comparison_section(const RunData& run, PageCounters& page);
std::string residuals_section(const RunData& run, const std::vector<FitEvaluation>& fits, PageCounters& page);
std::string parameters_section(const RunData& run, const std::vector<FitEvaluation>& fits);
std::string renders_section(const RunData& run, const ReportOptions& options, PageCounters& page);

}  // namespace photogonio::report
