// Vector kernel of the m2 cost's sum (cost_transformed.cpp): ln(1 + x) by Highway's Log1p
// (≤ 2 ULP on x ≥ 0); vectors holding a negative x (a model value below 0) use std::log1p.
#include <algorithm>
#include <cmath>

#include "photogonio/fit/simd/cost_kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/fit/simd/m2_cost_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// (after foreach_target.h, which includes this file once per instruction set)
#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::fit::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

double m2_weighted_sum_kernel(const double* g_measured, const double* f, const double* cos_theta_i,
                              const double* weight, std::size_t n) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  auto scalar_term = [&](std::size_t k) {
    const double diff = g_measured[k] - std::log1p(std::max(f[k] * cos_theta_i[k], -0.999999));
    return weight[k] * diff * diff;
  };
  auto acc = hn::Zero(d);
  double total = 0.0;
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes) {
    const auto x = hn::Mul(hn::LoadU(d, f + k), hn::LoadU(d, cos_theta_i + k));
    if (HWY_UNLIKELY(!hn::AllFalse(d, hn::Lt(x, hn::Zero(d))))) {
      for (std::size_t j = k; j < k + lanes; ++j) total += scalar_term(j);
      continue;
    }
    const auto diff = hn::Sub(hn::LoadU(d, g_measured + k), hn::Log1p(d, x));
    acc = hn::Add(acc, hn::Mul(hn::LoadU(d, weight + k), hn::Mul(diff, diff)));
  }
  total += hn::GetLane(hn::SumOfLanes(d, acc));
  for (; k < n; ++k) total += scalar_term(k);
  return total;
}

}  // namespace photogonio::fit::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::fit::simd {
HWY_EXPORT(m2_weighted_sum_kernel);
double m2_weighted_sum(const double* g_measured, const double* f, const double* cos_theta_i,
                       const double* weight, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(m2_weighted_sum_kernel)(g_measured, f, cos_theta_i, weight, n);
}
}  // namespace photogonio::fit::simd
#endif
