// Per-instruction-set exp and ln of doubles for the model kernels (included once per target by
// Highway's foreach_target.h): Highway's own range reductions and polynomials
// (hwy/contrib/math/math-inl.h: Exp ≤ 1 ULP, Log ≤ 4 ULP), with their wide-range handling taken
// out of the common case.
//   exp: k = round(x/ln 2) by adding 1.5·2^52 (the rounding of that sum is the rounding to an
//     integer, |x/ln 2| < 2^51), r = x − k ln 2 in Highway's two parts, e^r by Highway's
//     polynomial, and 2^k added to the exponent bits. The result is normal for −708 < x < 709,
//     where that addition is exact; a vector with an active lane outside that range (or NaN)
//     takes Highway's Exp, which scales in two steps and flushes below −1000 to 0.
//   ln: Highway's Log without its scaling of subnormal inputs; a vector holding one takes
//     Highway's Log.
#if defined(PHOTOGONIO_BRDF_SIMD_EXP_LOG_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef PHOTOGONIO_BRDF_SIMD_EXP_LOG_INL_H_
#undef PHOTOGONIO_BRDF_SIMD_EXP_LOG_INL_H_
#else
#define PHOTOGONIO_BRDF_SIMD_EXP_LOG_INL_H_
#endif

#include <cfloat>

#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// e^x in the lanes of `active` (the others undefined).
template <class D, class V, class M>
HWY_INLINE V exp_of(D d, V x, M active) {
  const auto in_range = hn::And(hn::Gt(x, hn::Set(d, -708.0)), hn::Lt(x, hn::Set(d, 709.0)));
  if (HWY_UNLIKELY(!hn::AllTrue(d, hn::Or(hn::Not(active), in_range)))) return hn::Exp(d, x);
  const hn::RebindToUnsigned<D> du;
  const V shifter = hn::Set(d, 0x1.8p52);
  const V t = hn::MulAdd(x, hn::Set(d, 1.442695040888963407359924681), shifter);
  const V k = hn::Sub(t, shifter);
  V r = hn::MulAdd(k, hn::Set(d, -0.6931471805596629565116018), x);
  r = hn::MulAdd(k, hn::Set(d, -0.28235290563031577122588448175e-12), r);
  hn::impl::ExpImpl<double> impl;
  const V e_r = hn::Add(impl.ExpPoly(d, r), hn::Set(d, 1.0));
  // The low bits of t hold k (two's complement, above the bit of 2^51): shifted by 52 they are
  // k in the exponent field, modulo 2^64.
  return hn::BitCast(d, hn::Add(hn::BitCast(du, e_r), hn::ShiftLeft<52>(hn::BitCast(du, t))));
}
template <class D, class V>
HWY_INLINE V exp_of(D d, V x) {
  return exp_of(d, x, hn::FirstN(d, hn::Lanes(d)));
}

// ln x for x > 0 in every lane.
template <class D, class V>
HWY_INLINE V log_of(D d, V x) {
  if (HWY_UNLIKELY(!hn::AllFalse(d, hn::Lt(x, hn::Set(d, DBL_MIN))))) return hn::Log(d, x);
  return hn::impl::Log<D, V, /*kAllowSubnormals=*/false>(d, x);
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // PHOTOGONIO_BRDF_SIMD_EXP_LOG_INL_H_
