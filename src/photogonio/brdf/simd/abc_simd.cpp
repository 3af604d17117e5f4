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

void abc_kernel(const PairArrays& p, const AbcTables& t, const ChannelColumns& out) {
  const D d;
  const V one = hn::Set(d, 1.0);
  for_each_pair_vector(p, out, [&](const PairVectors& v, auto&& emit) {
    const auto up = above(v);
    const V hx = hn::Add(v.lx, v.vx), hy = hn::Add(v.ly, v.vy), hz = hn::Add(v.lz, v.vz);
    const V inv_len =
        hn::Div(one, hn::Sqrt(hn::Add(hn::Add(hn::Mul(hx, hx), hn::Mul(hy, hy)), hn::Mul(hz, hz))));
    const V nh = hn::Mul(hz, inv_len);
    const V c = hn::Mul(hn::Add(hn::Add(hn::Mul(v.vx, hx), hn::Mul(v.vy, hy)), hn::Mul(v.vz, hz)), inv_len);
    const V common = hn::Div(cook_torrance_g(nh, v.lz, v.vz, c), hn::Mul(v.lz, v.vz));
    const V one_minus_nh = hn::Sub(one, nh);
    // D/A = (1 + B(1 − cosθh))^−C [Low2012, Eq 9].
    auto lobe = [&](std::size_t ch) {
      return clamped_pow(hn::Add(one, hn::Mul(hn::Set(d, t.b[ch]), one_minus_nh)), hn::Set(d, -t.c[ch]));
    };
    auto fresnel = [&](std::size_t ch) { return fresnel_unpolarised(c, hn::Set(d, t.eta[ch])); };
    const V d_shared = t.shared_d ? lobe(0) : hn::Zero(d);
    const V f_shared = t.shared_f ? fresnel(0) : hn::Zero(d);
    for (std::size_t ch = 0; ch < out.channels; ++ch) {
      const V dd = t.shared_d ? d_shared : lobe(ch);
      const V ff = t.shared_f ? f_shared : fresnel(ch);
      const V spec = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, t.a[ch]), dd), ff), common);
      emit(ch, hn::IfThenElseZero(up, hn::Add(hn::Set(d, t.kd[ch]), spec)));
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
