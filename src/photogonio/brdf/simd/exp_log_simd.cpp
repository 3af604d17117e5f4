// The kernels' exp and x^y (exp_log-inl.h, pair_loop-inl.h clamped_pow) over arrays, for tests.
#include "photogonio/brdf/simd/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/exp_log_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "photogonio/brdf/simd/pair_loop-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {

// Whole vectors; the tail through a padded vector.
template <class F>
void over_vectors(std::size_t n, F&& f) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) f(i, lanes);
  if (i < n) f(i, n - i);
}

void exps_kernel(const double* x, double* out, std::size_t n) {
  const D d;
  over_vectors(n, [&](std::size_t i, std::size_t count) {
    HWY_ALIGN double buffer[HWY_MAX_BYTES / sizeof(double)] = {};
    for (std::size_t k = 0; k < count; ++k) buffer[k] = x[i + k];
    hn::Store(exp_of(d, hn::Load(d, buffer)), d, buffer);
    for (std::size_t k = 0; k < count; ++k) out[i + k] = buffer[k];
  });
}

void clamped_powers_kernel(const double* x, const double* y, double* out, std::size_t n) {
  const D d;
  over_vectors(n, [&](std::size_t i, std::size_t count) {
    HWY_ALIGN double bx[HWY_MAX_BYTES / sizeof(double)] = {}, by[HWY_MAX_BYTES / sizeof(double)] = {};
    for (std::size_t k = 0; k < count; ++k) {
      bx[k] = x[i + k];
      by[k] = y[i + k];
    }
    hn::Store(clamped_pow(hn::Load(d, bx), hn::Load(d, by)), d, bx);
    for (std::size_t k = 0; k < count; ++k) out[i + k] = bx[k];
  });
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::brdf::simd {
HWY_EXPORT(exps_kernel);
HWY_EXPORT(clamped_powers_kernel);
void exps(const double* x, double* out, std::size_t n) { HWY_DYNAMIC_DISPATCH(exps_kernel)(x, out, n); }
void clamped_powers(const double* x, const double* y, double* out, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(clamped_powers_kernel)(x, y, out, n);
}
}  // namespace photogonio::brdf::simd
#endif
