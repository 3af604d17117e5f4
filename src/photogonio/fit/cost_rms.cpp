// rms: Σ_c √(mean_p w (f_m − f_e)²) [PaperIV], [PaperVI].
#include <cmath>

#include "photogonio/fit/costs.h"

namespace photogonio::fit::detail {
namespace {

class RmsCost final : public CostFunction {
 public:
  RmsCost(const SampleSet& s, double weight_sum) : s_(&s), weight_sum_(weight_sum) {}
  double value(const Eigen::ArrayXXd& fe) const override {
    const SampleSet& s = *s_;
    double total = 0.0;
    for (Eigen::Index c = 0; c < s.f_measured.cols(); ++c)
      total += std::sqrt((s.weight * (s.f_measured.col(c) - fe.col(c)).square()).sum() / weight_sum_);
    return total;
  }
  Eigen::VectorXd residuals(const Eigen::ArrayXXd& fe) const override {
    return weighted_differences(*s_, fe);
  }

 private:
  const SampleSet* s_;
  double weight_sum_;
};

}  // namespace

CostInfo rms_cost() {
  return {.kind = CostKind::rms,
          .definition = "sum_c sqrt(mean_p (f_m - f_e)^2) [PaperIV], [PaperVI]",
          .factory = [](const SampleSet& s, double w) { return std::make_unique<RmsCost>(s, w); }};
}

}  // namespace photogonio::fit::detail
