#include "photogonio/fit/metrics.h"

#include <algorithm>
#include <cmath>

#include "photogonio/colour/difference.h"
#include "photogonio/core/statistics.h"

namespace photogonio::fit {

namespace {

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

Metrics compute_metrics(const SampleSet& s, const Eigen::ArrayXXd& fe,
                        const std::vector<std::string>& channels, std::size_t free_parameters) {
  Metrics m;
  m.samples = s.size();
  m.channels = channels;
  if (s.size() == 0) return m;
  const Eigen::Index n = s.f_measured.rows(), nc = s.f_measured.cols();
  const Eigen::ArrayXXd diff = s.f_measured - fe;
  double err_num = 0.0, err_den = 0.0;
  for (Eigen::Index c = 0; c < nc; ++c) {
    const double ss = diff.col(c).square().sum();
    m.rms.push_back(std::sqrt(ss / static_cast<double>(n)));
    const double norm = s.f_measured.col(c).square().sum();
    m.rel_rms.push_back(norm > 0.0 ? 100.0 * std::sqrt(ss / norm) : 0.0);
    // ΔErr_p [Sole2019, Eq 3.5]: mean relative absolute difference in percent (see metrics.h).
    double rel_sum = 0.0;
    long positive = 0;
    for (Eigen::Index k = 0; k < n; ++k)
      if (s.f_measured(k, c) > 0.0) {
        rel_sum += std::abs(diff(k, c)) / s.f_measured(k, c);
        ++positive;
      }
    m.delta_err_p.push_back(positive > 0 ? 100.0 * rel_sum / static_cast<double>(positive) : 0.0);
    // Err ([PaperVII, Eq 12]; cosine-weighted relative error, see metrics.h).
    err_num += (diff.col(c) * s.cos_theta_i).square().sum();
    err_den += (s.f_measured.col(c) * s.cos_theta_i).square().sum();
  }
  m.delta_err_p_mean = mean(m.delta_err_p);
  m.err = err_den > 0.0 ? std::sqrt(err_num / err_den) : 0.0;
  if (s.matrix) {
    std::vector<double> de(static_cast<std::size_t>(n)), duv(static_cast<std::size_t>(n));
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto xyz_e = f_to_xyz(*s.matrix, &fe(k, 0), static_cast<std::size_t>(n));
      const auto lab_e = colour::xyz_to_lab(xyz_e, s.white);
      de[static_cast<std::size_t>(k)] =
          colour::delta_e_2000(s.lab_measured[static_cast<std::size_t>(k)], lab_e);
      // ΔE_u'v' [PaperVI, Eq 13].
      duv[static_cast<std::size_t>(k)] = colour::delta_uv(
          colour::xyz_to_uv(s.xyz_measured[static_cast<std::size_t>(k)]), colour::xyz_to_uv(xyz_e));
    }
    ColourErrors ce;
    ce.de00_mean = mean(de);
    ce.de00_median = de.empty() ? 0.0 : median(de);
    ce.de00_max = *std::max_element(de.begin(), de.end());
    ce.duv_mean = mean(duv);
    ce.duv_median = duv.empty() ? 0.0 : median(duv);
    ce.duv_max = *std::max_element(duv.begin(), duv.end());
    m.colour = ce;
  }
  if ((s.u_f > 0.0).all()) {
    const double chi2 = (diff / s.u_f).square().sum();
    const double dof = static_cast<double>(n * nc) - static_cast<double>(free_parameters);
    if (dof > 0.0) m.chi2_per_dof = chi2 / dof;
  }
  return m;
}

nlohmann::json metrics_json(const Metrics& m) {
  nlohmann::json j{{"samples", m.samples}, {"err", m.err}, {"delta_err_p_mean_pct", m.delta_err_p_mean}};
  nlohmann::json rms = nlohmann::json::object(), dep = nlohmann::json::object(),
                 rel_rms = nlohmann::json::object();
  for (std::size_t c = 0; c < m.channels.size() && c < m.rms.size(); ++c) {
    rms[m.channels[c]] = m.rms[c];
    dep[m.channels[c]] = m.delta_err_p[c];
    rel_rms[m.channels[c]] = m.rel_rms[c];
  }
  j["rms"] = rms;
  j["delta_err_p_pct"] = dep;
  j["rel_rms_pct"] = rel_rms;
  if (m.colour) {
    j["de00"] = {
        {"mean", m.colour->de00_mean}, {"median", m.colour->de00_median}, {"max", m.colour->de00_max}};
    j["delta_uv"] = {
        {"mean", m.colour->duv_mean}, {"median", m.colour->duv_median}, {"max", m.colour->duv_max}};
  }
  j["chi2_per_dof"] = m.chi2_per_dof ? nlohmann::json(*m.chi2_per_dof) : nlohmann::json(nullptr);
  return j;
}

}  // namespace photogonio::fit
