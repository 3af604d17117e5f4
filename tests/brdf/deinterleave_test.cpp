// The interleaved-rows split (brdf/simd/deinterleave.h) against the plain element copy, on every
// instruction set, for lengths around the vector width and with a tail.
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include "photogonio/brdf/simd/deinterleave.h"
#include "photogonio/brdf/simd/kernels.h"

namespace photogonio::brdf {
namespace {

TEST(Deinterleave, SplitsRowsExactlyOnEveryTargetAndLength) {
  for (const auto target : simd::available_targets()) {
    simd::force_target(target);
    for (const std::size_t n : {0, 1, 2, 3, 7, 8, 9, 31, 4097}) {
      std::vector<double> l(3 * n), v(3 * n);
      for (std::size_t k = 0; k < 3 * n; ++k) {
        l[k] = 0.5 + static_cast<double>(k);
        v[k] = -0.25 - static_cast<double>(k);
      }
      DirectionBatch dirs;
      dirs.resize(5);  // a batch in use before: resized to n
      simd::assign_interleaved(l.data(), v.data(), n, dirs);
      ASSERT_EQ(dirs.size(), n) << simd::target_name(target);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(dirs.lx[i], l[3 * i]) << simd::target_name(target) << " n=" << n << " i=" << i;
        ASSERT_EQ(dirs.ly[i], l[3 * i + 1]);
        ASSERT_EQ(dirs.lz[i], l[3 * i + 2]);
        ASSERT_EQ(dirs.vx[i], v[3 * i]);
        ASSERT_EQ(dirs.vy[i], v[3 * i + 1]);
        ASSERT_EQ(dirs.vz[i], v[3 * i + 2]);
      }
    }
  }
  simd::force_target(0);
}

}  // namespace
}  // namespace photogonio::brdf
