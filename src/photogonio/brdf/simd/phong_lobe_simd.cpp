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

// In stages over blocks of pairs (pair_loop-inl.h for_each_pair_block): the cosine and its
// logarithm, then the power and the output. Flattened: every stage's lambda inlined
// (lafortune_simd.cpp).
template <bool HalfVector, bool CameraSignal>
__attribute__((flatten)) void phong_rows(const PairArrays& p, const PhongLobeTables& t,
                                         const ChannelColumns& out) {
  const D d;
  for_each_pair_block(p, out, [&](const auto& pairs, const auto& emit, std::size_t count) {
    BlockBuffer up, log_cosine;
    [[maybe_unused]] BlockBuffer inv_cos_i;
    for (std::size_t j = 0; j < count; ++j) {
      const PairVectors v = pairs(j);
      up.store(j, hn::VecFromMask(d, above(v)));
      V cosine;
      if constexpr (HalfVector) {
        const V hx = hn::Add(v.lx, v.vx), hy = hn::Add(v.ly, v.vy), hz = hn::Add(v.lz, v.vz);
        cosine = hn::Div(hz, hn::Sqrt(hn::Add(hn::Add(hn::Mul(hx, hx), hn::Mul(hy, hy)), hn::Mul(hz, hz))));
      } else {  // lobe_math.h cos_mirror: −l_x v_x − l_y v_y + l_z v_z
        cosine = hn::Add(hn::Sub(hn::Mul(hn::Neg(v.lx), v.vx), hn::Mul(v.ly, v.vy)), hn::Mul(v.lz, v.vz));
      }
      log_cosine.store(j, clamped_log_or_nan(cosine));
      if constexpr (CameraSignal) inv_cos_i.store(j, hn::Div(hn::Set(d, 1.0), v.lz));
    }
    const auto emit_channel = [&](std::size_t c, std::size_t j, V lobe) {
      V f;
      if constexpr (CameraSignal)
        f = hn::Add(
            hn::Set(d, t.kd[c]),
            hn::Mul(hn::Add(hn::Set(d, t.ka[c]), hn::Mul(hn::Set(d, t.ks[c]), lobe)), inv_cos_i.load(j)));
      else
        f = hn::Add(hn::Set(d, t.kd[c]), hn::Mul(hn::Set(d, t.ks[c]), lobe));
      emit(j, c, hn::IfThenElseZero(hn::MaskFromVec(up.load(j)), f));
    };
    if (t.shared_n) {
      const V n = hn::Set(d, t.n[0]);
      for (std::size_t j = 0; j < count; ++j) {
        const V lobe = clamped_pow_from_log(log_cosine.load(j), n);
        for (std::size_t c = 0; c < out.channels; ++c) emit_channel(c, j, lobe);
      }
    } else {
      for (std::size_t c = 0; c < out.channels; ++c) {
        const V n = hn::Set(d, t.n[c]);
        for (std::size_t j = 0; j < count; ++j)
          emit_channel(c, j, clamped_pow_from_log(log_cosine.load(j), n));
      }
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
