// Vector kernel of the m1 cost's sum (cost_transformed.cpp): Σ w (g_m − f cos θ_i)² [PaperVII, Eq 8].
#include "photogonio/fit/simd/cost_kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/fit/simd/m1_cost_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::fit::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

double m1_weighted_sum_kernel(const double* g_measured, const double* f, const double* cos_theta_i,
                              const double* weight, std::size_t n) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  auto acc = hn::Zero(d);
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes) {
    const auto diff =
        hn::Sub(hn::LoadU(d, g_measured + k), hn::Mul(hn::LoadU(d, f + k), hn::LoadU(d, cos_theta_i + k)));
    acc = hn::Add(acc, hn::Mul(hn::LoadU(d, weight + k), hn::Mul(diff, diff)));
  }
  double total = hn::GetLane(hn::SumOfLanes(d, acc));
  for (; k < n; ++k) {
    const double diff = g_measured[k] - f[k] * cos_theta_i[k];
    total += weight[k] * diff * diff;
  }
  return total;
}

}  // namespace photogonio::fit::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::fit::simd {
HWY_EXPORT(m1_weighted_sum_kernel);
double m1_weighted_sum(const double* g_measured, const double* f, const double* cos_theta_i,
                       const double* weight, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(m1_weighted_sum_kernel)(g_measured, f, cos_theta_i, weight, n);
}
}  // namespace photogonio::fit::simd
#endif
