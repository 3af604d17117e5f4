// de00: mean_p w ΔE00(Lab_m, Lab_e), Lab of M̂ · (π f) relative to the white M̂ · 1 [PaperV].
#include "photogonio/colour/difference.h"
#include "photogonio/fit/costs.h"

namespace photogonio::fit::detail {
namespace {

class De00Cost final : public CostFunction {
 public:
  De00Cost(const SampleSet& s, double weight_sum) : s_(&s), weight_sum_(weight_sum) {}
  double value(const Eigen::ArrayXXd& fe) const override {
    const SampleSet& s = *s_;
    const Eigen::Index n = s.f_measured.rows();
    double total = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto e = colour::xyz_to_lab(f_to_xyz(*s.matrix, &fe(k, 0), static_cast<std::size_t>(n)), s.white);
      total += s.weight(k) * colour::delta_e_2000(s.lab_measured[static_cast<std::size_t>(k)], e);
    }
    return total / weight_sum_;
  }
  Eigen::VectorXd residuals(const Eigen::ArrayXXd& fe) const override {
    return weighted_differences(*s_, fe);
  }

 private:
  const SampleSet* s_;
  double weight_sum_;
};

}  // namespace

CostInfo de00_cost() {
  return {.kind = CostKind::de00,
          .definition = "mean_p dE00(Lab_m, Lab_e), Lab of M (pi f) relative to M 1, needs --matrix [PaperV]",
          .needs_matrix = true,
          .factory = [](const SampleSet& s, double w) { return std::make_unique<De00Cost>(s, w); }};
}

}  // namespace photogonio::fit::detail
