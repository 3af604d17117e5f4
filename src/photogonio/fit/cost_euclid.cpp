// euclid: Σ_p w ‖f_m − f_e‖ over the camera channels [PaperII, Eq 9].
#include <cmath>

#include "photogonio/fit/costs.h"

namespace photogonio::fit::detail {
namespace {

class EuclidCost final : public CostFunction {
 public:
  explicit EuclidCost(const SampleSet& s) : s_(&s) {}
  double value(const Eigen::ArrayXXd& fe) const override {
    const SampleSet& s = *s_;
    return (s.weight * (s.f_measured - fe).square().rowwise().sum().sqrt()).sum();
  }
  Eigen::VectorXd residuals(const Eigen::ArrayXXd& fe) const override {
    return weighted_differences(*s_, fe);
  }

 private:
  const SampleSet* s_;
};

}  // namespace

CostInfo euclid_cost() {
  return {.kind = CostKind::euclid,
          .definition = "sum_p ||f_m - f_e|| over the camera channels [PaperII, Eq 9]",
          .factory = [](const SampleSet& s, double) { return std::make_unique<EuclidCost>(s); }};
}

}  // namespace photogonio::fit::detail
