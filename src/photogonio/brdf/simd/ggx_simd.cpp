// Vector kernel of ggx.cpp: kd_c + D G₂ F/(4 cosθi cosθr), anisotropic Trowbridge–Reitz D
// [Heitz2014, Eq 85], height-correlated Smith G₂ = 1/(1 + Λ(l) + Λ(v)) [Heitz2014, Eq 99],
// Schlick F [Schlick1994, Eq 24].
#include "photogonio/brdf/simd/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/ggx_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "photogonio/brdf/simd/pair_loop-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {

void ggx_kernel(const PairArrays& p, const GgxTables& t, const ChannelColumns& out) {
  const D d;
  const V one = hn::Set(d, 1.0);
  for_each_pair_vector(p, out, [&](const PairVectors& v, auto&& emit) {
    const auto up = above(v);
    V hx = hn::Add(v.lx, v.vx), hy = hn::Add(v.ly, v.vy), hz = hn::Add(v.lz, v.vz);
    const V inv_len =
        hn::Div(one, hn::Sqrt(hn::Add(hn::Add(hn::Mul(hx, hx), hn::Mul(hy, hy)), hn::Mul(hz, hz))));
    hx = hn::Mul(hx, inv_len);
    hy = hn::Mul(hy, inv_len);
    hz = hn::Mul(hz, inv_len);
    const V c = hn::Add(hn::Add(hn::Mul(v.vx, hx), hn::Mul(v.vy, hy)), hn::Mul(v.vz, hz));
    const V inv_4 = hn::Div(hn::Set(d, 0.25), hn::Mul(v.lz, v.vz));
    auto dg = [&](std::size_t ch) {
      const V ax = hn::Set(d, t.ax[ch]), ay = hn::Set(d, t.ay[ch]);
      const V g2 = hn::Div(one, hn::Add(hn::Add(one, ggx_lambda(v.lx, v.ly, v.lz, ax, ay)),
                                        ggx_lambda(v.vx, v.vy, v.vz, ax, ay)));
      return hn::Mul(hn::Mul(ggx_d(hx, hy, hz, ax, ay), g2), inv_4);
    };
    const V dg_shared = t.shared ? dg(0) : hn::Zero(d);
    for (std::size_t ch = 0; ch < out.channels; ++ch) {
      const V spec = hn::Mul(t.shared ? dg_shared : dg(ch), fresnel_schlick(c, hn::Set(d, t.f0[ch])));
      emit(ch, hn::IfThenElseZero(up, hn::Add(hn::Set(d, t.kd[ch]), spec)));
    }
  });
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::brdf::simd {
HWY_EXPORT(ggx_kernel);
void ggx(const PairArrays& p, const GgxTables& t, const ChannelColumns& out) {
  HWY_DYNAMIC_DISPATCH(ggx_kernel)(p, t, out);
}
}  // namespace photogonio::brdf::simd
#endif
