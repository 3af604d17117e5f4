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
#include "photogonio/fit/simd/weighted_sum-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::fit::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

double m2_weighted_sum_kernel(const double* g_measured, const double* f, const double* cos_theta_i,
                              const double* weight, std::size_t n) {
  return transformed_weighted_sum(
      g_measured, f, cos_theta_i, weight, n, [](auto d, auto x) { return hn::Not(hn::Lt(x, hn::Zero(d))); },
      [](auto d, double* x, std::size_t count) {
        for (std::size_t j = 0; j < count; ++j) {
          double* at = x + j * hn::Lanes(d);
          hn::Store(hn::Log1p(d, hn::Load(d, at)), d, at);
        }
      },
      [&](std::size_t k) {
        const double diff = g_measured[k] - std::log1p(std::max(f[k] * cos_theta_i[k], -0.999999));
        return weight[k] * diff * diff;
      });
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
