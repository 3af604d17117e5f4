// Vector kernel of lambert.cpp: f_c = kd_c/π above the surface [Sole2019, Eq 2.10].
#include "photogonio/brdf/simd/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/lambert_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "photogonio/brdf/simd/pair_loop-inl.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {

void lambert_kernel(const PairArrays& p, const double* kd_pi, const ChannelColumns& out) {
  const D d;
  for_each_pair_vector(p, out, [&](const PairVectors& v, auto&& emit) {
    const auto up = above(v);
    for (std::size_t c = 0; c < out.channels; ++c) emit(c, hn::IfThenElseZero(up, hn::Set(d, kd_pi[c])));
  });
}

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::brdf::simd {
HWY_EXPORT(lambert_kernel);
void lambert(const PairArrays& p, const double* kd_pi, const ChannelColumns& out) {
  HWY_DYNAMIC_DISPATCH(lambert_kernel)(p, kd_pi, out);
}
}  // namespace photogonio::brdf::simd
#endif
