// Vector kernel of phong_lobe.cpp (phong, phong-colour, phong-mono, modified-phong,
// blinn-phong): kd_c + ks_c max(0, cos)^n_c, or kd_c + (ka_c + ks_c max(0, cos)^n_c)/cos θi
// [Sole2019, Eq 2.11]; cos = cos ρ to the mirror direction or n·h [Blinn1977].
#include "photogonio/brdf/simd/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/phong_lobe_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "photogonio/brdf/simd/pair_loop-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {

template <bool HalfVector, bool CameraSignal>
void phong_rows(const PairArrays& p, const PhongLobeTables& t, const ChannelColumns& out) {
  const D d;
  for_each_pair_vector(p, out, [&](const PairVectors& v, auto&& emit) {
    const auto up = above(v);
    V cosine;
    if constexpr (HalfVector) {
      const V hx = hn::Add(v.lx, v.vx), hy = hn::Add(v.ly, v.vy), hz = hn::Add(v.lz, v.vz);
      cosine = hn::Div(hz, hn::Sqrt(hn::Add(hn::Add(hn::Mul(hx, hx), hn::Mul(hy, hy)), hn::Mul(hz, hz))));
    } else {  // lobe_math.h cos_mirror: −l_x v_x − l_y v_y + l_z v_z
      cosine = hn::Add(hn::Sub(hn::Mul(hn::Neg(v.lx), v.vx), hn::Mul(v.ly, v.vy)), hn::Mul(v.lz, v.vz));
    }
    const V lobe_shared = t.shared_n ? clamped_pow(cosine, hn::Set(d, t.n[0])) : hn::Zero(d);
    const V inv_cos_i = CameraSignal ? hn::Div(hn::Set(d, 1.0), v.lz) : hn::Zero(d);
    for (std::size_t c = 0; c < out.channels; ++c) {
      const V lobe = t.shared_n ? lobe_shared : clamped_pow(cosine, hn::Set(d, t.n[c]));
      V f;
      if constexpr (CameraSignal)
        f = hn::Add(hn::Set(d, t.kd[c]),
                    hn::Mul(hn::Add(hn::Set(d, t.ka[c]), hn::Mul(hn::Set(d, t.ks[c]), lobe)), inv_cos_i));
      else
        f = hn::Add(hn::Set(d, t.kd[c]), hn::Mul(hn::Set(d, t.ks[c]), lobe));
      emit(c, hn::IfThenElseZero(up, f));
    }
  });
}

void phong_lobe_kernel(const PairArrays& p, const PhongLobeTables& t, const ChannelColumns& out) {
  if (t.camera_signal) {
    if (t.half_vector)
      phong_rows<true, true>(p, t, out);
    else
      phong_rows<false, true>(p, t, out);
  } else {
    if (t.half_vector)
      phong_rows<true, false>(p, t, out);
    else
      phong_rows<false, false>(p, t, out);
  }
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::brdf::simd {
HWY_EXPORT(phong_lobe_kernel);
void phong_lobe(const PairArrays& p, const PhongLobeTables& t, const ChannelColumns& out) {
  HWY_DYNAMIC_DISPATCH(phong_lobe_kernel)(p, t, out);
}
}  // namespace photogonio::brdf::simd
#endif
