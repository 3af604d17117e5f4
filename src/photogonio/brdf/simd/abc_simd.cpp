// Vector kernel of abc.cpp: kd_c + a_c (1 + b_c(1 − n·h))^−c_c F(c; η_c) G/(cosθi cosθr)
// [Low2012, Eq 9]; [Sole2019, Eq 2.19–2.20], F and G as in Cook–Torrance.
#include "photogonio/brdf/simd/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/abc_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "photogonio/brdf/simd/pair_loop-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {

// Flattened: every stage's lambda inlined (lafortune_simd.cpp).
__attribute__((flatten)) void abc_kernel(const PairArrays& p, const AbcTables& t, const ChannelColumns& out) {
  const D d;
  const V one = hn::Set(d, 1.0);
  for_each_pair_block(p, out, [&](const auto& pairs, const auto& emit, std::size_t count) {
    // g_num/g_den: G/(cosθi cosθr); fresnel: F G/(cosθi cosθr), over one division.
    BlockBuffer up, nh, c, g_num, g_den, lobe, fresnel;
    for (std::size_t j = 0; j < count; ++j) {
      const PairVectors v = pairs(j);
      up.store(j, hn::VecFromMask(d, above(v)));
      const V hx = hn::Add(v.lx, v.vx), hy = hn::Add(v.ly, v.vy), hz = hn::Add(v.lz, v.vz);
      const V inv_len =
          hn::Div(one, hn::Sqrt(hn::Add(hn::Add(hn::Mul(hx, hx), hn::Mul(hy, hy)), hn::Mul(hz, hz))));
      const V nh_j = hn::Mul(hz, inv_len);
      const V c_j =
          hn::Mul(hn::Add(hn::Add(hn::Mul(v.vx, hx), hn::Mul(v.vy, hy)), hn::Mul(v.vz, hz)), inv_len);
      nh.store(j, nh_j);
      c.store(j, c_j);
      const Quotient g = cook_torrance_g_over_cosines(nh_j, v.lz, v.vz, c_j);
      g_num.store(j, g.numerator);
      g_den.store(j, g.denominator);
    }
    for (std::size_t ch = 0; ch < out.channels; ++ch) {
      if (ch == 0 || !t.shared_d) {  // D/A = (1 + B(1 − cosθh))^−C [Low2012, Eq 9]
        const V b = hn::Set(d, t.b[ch]), minus_c = hn::Set(d, -t.c[ch]);
        for (std::size_t j = 0; j < count; ++j)
          lobe.store(j, clamped_log_or_nan(hn::Add(one, hn::Mul(b, hn::Sub(one, nh.load(j))))));
        for (std::size_t j = 0; j < count; ++j) lobe.store(j, clamped_pow_from_log(lobe.load(j), minus_c));
      }
      if (ch == 0 || !t.shared_f) {
        const V eta = hn::Set(d, t.eta[ch]);
        for (std::size_t j = 0; j < count; ++j)
          fresnel.store(
              j, product_of(fresnel_unpolarised_quotient(c.load(j), eta), {g_num.load(j), g_den.load(j)}));
      }
      const V kd = hn::Set(d, t.kd[ch]), a = hn::Set(d, t.a[ch]);
      for (std::size_t j = 0; j < count; ++j) {
        const V spec = hn::Mul(hn::Mul(a, lobe.load(j)), fresnel.load(j));
        emit(j, ch, hn::IfThenElseZero(hn::MaskFromVec(up.load(j)), hn::Add(kd, spec)));
      }
    }
  });
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::brdf::simd {
HWY_EXPORT(abc_kernel);
void abc(const PairArrays& p, const AbcTables& t, const ChannelColumns& out) {
  HWY_DYNAMIC_DISPATCH(abc_kernel)(p, t, out);
}
}  // namespace photogonio::brdf::simd
#endif
