// Per-instruction-set loop of the transformed costs' sums (included once per target by Highway's
// foreach_target.h): Σ_k w_k (g_k − T(f_k cos θ_i,k))², a vector at a time; a vector whose x
// falls outside the vector transform's domain is summed by the scalar term instead.
#if defined(PHOTOGONIO_FIT_SIMD_WEIGHTED_SUM_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef PHOTOGONIO_FIT_SIMD_WEIGHTED_SUM_INL_H_
#undef PHOTOGONIO_FIT_SIMD_WEIGHTED_SUM_INL_H_
#else
#define PHOTOGONIO_FIT_SIMD_WEIGHTED_SUM_INL_H_
#endif

#include <cstddef>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::fit::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// in_domain(d, x): the lanes the vector transform(d, x) serves; scalar_term(k): the term of
// sample k, w_k (g_k − T(f_k cos θ_i,k))², for the other vectors and the tail.
template <class InDomain, class Transform, class ScalarTerm>
double transformed_weighted_sum(const double* g_measured, const double* f, const double* cos_theta_i,
                                const double* weight, std::size_t n, const InDomain& in_domain,
                                const Transform& transform, const ScalarTerm& scalar_term) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  auto acc = hn::Zero(d);
  double total = 0.0;
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes) {
    const auto x = hn::Mul(hn::LoadU(d, f + k), hn::LoadU(d, cos_theta_i + k));
    if (HWY_UNLIKELY(!hn::AllTrue(d, in_domain(d, x)))) {
      for (std::size_t j = k; j < k + lanes; ++j) total += scalar_term(j);
      continue;
    }
    const auto diff = hn::Sub(hn::LoadU(d, g_measured + k), transform(d, x));
    acc = hn::Add(acc, hn::Mul(hn::LoadU(d, weight + k), hn::Mul(diff, diff)));
  }
  total += hn::GetLane(hn::SumOfLanes(d, acc));
  for (; k < n; ++k) total += scalar_term(k);
  return total;
}

}  // namespace photogonio::fit::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
