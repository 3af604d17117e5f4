// euclid-xyz: Σ_p w ‖XYZ_m − XYZ_e‖, XYZ = M̂ · (π f) [PaperVI, Eq 10].
#include <cmath>

#include "photogonio/fit/costs.h"

namespace photogonio::fit::detail {
namespace {

class EuclidXyzCost final : public CostFunction {
 public:
  explicit EuclidXyzCost(const SampleSet& s) : s_(&s) {}
  double value(const Eigen::ArrayXXd& fe) const override {
    const SampleSet& s = *s_;
    const Eigen::Index n = s.f_measured.rows();
    double total = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto e = f_to_xyz(*s.matrix, &fe(k, 0), static_cast<std::size_t>(n));
      const auto& m = s.xyz_measured[static_cast<std::size_t>(k)];
      total += s.weight(k) *
               std::sqrt((m.X - e.X) * (m.X - e.X) + (m.Y - e.Y) * (m.Y - e.Y) + (m.Z - e.Z) * (m.Z - e.Z));
    }
    return total;
  }
  Eigen::VectorXd residuals(const Eigen::ArrayXXd& fe) const override {
    return weighted_differences(*s_, fe);
  }

 private:
  const SampleSet* s_;
};

}  // namespace

CostInfo euclid_xyz_cost() {
  return {.kind = CostKind::euclid_xyz,
          .definition = "sum_p ||XYZ_m - XYZ_e||, XYZ = M (pi f), needs --matrix [PaperVI, Eq 10]",
          .needs_matrix = true,
          .factory = [](const SampleSet& s, double) { return std::make_unique<EuclidXyzCost>(s); }};
}

}  // namespace photogonio::fit::detail
