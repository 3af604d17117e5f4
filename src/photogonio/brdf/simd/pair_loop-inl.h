// Per-instruction-set building blocks of the model kernels (included once per target by
// Highway's foreach_target.h): the loops over vectors and blocks of direction pairs, x^y, and
// vector forms of the microfacet terms of microfacet.h, each with the scalar version's operation
// order except the Fresnel term and G/(cosθi cosθr), which are quotients taken in one division.
#if defined(PHOTOGONIO_BRDF_SIMD_PAIR_LOOP_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef PHOTOGONIO_BRDF_SIMD_PAIR_LOOP_INL_H_
#undef PHOTOGONIO_BRDF_SIMD_PAIR_LOOP_INL_H_
#else
#define PHOTOGONIO_BRDF_SIMD_PAIR_LOOP_INL_H_
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numbers>

#include "hwy/cache_control.h"
#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"
#include "photogonio/brdf/simd/exp_log-inl.h"
#include "photogonio/brdf/simd/kernels.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;

// The six direction components of one vector of pairs.
struct PairVectors {
  V lx, ly, lz, vx, vy, vz;
};

// Outputs of at least this many bytes are written with non-temporal stores (hn::Stream): values
// that would leave the caches before anything reads them then skip the read of each cache line
// that an ordinary store makes before writing it.
constexpr std::size_t kStreamedOutputBytes = std::size_t{8} << 20;

// Where the results of a run of whole vectors of pairs go: channel c of vector j of the run at
// f[c · stride + j · lanes], streamed or stored.
struct RunColumns {
  double* f;
  std::size_t stride;
  bool stream;
  void operator()(std::size_t j, std::size_t c, V value) const {
    const D d;
    double* at = f + c * stride + j * hn::Lanes(d);
    if (stream)
      hn::Stream(value, d, at);
    else
      hn::StoreU(value, d, at);
  }
};
// Where the results of a partial vector go: its first `rest` lanes at f[c · stride + k].
struct PartialColumns {
  double* f;
  std::size_t stride;
  std::size_t rest;
  void operator()(std::size_t, std::size_t c, V value) const {
    constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / sizeof(double);
    HWY_ALIGN double result[kMaxLanes];
    hn::Store(value, D(), result);
    for (std::size_t k = 0; k < rest; ++k) f[c * stride + k] = result[k];
  }
};

// The loop shared by for_each_pair_vector and for_each_pair_block: calls
// run(load, emit, count) for runs of up to kVectors vectors of pairs, where load(j) gives
// vector j of the run and emit(j, c, value) stores its channel c. The pairs come from the six
// arrays or, when p.l_xyz is set, from interleaved rows split in registers (one pass over the
// input, no copy). A partial vector (the last one, and for streamed output the first, up to the
// columns' vector alignment) is a run of its own, padded with normal-incidence pairs whose
// results are dropped.
template <std::size_t kVectors, class Run>
HWY_INLINE void for_each_pair_run(const PairArrays& p, const ChannelColumns& out, Run&& run) {
  const D d;
  const std::size_t lanes = hn::Lanes(d), vector_bytes = lanes * sizeof(double);
  const double* src[6] = {p.lx, p.ly, p.lz, p.vx, p.vy, p.vz};
  const auto component = [&](std::size_t k, std::size_t pair) {
    if (p.l_xyz == nullptr) return src[k][pair];
    return (k < 3 ? p.l_xyz : p.v_xyz)[3 * pair + k % 3];
  };
  auto partial = [&](std::size_t i, std::size_t rest) {
    constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / sizeof(double);
    HWY_ALIGN double pad[6][kMaxLanes];
    for (std::size_t k = 0; k < 6; ++k)
      for (std::size_t j = 0; j < lanes; ++j)
        pad[k][j] = j < rest ? component(k, i + j) : (k == 2 || k == 5 ? 1.0 : 0.0);
    const auto load = [&](std::size_t) {
      return PairVectors{hn::Load(d, pad[0]), hn::Load(d, pad[1]), hn::Load(d, pad[2]),
                         hn::Load(d, pad[3]), hn::Load(d, pad[4]), hn::Load(d, pad[5])};
    };
    run(load, PartialColumns{out.f + i, out.stride, rest}, std::size_t{1});
  };
  // Streamed: every column at the same offset within a vector, the first pairs up to the
  // alignment as a partial vector.
  const auto offset = reinterpret_cast<std::uintptr_t>(out.f) % vector_bytes;
  const bool stream = lanes > 1 && p.n * out.channels * sizeof(double) >= kStreamedOutputBytes &&
                      offset % sizeof(double) == 0 && (out.stride * sizeof(double)) % vector_bytes == 0;
  std::size_t i = 0;
  if (stream && offset != 0) {
    i = std::min(p.n, (vector_bytes - offset) / sizeof(double));
    partial(0, i);
  }
  const auto runs = [&](const auto& load_at) {
    for (; i + lanes <= p.n;) {
      const std::size_t count = std::min(kVectors, (p.n - i) / lanes);
      const std::size_t first = i;
      run([&](std::size_t j) { return load_at(first + j * lanes); },
          RunColumns{out.f + first, out.stride, stream}, count);
      i += count * lanes;
    }
  };
  if (p.l_xyz != nullptr) {
    runs([&](std::size_t k) {
      PairVectors v;
      hn::LoadInterleaved3(d, p.l_xyz + 3 * k, v.lx, v.ly, v.lz);
      hn::LoadInterleaved3(d, p.v_xyz + 3 * k, v.vx, v.vy, v.vz);
      return v;
    });
  } else {
    runs([&](std::size_t k) {
      return PairVectors{hn::LoadU(d, p.lx + k), hn::LoadU(d, p.ly + k), hn::LoadU(d, p.lz + k),
                         hn::LoadU(d, p.vx + k), hn::LoadU(d, p.vy + k), hn::LoadU(d, p.vz + k)};
    });
  }
  // The streamed values visible to this core's later loads (and ordered before what the caller
  // publishes to other threads).
  if (stream) hwy::FlushStream();
  if (i < p.n) partial(i, p.n - i);
}

// Calls body(pairs, emit) for every vector of pairs; body calls emit(c, value) once per channel.
template <class Body>
HWY_INLINE void for_each_pair_vector(const PairArrays& p, const ChannelColumns& out, Body&& body) {
  for_each_pair_run<1>(p, out, [&](const auto& load, const auto& columns, std::size_t) {
    body(load(0), [&](std::size_t c, V value) { columns(0, c, value); });
  });
}

// Vectors of pairs per block of for_each_pair_block: 128 pairs with AVX-512, whose
// intermediate values (a few vectors each) stay in the level-1 cache.
constexpr std::size_t kBlockVectors = 16;

// Calls body(load, emit, count) for blocks of up to kBlockVectors vectors of pairs: load(j)
// gives vector j, emit(j, c, value) stores its channel c. A kernel whose formula is one long
// chain of dependent operations (a power, a quotient, a square root) runs it stage by stage
// over the block, each stage's results kept in buffers for the next: the independent vectors
// of a stage then overlap in the processor's out-of-order window, which one vector's whole
// chain would fill.
template <class Body>
HWY_INLINE void for_each_pair_block(const PairArrays& p, const ChannelColumns& out, Body&& body) {
  for_each_pair_run<kBlockVectors>(p, out, body);
}

// One value per lane for each vector of a block (a stage's results).
struct BlockBuffer {
  HWY_ALIGN double at[kBlockVectors * HWY_MAX_BYTES / sizeof(double)];
  void store(std::size_t j, V value) { hn::Store(value, D(), at + j * hn::Lanes(D())); }
  V load(std::size_t j) const { return hn::Load(D(), at + j * hn::Lanes(D())); }
};

// Whether both directions are above the surface.
HWY_INLINE auto above(const PairVectors& v) {
  const D d;
  return hn::And(hn::Gt(v.lz, hn::Zero(d)), hn::Gt(v.vz, hn::Zero(d)));
}

// max(0, x)^y as exp(y ln x), 0 for x <= 0 (lobe_math.h clamped_pow), in two stages that a
// block keeps apart: ln x where x > 0 and NaN elsewhere (one vector, for a BlockBuffer; powers
// of the same base share it), then from it the power.
HWY_INLINE V clamped_log_or_nan(V x) {
  const D d;
  const auto positive = hn::Gt(x, hn::Zero(d));
  return hn::IfThenElse(positive, log_of(d, hn::IfThenElse(positive, x, hn::Set(d, 1.0))), hn::NaN(d));
}
HWY_INLINE V clamped_pow_from_log(V log_or_nan, V y) {
  const D d;
  const auto positive = hn::Not(hn::IsNaN(log_or_nan));
  return hn::IfThenElseZero(positive, exp_of(d, hn::Mul(y, log_or_nan), positive));
}
HWY_INLINE V clamped_pow(V x, V y) { return clamped_pow_from_log(clamped_log_or_nan(x), y); }

// A value as numerator / denominator, so that products of quotients take one division.
struct Quotient {
  V numerator, denominator;
};
HWY_INLINE V value_of(const Quotient& q) { return hn::Div(q.numerator, q.denominator); }
HWY_INLINE V product_of(const Quotient& q, const Quotient& r) {
  return hn::Div(hn::Mul(q.numerator, r.numerator), hn::Mul(q.denominator, r.denominator));
}

// microfacet.h fresnel_unpolarised: exact unpolarised Fresnel, c = v·h ([Cook1982, §4]),
// ½ a²(1 + b²) with a = (g − c)/(g + c) and b = (c(g + c) − 1)/(c(g − c) + 1) as one
// quotient, ½ (g − c)² (s² + t²) / ((g + c)² s²) with s = c(g − c) + 1, t = c(g + c) − 1: its
// numerator and denominator are sums and products of the scalar form's terms, with no new
// cancellation, so its value is within a few ULP of the scalar form's. 1/1 under total
// internal reflection.
HWY_INLINE Quotient fresnel_unpolarised_quotient(V c, V eta) {
  const D d;
  const V one = hn::Set(d, 1.0);
  const V g2 = hn::Sub(hn::Add(hn::Mul(eta, eta), hn::Mul(c, c)), one);
  const auto total = hn::Le(g2, hn::Zero(d));
  const V g = hn::Sqrt(hn::IfThenElse(total, one, g2));
  const V g_minus_c = hn::Sub(g, c), g_plus_c = hn::Add(g, c);
  const V s = hn::Add(hn::Mul(c, g_minus_c), one);
  const V t = hn::Sub(hn::Mul(c, g_plus_c), one);
  const V numerator =
      hn::Mul(hn::Mul(hn::Set(d, 0.5), hn::Mul(g_minus_c, g_minus_c)), hn::Add(hn::Mul(s, s), hn::Mul(t, t)));
  const V denominator = hn::Mul(hn::Mul(g_plus_c, g_plus_c), hn::Mul(s, s));
  return {hn::IfThenElse(total, one, numerator), hn::IfThenElse(total, one, denominator)};
}
HWY_INLINE V fresnel_unpolarised(V c, V eta) { return value_of(fresnel_unpolarised_quotient(c, eta)); }

// microfacet.h cook_torrance_g: min(1, 2(n·h)(n·v)/c, 2(n·h)(n·l)/c) [Sole2019, Eq 2.17].
HWY_INLINE V cook_torrance_g(V nh, V nl, V nv, V c) {
  const D d;
  const V k = hn::Div(hn::Mul(hn::Set(d, 2.0), nh), c);
  return hn::Min(hn::Set(d, 1.0), hn::Min(hn::Mul(k, nv), hn::Mul(k, nl)));
}

// cook_torrance_g(nh, nl, nv, c)/(nl nv) as the quotient min(c, 2 nh nv, 2 nh nl)/(c nl nv):
// the same minimum of positive terms, each multiplied by 1/(nl nv) (within a few ULP).
HWY_INLINE Quotient cook_torrance_g_over_cosines(V nh, V nl, V nv, V c) {
  const D d;
  const V two_nh = hn::Mul(hn::Set(d, 2.0), nh);
  return {hn::Min(c, hn::Min(hn::Mul(two_nh, nv), hn::Mul(two_nh, nl))), hn::Mul(hn::Mul(c, nl), nv)};
}

// microfacet.h fresnel_schlick: f0 + (1 − f0)(1 − c)⁵ [Schlick1994, Eq 24].
HWY_INLINE V fresnel_schlick(V c, V f0) {
  const D d;
  const V one = hn::Set(d, 1.0);
  const V m = hn::Sub(one, c);
  const V m2 = hn::Mul(m, m);
  return hn::Add(f0, hn::Mul(hn::Mul(hn::Mul(hn::Sub(one, f0), m2), m2), m));
}

// microfacet.h ggx_d: Trowbridge–Reitz D for a unit h [Heitz2014, Eq 85].
HWY_INLINE V ggx_d(V hx, V hy, V hz, V ax, V ay) {
  const D d;
  const V t =
      hn::Add(hn::Add(hn::Div(hn::Mul(hx, hx), hn::Mul(ax, ax)), hn::Div(hn::Mul(hy, hy), hn::Mul(ay, ay))),
              hn::Mul(hz, hz));
  const V denom = hn::Mul(hn::Mul(hn::Mul(hn::Mul(hn::Set(d, std::numbers::pi), ax), ay), t), t);
  return hn::Div(hn::Set(d, 1.0), denom);
}

// microfacet.h ggx_lambda: Smith Λ(w) [Heitz2014, Eq 86].
HWY_INLINE V ggx_lambda(V wx, V wy, V wz, V ax, V ay) {
  const D d;
  const V one = hn::Set(d, 1.0);
  const V num = hn::Add(hn::Mul(hn::Mul(hn::Mul(ax, ax), wx), wx), hn::Mul(hn::Mul(hn::Mul(ay, ay), wy), wy));
  const V root = hn::Sqrt(hn::Add(one, hn::Div(num, hn::Mul(wz, wz))));
  return hn::Mul(hn::Set(d, 0.5), hn::Add(hn::Set(d, -1.0), root));
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // PHOTOGONIO_BRDF_SIMD_PAIR_LOOP_INL_H_
