// Vector kernel of lafortune.cpp: kd_c + Σ_k w_kc max(0, cx l_x v_x + cy l_y v_y + cz l_z v_z)^n_kc
// ([Lafortune1997]; [Sole2019, Eq 2.14]), the normalisation of [PaperVII, Eq 10] in w.
#include "photogonio/brdf/simd/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/lafortune_simd.cpp"
#include "hwy/aligned_allocator.h"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "photogonio/brdf/simd/pair_loop-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {

void lafortune_kernel(const PairArrays& p, const LafortuneTables& t, const ChannelColumns& out) {
  const D d;
  const std::size_t nc = out.channels, lanes = hn::Lanes(d);
  // Each channel's sum over the lobes for the current vector of pairs, added up lobe by lobe in
  // the scalar loop's order.
  const auto sums = hwy::AllocateAligned<double>(nc * lanes + 1);
  double* sum = sums.get();
  for_each_pair_vector(p, out, [&](const PairVectors& v, auto&& emit) {
    const auto up = above(v);
    const V xx = hn::Mul(v.lx, v.vx), yy = hn::Mul(v.ly, v.vy), zz = hn::Mul(v.lz, v.vz);
    auto lobe = [&](std::size_t j) {
      const V cosine = hn::Add(hn::Add(hn::Mul(hn::Set(d, t.cx[j]), xx), hn::Mul(hn::Set(d, t.cy[j]), yy)),
                               hn::Mul(hn::Set(d, t.cz[j]), zz));
      return clamped_pow(cosine, hn::Set(d, t.n[j]));
    };
    auto add = [&](std::size_t c, V term) {
      hn::Store(hn::Add(hn::Load(d, sum + c * lanes), term), d, sum + c * lanes);
    };
    for (std::size_t c = 0; c < nc; ++c) hn::Store(hn::Set(d, t.kd[c]), d, sum + c * lanes);
    for (std::size_t k = 0; k < t.lobes; ++k) {
      const std::size_t j0 = k * nc;
      if (t.shape_shared[k]) {
        const V shared = lobe(j0);
        for (std::size_t c = 0; c < nc; ++c) add(c, hn::Mul(hn::Set(d, t.w[j0 + c]), shared));
      } else {
        for (std::size_t c = 0; c < nc; ++c) add(c, hn::Mul(hn::Set(d, t.w[j0 + c]), lobe(j0 + c)));
      }
    }
    for (std::size_t c = 0; c < nc; ++c) emit(c, hn::IfThenElseZero(up, hn::Load(d, sum + c * lanes)));
  });
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::brdf::simd {
HWY_EXPORT(lafortune_kernel);
void lafortune(const PairArrays& p, const LafortuneTables& t, const ChannelColumns& out) {
  HWY_DYNAMIC_DISPATCH(lafortune_kernel)(p, t, out);
}
}  // namespace photogonio::brdf::simd
#endif
