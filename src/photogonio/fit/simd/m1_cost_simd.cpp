// Vector kernel of the m1 cost's sum (cost_transformed.cpp): Σ w (g_m − f cos θ_i)² [PaperVII, Eq 8].
#include "photogonio/fit/simd/cost_kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/fit/simd/m1_cost_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "photogonio/fit/simd/weighted_sum-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::fit::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

double m1_weighted_sum_kernel(const double* g_measured, const double* f, const double* cos_theta_i,
                              const double* weight, std::size_t n) {
  return transformed_weighted_sum(
      g_measured, f, cos_theta_i, weight, n, [](auto d, auto) { return hn::FirstN(d, hn::Lanes(d)); },
      [](auto, double*, std::size_t) {},
      [&](std::size_t k) {
        const double diff = g_measured[k] - f[k] * cos_theta_i[k];
        return weight[k] * diff * diff;
      });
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
