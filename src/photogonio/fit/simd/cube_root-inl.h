// Per-instruction-set cube root of doubles without Log and Exp (included once per target by
// Highway's foreach_target.h), after the magic-constant method of [Moroz2021]:
//   r₀ ≈ |x|^(−1/3): the high 32 bits of r₀ are C − h/3, h the high 32 bits of |x| (exponent
//      and 20 mantissa bits); C = 0x553ef0fe minimises the worst relative error of r₀ over
//      every high word of a normal double, |r₀ ∛|x| − 1| ≤ 0.03425;
//   three Newton steps for r⁻³ = |x| without a division, r ← r (4 − |x| r³)/3, written
//      r (4/3 − (|x|/3) r³), each taking a relative error ε to −ε² (2 + 4ε/3 + ε²/3):
//      0.0343 → 2.4e-3 → 1.2e-5 → 2.7e-10 (the rounding of |x|/3, subnormal near DBL_MIN, moves
//      their target by less than 10⁻¹⁵);
//   y = |x| r² (relative error 2ε), then one Newton step for y³ = |x| with the slope
//      1/(3y²) ≈ r²/3 (relative error 6ε), y ← y + (|x| − y³) r²/3, which leaves an error of
//      order 24 ε² ≈ 2e-18 before rounding. What remains is the rounding of y³ (≤ 2 half-ULP
//      of |x|, 2/3 ULP of y; |x| − y³ is exact) and of the final sum (1/2 ULP): within 1.17 ULP
//      of ∛|x| (0.95 ULP the largest measured, over every high word of the estimate). glibc's
//      own tables allow its cbrt 4 ULP (3.4 measured), so this and std::cbrt may differ by up
//      to 5 ULP.
// |x| r³ and |x| r² are multiplied from the left so that no product after |x|/3 leaves the
// normal range.
// Every step is a separate multiplication or addition (the folder is built without contraction
// into fused multiply-adds), so every instruction set gives the same bits.
#if defined(PHOTOGONIO_FIT_SIMD_CUBE_ROOT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef PHOTOGONIO_FIT_SIMD_CUBE_ROOT_INL_H_
#undef PHOTOGONIO_FIT_SIMD_CUBE_ROOT_INL_H_
#else
#define PHOTOGONIO_FIT_SIMD_CUBE_ROOT_INL_H_
#endif

#include <cfloat>
#include <cstddef>
#include <cstdint>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::fit::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The lanes cube_root serves: ±0 and DBL_MIN ≤ |x| < 2^1023. Subnormal, infinite and NaN values
// are left to std::cbrt, and so is the top binade, where y³ may round past DBL_MAX.
template <class D, class V>
HWY_INLINE auto cube_root_domain(D d, V x) {
  const V ax = hn::Abs(x);
  const auto normal = hn::And(hn::Ge(ax, hn::Set(d, DBL_MIN)), hn::Lt(ax, hn::Set(d, 0x1p1023)));
  return hn::Or(normal, hn::Eq(x, hn::Zero(d)));
}

// The steps of cube_root, in two parts: r, the estimate of |x|^(−1/3) after its first Newton
// step (and |x|, 1 for ±0, in `a`), then ∛x from them.
template <class D, class V>
HWY_INLINE V cube_root_first_step(D d, V x, V& a) {
  const hn::RebindToUnsigned<D> du;
  a = hn::IfThenElse(hn::Eq(x, hn::Zero(d)), hn::Set(d, 1.0), hn::Abs(x));
  const auto high = hn::ShiftRight<32>(hn::BitCast(du, a));
#if HWY_TARGET == HWY_SCALAR
  const auto high_third = hn::Set(du, hn::GetLane(high) / 3);
#else
  // h/3 = (h · 0xAAAAAAAB) >> 33 exactly for h < 2^33; h sits in the even 32-bit lanes.
  const hn::Repartition<std::uint32_t, D> du32;
  const auto high_third =
      hn::ShiftRight<33>(hn::MulEven(hn::BitCast(du32, high), hn::Set(du32, 0xAAAAAAABu)));
#endif
  const V r = hn::BitCast(d, hn::ShiftLeft<32>(hn::Sub(hn::Set(du, std::uint64_t{0x553ef0fe}), high_third)));
  const V a_third = hn::Mul(a, hn::Set(d, 1.0 / 3.0));
  return hn::Mul(r, hn::Sub(hn::Set(d, 4.0 / 3.0), hn::Mul(hn::Mul(hn::Mul(a_third, r), r), r)));
}
template <class D, class V>
HWY_INLINE V cube_root_middle_steps(D d, V a, V r) {
  const V a_third = hn::Mul(a, hn::Set(d, 1.0 / 3.0)), four_thirds = hn::Set(d, 4.0 / 3.0);
  for (int step = 1; step < 3; ++step)
    r = hn::Mul(r, hn::Sub(four_thirds, hn::Mul(hn::Mul(hn::Mul(a_third, r), r), r)));
  return r;
}
template <class D, class V>
HWY_INLINE V cube_root_last_step(D d, V x, V a, V r) {
  const V y = hn::Mul(hn::Mul(a, r), r);
  const V residual = hn::Sub(a, hn::Mul(hn::Mul(y, y), y));
  const V root = hn::Add(y, hn::Mul(residual, hn::Mul(hn::Mul(r, r), hn::Set(d, 1.0 / 3.0))));
  return hn::IfThenZeroElse(hn::Eq(x, hn::Zero(d)), hn::CopySign(root, x));
}
template <class D, class V>
HWY_INLINE V cube_root_last_steps(D d, V x, V a, V r) {
  return cube_root_last_step(d, x, a, cube_root_middle_steps(d, a, r));
}

// ∛x with the sign of x for the lanes of cube_root_domain (0 for ±0); other lanes undefined.
template <class D, class V>
HWY_INLINE V cube_root(D d, V x) {
  V a;
  const V r = cube_root_first_step(d, x, a);
  return cube_root_last_steps(d, x, a, r);
}

// cube_root of the `count` vectors at x (aligned, at most 16), in place, in two passes: the
// vectors' chains of dependent steps then overlap in the processor's out-of-order window,
// which one vector's whole chain would fill.
template <class D>
HWY_INLINE void cube_roots_in_place(D d, double* x, std::size_t count) {
  constexpr std::size_t kMaxVectors = 16, kMaxLanes = HWY_MAX_BYTES / sizeof(double);
  HWY_ALIGN double a[kMaxVectors * kMaxLanes], r[kMaxVectors * kMaxLanes];
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t j = 0; j < count; ++j) {
    hn::Vec<D> aj;
    hn::Store(cube_root_first_step(d, hn::Load(d, x + j * lanes), aj), d, r + j * lanes);
    hn::Store(aj, d, a + j * lanes);
  }
  for (std::size_t j = 0; j < count; ++j)
    hn::Store(cube_root_middle_steps(d, hn::Load(d, a + j * lanes), hn::Load(d, r + j * lanes)), d,
              r + j * lanes);
  for (std::size_t j = 0; j < count; ++j) {
    const auto at = x + j * lanes;
    hn::Store(cube_root_last_step(d, hn::Load(d, at), hn::Load(d, a + j * lanes), hn::Load(d, r + j * lanes)),
              d, at);
  }
}

}  // namespace photogonio::fit::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // PHOTOGONIO_FIT_SIMD_CUBE_ROOT_INL_H_
