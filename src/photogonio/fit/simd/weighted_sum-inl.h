// Per-instruction-set loop of the transformed costs' sums (included once per target by Highway's
// foreach_target.h): Σ_k w_k (g_k − T(f_k cos θ_i,k))², a block of vectors at a time; a vector
// whose x falls outside the vector transform's domain is summed by the scalar term instead.
#if defined(PHOTOGONIO_FIT_SIMD_WEIGHTED_SUM_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef PHOTOGONIO_FIT_SIMD_WEIGHTED_SUM_INL_H_
#undef PHOTOGONIO_FIT_SIMD_WEIGHTED_SUM_INL_H_
#else
#define PHOTOGONIO_FIT_SIMD_WEIGHTED_SUM_INL_H_
#endif

#include <algorithm>
#include <cstddef>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::fit::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Vectors per block: the transform runs over a block of x before the sum reads its results, so
// that the independent vectors of its long chain of dependent operations overlap in the
// processor's out-of-order window; the sum keeps two partial sums, which its additions'
// latency would otherwise serialise.
constexpr std::size_t kSumBlockVectors = 16;

// in_domain(d, x): the lanes the vector transform serves; transform(d, x, count): T of the
// `count` vectors at x (aligned, up to kSumBlockVectors), in place; scalar_term(k): the term of
// sample k, w_k (g_k − T(f_k cos θ_i,k))², for the other vectors and the tail.
template <class InDomain, class Transform, class ScalarTerm>
double transformed_weighted_sum(const double* g_measured, const double* f, const double* cos_theta_i,
                                const double* weight, std::size_t n, const InDomain& in_domain,
                                const Transform& transform, const ScalarTerm& scalar_term) {
  using D = hn::ScalableTag<double>;
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / sizeof(double);
  HWY_ALIGN double block[kSumBlockVectors * kMaxLanes];
  auto acc_even = hn::Zero(d), acc_odd = hn::Zero(d);
  const auto term = [&](std::size_t k, hn::Vec<D> transformed) {
    const auto diff = hn::Sub(hn::LoadU(d, g_measured + k), transformed);
    return hn::Mul(hn::LoadU(d, weight + k), hn::Mul(diff, diff));
  };
  double total = 0.0;
  std::size_t k = 0;
  while (k + lanes <= n) {
    const std::size_t count = std::min(kSumBlockVectors, (n - k) / lanes);
    auto all_in_domain = hn::FirstN(d, lanes);
    for (std::size_t j = 0; j < count; ++j) {
      const auto x = hn::Mul(hn::LoadU(d, f + k + j * lanes), hn::LoadU(d, cos_theta_i + k + j * lanes));
      all_in_domain = hn::And(all_in_domain, in_domain(d, x));
      hn::Store(x, d, block + j * lanes);
    }
    if (HWY_LIKELY(hn::AllTrue(d, all_in_domain))) {
      transform(d, block, count);
      std::size_t j = 0;
      for (; j + 2 <= count; j += 2) {
        acc_even = hn::Add(acc_even, term(k + j * lanes, hn::Load(d, block + j * lanes)));
        acc_odd = hn::Add(acc_odd, term(k + (j + 1) * lanes, hn::Load(d, block + (j + 1) * lanes)));
      }
      if (j < count) acc_even = hn::Add(acc_even, term(k + j * lanes, hn::Load(d, block + j * lanes)));
    } else {  // vector by vector, the ones holding a lane outside the domain by the scalar term
      for (std::size_t j = 0; j < count; ++j) {
        const auto x = hn::Load(d, block + j * lanes);
        if (hn::AllTrue(d, in_domain(d, x))) {
          transform(d, block + j * lanes, 1);
          acc_even = hn::Add(acc_even, term(k + j * lanes, hn::Load(d, block + j * lanes)));
        } else {
          for (std::size_t i = k + j * lanes; i < k + (j + 1) * lanes; ++i) total += scalar_term(i);
        }
      }
    }
    k += count * lanes;
  }
  total += hn::GetLane(hn::SumOfLanes(d, hn::Add(acc_even, acc_odd)));
  for (; k < n; ++k) total += scalar_term(k);
  return total;
}

}  // namespace photogonio::fit::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
