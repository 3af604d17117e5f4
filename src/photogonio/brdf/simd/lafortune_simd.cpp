// Vector kernel of lafortune.cpp: kd_c + Σ_k w_kc max(0, cx l_x v_x + cy l_y v_y + cz l_z v_z)^n_kc
// ([Lafortune1997]; [Sole2019, Eq 2.14]), the normalisation of [PaperVII, Eq 10] in w.
#include <type_traits>

#include "photogonio/brdf/simd/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/lafortune_simd.cpp"
#include "hwy/aligned_allocator.h"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "photogonio/brdf/simd/pair_loop-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {

// Flattened: every stage's lambda inlined. An out-of-line one would hold the emitter in memory,
// which each streamed store (an opaque write) makes the compiler load again.
__attribute__((flatten)) void lafortune_kernel(const PairArrays& p, const LafortuneTables& t,
                                               const ChannelColumns& out) {
  const D d;
  const std::size_t nc = out.channels, lanes = hn::Lanes(d);
  // Each channel's sum over the lobes for a block, added up lobe by lobe in the scalar loop's
  // order (one lobe goes straight to the output).
  const auto sums = hwy::AllocateAligned<double>(t.lobes > 1 ? nc * kBlockVectors * lanes : 1);
  const auto sum_at = [&](std::size_t c, std::size_t j) {
    return sums.get() + (c * kBlockVectors + j) * lanes;
  };
  // The cosine of lobe table entry e, cx l_x v_x + cy l_y v_y + cz l_z v_z, from the products.
  const auto cosine = [&](std::size_t e, V xx, V yy, V zz) {
    return hn::Add(hn::Add(hn::Mul(hn::Set(d, t.cx[e]), xx), hn::Mul(hn::Set(d, t.cy[e]), yy)),
                   hn::Mul(hn::Set(d, t.cz[e]), zz));
  };
  // One lobe of one shape (kOneShape): its logarithm straight from the pairs, its power straight
  // to the output; else the products kept for each lobe table entry.
  const auto run = [&](auto one_shape) {
    constexpr bool kOneShape = decltype(one_shape)::value;
    for_each_pair_block(p, out, [&](const auto& pairs, const auto& emit, std::size_t count) {
      // The products (l_x v_x, l_y v_y, l_z v_z); ln of a lobe's cosine.
      BlockBuffer up, xx, yy, zz, log_cosine;
      for (std::size_t j = 0; j < count; ++j) {
        const PairVectors v = pairs(j);
        up.store(j, hn::VecFromMask(d, above(v)));
        const V x = hn::Mul(v.lx, v.vx), y = hn::Mul(v.ly, v.vy), z = hn::Mul(v.lz, v.vz);
        if constexpr (kOneShape) {
          log_cosine.store(j, clamped_log_or_nan(cosine(0, x, y, z)));
        } else {
          xx.store(j, x);
          yy.store(j, y);
          zz.store(j, z);
        }
      }
      const auto log_stage = [&](std::size_t e) {
        for (std::size_t j = 0; j < count; ++j)
          log_cosine.store(j, clamped_log_or_nan(cosine(e, xx.load(j), yy.load(j), zz.load(j))));
      };
      // The power n of log_cosine, handed to use(c, j, value) for channels [c_first, c_last) as
      // soon as it is computed (the output's stores spread over the stage).
      const auto power_stage = [&](double n, std::size_t c_first, std::size_t c_last, auto&& use) {
        const V exponent = hn::Set(d, n);
        for (std::size_t j = 0; j < count; ++j) {
          const V power = clamped_pow_from_log(log_cosine.load(j), exponent);
          for (std::size_t c = c_first; c < c_last; ++c) use(c, j, power);
        }
      };
      const auto above_or_zero = [&](std::size_t j, V value) {
        return hn::IfThenElseZero(hn::MaskFromVec(up.load(j)), value);
      };
      const auto emit_one_lobe = [&](std::size_t c, std::size_t j, V lobe) {  // kd_c + w_c lobe_c
        emit(j, c, above_or_zero(j, hn::Add(hn::Set(d, t.kd[c]), hn::Mul(hn::Set(d, t.w[c]), lobe))));
      };
      if constexpr (kOneShape) {
        power_stage(t.n[0], 0, nc, emit_one_lobe);
      } else {
        // Lobe k's power in each channel: once for a shared shape; one logarithm and a power per
        // channel for a shared base (only n per channel); else both per channel.
        const auto lobe_powers = [&](std::size_t k, auto&& use) {
          const std::size_t e0 = k * nc;
          if (t.shape_shared[k]) {
            log_stage(e0);
            power_stage(t.n[e0], 0, nc, use);
          } else if (t.base_shared[k]) {
            log_stage(e0);
            for (std::size_t c = 0; c < nc; ++c) power_stage(t.n[e0 + c], c, c + 1, use);
          } else {
            for (std::size_t c = 0; c < nc; ++c) {
              log_stage(e0 + c);
              power_stage(t.n[e0 + c], c, c + 1, use);
            }
          }
        };
        if (t.lobes == 1) {
          lobe_powers(0, emit_one_lobe);
          return;
        }
        for (std::size_t c = 0; c < nc; ++c) {
          const V kd = hn::Set(d, t.kd[c]);
          for (std::size_t j = 0; j < count; ++j) hn::Store(kd, d, sum_at(c, j));
        }
        for (std::size_t k = 0; k < t.lobes; ++k)
          lobe_powers(k, [&](std::size_t c, std::size_t j, V lobe) {
            const V term = hn::Mul(hn::Set(d, t.w[k * nc + c]), lobe);
            hn::Store(hn::Add(hn::Load(d, sum_at(c, j)), term), d, sum_at(c, j));
          });
        for (std::size_t c = 0; c < nc; ++c)
          for (std::size_t j = 0; j < count; ++j) emit(j, c, above_or_zero(j, hn::Load(d, sum_at(c, j))));
      }
    });
  };
  if (t.lobes == 1 && t.shape_shared[0])
    run(std::true_type{});
  else
    run(std::false_type{});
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
