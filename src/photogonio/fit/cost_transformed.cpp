// The costs on a transform g(f cos θ_i) of the measured and the model's values:
// Σ_c √(mean_p w [g(f_m cos θ_i) − g(f_e cos θ_i)]²), with
//   m1:   g(x) = x                [PaperVII, Eq 8]
//   m2:   g(x) = ln(1 + x)        [PaperVII, Eq 9]; [Low2012]
//   cbrt: g(x) = ∛x               [Sun2018]
#include <algorithm>
#include <cmath>

#include "photogonio/fit/costs.h"
#include "photogonio/fit/simd/cost_kernels.h"

namespace photogonio::fit::detail {
namespace {

using Transform = double (*)(double f_cos);
// One channel's Σ_k w_k (g_measured_k − g(f_k cos_k))² in one vector pass (cost_kernels.h); the
// transform g itself gives the measured side once and the residuals.
using ChannelSum = double (*)(const double* g_measured, const double* f, const double* cos_theta_i,
                              const double* weight, std::size_t n);

class TransformedCost final : public CostFunction {
 public:
  TransformedCost(const SampleSet& s, double weight_sum, Transform g, ChannelSum channel_sum)
      : s_(&s), weight_sum_(weight_sum), g_(g), channel_sum_(channel_sum) {
    g_measured_.resize(s.f_measured.rows(), s.f_measured.cols());
    for (Eigen::Index c = 0; c < g_measured_.cols(); ++c)
      for (Eigen::Index k = 0; k < g_measured_.rows(); ++k)
        g_measured_(k, c) = g_(s.f_measured(k, c) * s.cos_theta_i(k));
  }
  double value(const Eigen::ArrayXXd& fe) const override {
    const SampleSet& s = *s_;
    const Eigen::Index n = s.f_measured.rows(), nc = s.f_measured.cols();
    double total = 0.0;
    for (Eigen::Index c = 0; c < nc; ++c)
      total += std::sqrt(channel_sum_(&g_measured_(0, c), &fe(0, c), s.cos_theta_i.data(), s.weight.data(),
                                      static_cast<std::size_t>(n)) /
                         weight_sum_);
    return total;
  }
  Eigen::VectorXd residuals(const Eigen::ArrayXXd& fe) const override {
    const SampleSet& s = *s_;
    const Eigen::Index n = s.f_measured.rows(), nc = s.f_measured.cols();
    Eigen::VectorXd r(n * nc);
    for (Eigen::Index c = 0; c < nc; ++c)
      for (Eigen::Index k = 0; k < n; ++k)
        r(c * n + k) = std::sqrt(s.weight(k)) * (g_measured_(k, c) - g_(fe(k, c) * s.cos_theta_i(k)));
    return r;
  }

 private:
  const SampleSet* s_;
  double weight_sum_;
  Transform g_;
  ChannelSum channel_sum_;
  Eigen::ArrayXXd g_measured_;
};

CostInfo transformed_cost(CostKind kind, std::string definition, Transform g, ChannelSum channel_sum) {
  return {.kind = kind,
          .definition = std::move(definition),
          .factory = [g, channel_sum](const SampleSet& s, double w) {
            return std::make_unique<TransformedCost>(s, w, g, channel_sum);
          }};
}

}  // namespace

CostInfo m1_cost() {
  return transformed_cost(
      CostKind::m1, "sum_c sqrt(mean_p [(f_m - f_e) cos i]^2) [PaperVII, Eq 8]", [](double x) { return x; },
      simd::m1_weighted_sum);
}

CostInfo m2_cost() {
  return transformed_cost(
      CostKind::m2,
      "sum_c sqrt(mean_p [ln(1 + f_m cos i) - ln(1 + f_e cos i)]^2) ([PaperVII, Eq 9]; Low et al. "
      "2012)",
      [](double x) { return std::log1p(std::max(x, -0.999999)); }, simd::m2_weighted_sum);
}

CostInfo cbrt_cost() {
  return transformed_cost(
      CostKind::cbrt, "sum_c sqrt(mean_p [cbrt(f_m cos i) - cbrt(f_e cos i)]^2) (Sun et al. 2018)",
      [](double x) { return std::cbrt(x); }, simd::cbrt_weighted_sum);
}

}  // namespace photogonio::fit::detail
