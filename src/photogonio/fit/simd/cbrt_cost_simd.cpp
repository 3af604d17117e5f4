// Vector kernel of the cbrt cost's sum (cost_transformed.cpp): Σ w (g_m − ∛(f cos θ_i))² [Sun2018],
// the cube root by cube_root-inl.h (an estimate from the exponent bits and Newton steps without
// Log, Exp or a division; within 1.17 ULP of ∛x); vectors holding a value outside its domain
// (subnormal, infinite, NaN, |x| ≥ 2^1023) use std::cbrt.
#include <cmath>

#include "photogonio/fit/simd/cost_kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/fit/simd/cbrt_cost_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// (after foreach_target.h, which includes this file once per instruction set)
#include "hwy/highway.h"
#include "photogonio/fit/simd/cube_root-inl.h"
#include "photogonio/fit/simd/weighted_sum-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::fit::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

double cbrt_weighted_sum_kernel(const double* g_measured, const double* f, const double* cos_theta_i,
                                const double* weight, std::size_t n) {
  return transformed_weighted_sum(
      g_measured, f, cos_theta_i, weight, n, [](auto d, auto x) { return cube_root_domain(d, x); },
      [](auto d, double* x, std::size_t count) { cube_roots_in_place(d, x, count); },
      [&](std::size_t k) {
        const double diff = g_measured[k] - std::cbrt(f[k] * cos_theta_i[k]);
        return weight[k] * diff * diff;
      });
}

void cube_roots_kernel(const double* x, double* y, std::size_t n) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes) {
    const auto v = hn::LoadU(d, x + k);
    if (HWY_UNLIKELY(!hn::AllTrue(d, cube_root_domain(d, v)))) {
      for (std::size_t j = k; j < k + lanes; ++j) y[j] = std::cbrt(x[j]);
      continue;
    }
    hn::StoreU(cube_root(d, v), d, y + k);
  }
  for (; k < n; ++k) y[k] = std::cbrt(x[k]);
}

}  // namespace photogonio::fit::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::fit::simd {
HWY_EXPORT(cbrt_weighted_sum_kernel);
HWY_EXPORT(cube_roots_kernel);
double cbrt_weighted_sum(const double* g_measured, const double* f, const double* cos_theta_i,
                         const double* weight, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(cbrt_weighted_sum_kernel)(g_measured, f, cos_theta_i, weight, n);
}
void cube_roots(const double* x, double* y, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(cube_roots_kernel)(x, y, n);
}
}  // namespace photogonio::fit::simd
#endif
