// Vector kernel of the cbrt cost's sum (cost_transformed.cpp): Σ w (g_m − ∛(f cos θ_i))² [Sun2018].
// Highway has no cube root: ∛x = sign(x) y for |x| in the normal range, y = exp(ln|x| / 3)
// (Highway's Exp ≤ 1 ULP, Log ≤ 4 ULP: y within about 10⁻¹³ relative) refined by one Newton
// step for y³ = |x|, y ← y − (y − |x|/y²)/3, which squares that error (≈ 10⁻²⁶) and leaves the
// rounding of the step, about 1 ULP; ∛0 = 0. Vectors holding a subnormal, infinite or NaN value
// use std::cbrt.
#include <cfloat>
#include <cmath>

#include "photogonio/fit/simd/cost_kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/fit/simd/cbrt_cost_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// (after foreach_target.h, which includes this file once per instruction set)
#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"
#include "photogonio/fit/simd/weighted_sum-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::fit::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

double cbrt_weighted_sum_kernel(const double* g_measured, const double* f, const double* cos_theta_i,
                                const double* weight, std::size_t n) {
  const auto in_domain = [](auto d, auto x) {
    const auto ax = hn::Abs(x);
    const auto normal = hn::And(hn::Ge(ax, hn::Set(d, DBL_MIN)), hn::Le(ax, hn::Set(d, DBL_MAX)));
    return hn::Or(normal, hn::Eq(x, hn::Zero(d)));
  };
  const auto cube_root = [](auto d, auto x) {
    const auto third = hn::Set(d, 1.0 / 3.0);
    const auto is_zero = hn::Eq(x, hn::Zero(d));
    const auto safe = hn::IfThenElse(is_zero, hn::Set(d, 1.0), hn::Abs(x));
    auto y = hn::Exp(d, hn::Mul(hn::Log(d, safe), third));
    y = hn::Sub(y, hn::Mul(hn::Sub(y, hn::Div(safe, hn::Mul(y, y))), third));
    return hn::IfThenZeroElse(is_zero, hn::CopySign(y, x));
  };
  return transformed_weighted_sum(g_measured, f, cos_theta_i, weight, n, in_domain, cube_root,
                                  [&](std::size_t k) {
                                    const double diff = g_measured[k] - std::cbrt(f[k] * cos_theta_i[k]);
                                    return weight[k] * diff * diff;
                                  });
}

}  // namespace photogonio::fit::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::fit::simd {
HWY_EXPORT(cbrt_weighted_sum_kernel);
double cbrt_weighted_sum(const double* g_measured, const double* f, const double* cos_theta_i,
                         const double* weight, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(cbrt_weighted_sum_kernel)(g_measured, f, cos_theta_i, weight, n);
}
}  // namespace photogonio::fit::simd
#endif
