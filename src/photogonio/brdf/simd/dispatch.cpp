// Which instruction set the model kernels run: the targets compiled and supported, and forcing
// one (tests run every kernel on each).
#include <algorithm>

#include "photogonio/brdf/simd/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "photogonio/brdf/simd/dispatch.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace photogonio::brdf::simd::HWY_NAMESPACE {

const char* target_of_this_kernel() { return hwy::TargetName(HWY_TARGET); }

}  // namespace photogonio::brdf::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace photogonio::brdf::simd {
HWY_EXPORT(target_of_this_kernel);

std::vector<std::int64_t> available_targets() {
  // Lowest bit first: the best target first on x86. The baseline build's own target (EMU128 for
  // SSE2) runs on every CPU, though Highway leaves it out once a better one is supported.
  std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  if (std::find(targets.begin(), targets.end(), HWY_STATIC_TARGET) == targets.end())
    targets.push_back(HWY_STATIC_TARGET);
  return targets;
}

std::string target_name(std::int64_t target) { return hwy::TargetName(target); }

std::string active_target() { return HWY_DYNAMIC_DISPATCH(target_of_this_kernel)(); }

void force_target(std::int64_t target) { hwy::SetSupportedTargetsForTest(target); }

}  // namespace photogonio::brdf::simd
#endif
