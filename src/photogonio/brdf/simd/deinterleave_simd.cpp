// Interleaved (x, y, z) rows into a DirectionBatch's six arrays (deinterleave.h).
#include "photogonio/brdf/simd/deinterleave.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/deinterleave_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void split_rows(const double* HWY_RESTRICT xyz, std::size_t n, double* HWY_RESTRICT x, double* HWY_RESTRICT y,
                double* HWY_RESTRICT z) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    hn::Vec<decltype(d)> vx, vy, vz;
    hn::LoadInterleaved3(d, xyz + 3 * i, vx, vy, vz);
    hn::StoreU(vx, d, x + i);
    hn::StoreU(vy, d, y + i);
    hn::StoreU(vz, d, z + i);
  }
  for (; i < n; ++i) {
    x[i] = xyz[3 * i];
    y[i] = xyz[3 * i + 1];
    z[i] = xyz[3 * i + 2];
  }
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::brdf::simd {
HWY_EXPORT(split_rows);

void assign_interleaved(const double* l_xyz, const double* v_xyz, std::size_t n, DirectionBatch& dirs) {
  dirs.resize(n);
  HWY_DYNAMIC_DISPATCH(split_rows)(l_xyz, n, dirs.lx.data(), dirs.ly.data(), dirs.lz.data());
  HWY_DYNAMIC_DISPATCH(split_rows)(v_xyz, n, dirs.vx.data(), dirs.vy.data(), dirs.vz.data());
}

}  // namespace photogonio::brdf::simd
#endif
