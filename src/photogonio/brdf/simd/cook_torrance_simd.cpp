// Vector kernel of cook_torrance.cpp: kd_c + ks_c F D G/(cos⁴θh cosθi cosθr) with Beckmann
// D cos⁴θh = exp(−tan²θh/m²)/m² [Sole2019, Eq 2.18], G [Sole2019, Eq 2.17], exact Fresnel.
#include "photogonio/brdf/simd/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/cook_torrance_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "photogonio/brdf/simd/pair_loop-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {

void cook_torrance_kernel(const PairArrays& p, const CookTorranceTables& t, const ChannelColumns& out) {
  const D d;
  const V one = hn::Set(d, 1.0);
  for_each_pair_vector(p, out, [&](const PairVectors& v, auto&& emit) {
    const auto up = above(v);
    const V hx = hn::Add(v.lx, v.vx), hy = hn::Add(v.ly, v.vy), hz = hn::Add(v.lz, v.vz);
    const V hxy2 = hn::Add(hn::Mul(hx, hx), hn::Mul(hy, hy));
    const V inv_len = hn::Div(one, hn::Sqrt(hn::Add(hxy2, hn::Mul(hz, hz))));
    const V nh = hn::Mul(hz, inv_len);
    const V c = hn::Mul(hn::Add(hn::Add(hn::Mul(v.vx, hx), hn::Mul(v.vy, hy)), hn::Mul(v.vz, hz)), inv_len);
    const V neg_tan2 = hn::Neg(hn::Div(hxy2, hn::Mul(hz, hz)));
    const V nh2 = hn::Mul(nh, nh);
    const V g = cook_torrance_g(nh, v.lz, v.vz, c);
    const V common = hn::Div(g, hn::Mul(hn::Mul(hn::Mul(nh2, nh2), v.lz), v.vz));
    auto beckmann = [&](std::size_t ch) {
      const V inv_m2 = hn::Set(d, t.inv_m2[ch]);
      return hn::Mul(hn::Exp(d, hn::Mul(neg_tan2, inv_m2)), inv_m2);
    };
    auto fresnel = [&](std::size_t ch) { return fresnel_unpolarised(c, hn::Set(d, t.eta[ch])); };
    const V d_shared = t.shared_d ? beckmann(0) : hn::Zero(d);
    const V f_shared = t.fresnel ? (t.shared_f ? fresnel(0) : hn::Zero(d)) : one;
    const bool shared_f = !t.fresnel || t.shared_f;
    for (std::size_t ch = 0; ch < out.channels; ++ch) {
      const V dd = t.shared_d ? d_shared : beckmann(ch);
      const V ff = shared_f ? f_shared : fresnel(ch);
      const V spec = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, t.ks[ch]), ff), dd), common);
      emit(ch, hn::IfThenElseZero(up, hn::Add(hn::Set(d, t.kd[ch]), spec)));
    }
  });
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::brdf::simd {
HWY_EXPORT(cook_torrance_kernel);
void cook_torrance(const PairArrays& p, const CookTorranceTables& t, const ChannelColumns& out) {
  HWY_DYNAMIC_DISPATCH(cook_torrance_kernel)(p, t, out);
}
}  // namespace photogonio::brdf::simd
#endif
