// The model kernels' e^x and max(0, x)^y (brdf/simd/exp_log-inl.h, pair_loop-inl.h clamped_pow,
// through simd::exps and simd::clamped_powers) against libm on every instruction set the
// kernels are compiled for and this CPU runs.
//
// Bounds: exp_of keeps Highway's reduction and polynomial (≤ 1 ULP) and scales by an exact
// addition to the exponent where the result is normal; glibc's exp is within 1 ULP, so the two
// are ≤ 2 ULP apart. Below that range (x ≤ −708, the results subnormal or 0) Highway's Exp
// takes over; there the bound is 2 ULP of the result plus one unit of the last subnormal place,
// 2⁻¹⁰⁷⁴. x^y = exp(y ln x) with Highway's Log (≤ 4 ULP): ln x carries ≤ 4 ULP of |ln x|, which
// y turns into ≤ 4 |y ln x| ULP of the result, plus the 2 of exp and glibc's pow's 1: ≤
// (4 |y ln x| + 3) ULP, the form of the bound tests/brdf/simd_test.cpp allows.
#include <cfloat>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "photogonio/brdf/simd/kernels.h"

namespace photogonio::brdf::simd {
namespace {

// The spacing of doubles at |v| (2⁻¹⁰⁷⁴ in the subnormal range).
double ulp_at(double v) {
  const double a = std::abs(v);
  return std::nextafter(a, INFINITY) - a;
}

class ExpLogSimd : public ::testing::Test {
 protected:
  void TearDown() override { force_target(0); }
};

TEST_F(ExpLogSimd, ExpWithinTwoUlpOfLibmFromUnderflowToOverflowOnEveryTarget) {
  // x uniform on (−760, 709.7) in random order, so that vectors mix the scaled range with lanes
  // below or above it, plus its ends.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-760.0, 709.7);
  std::vector<double> x(1u << 16);
  for (auto& v : x) v = u(rng);
  const double ends[] = {0.0,    -0.0,
                         1e-300, -1e-300,
                         1.0,    -1.0,
                         -708.0, std::nextafter(-708.0, 0.0),
                         709.0,  std::nextafter(709.0, 0.0),
                         -745.0, -1000.0,
                         -1e6,   0.34657359027997264,
                         709.78};
  for (std::size_t k = 0; k < std::size(ends); ++k) x[k] = ends[k];
  // Every lane of some vectors in the scaled range, whatever the vector width.
  for (std::size_t k = 100; k < 200; ++k) x[k] = std::fmod(x[k], 700.0);
  std::vector<double> y(x.size());
  for (const auto t : available_targets()) {
    force_target(t);
    exps(x.data(), y.data(), x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double reference = std::exp(x[k]);
      const double bound = 2.0 * ulp_at(reference) + (x[k] <= -708.0 ? 0x1p-1074 : 0.0);
      ASSERT_LE(std::abs(y[k] - reference), bound)
          << target_name(t) << " exp(" << x[k] << ") = " << y[k] << ", libm " << reference;
    }
  }
}

TEST_F(ExpLogSimd, ClampedPowerAgainstLibmOnEveryTarget) {
  // Bases over the normal range and into the subnormal one, exponents of the models' lobes
  // (0.5 to 5000, and the negative ones of abc); x <= 0 and NaN give 0.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double exponents[] = {0.5, 1.0, 2.7, 30.0, 400.0, 5000.0, -0.82, -2.6};
  std::vector<double> x, y;
  for (int k = 0; k < 1 << 15; ++k) {
    const double r = u(rng);
    x.push_back(r < 0.05   ? -r
                : r < 0.1  ? r * 1e-310
                : r < 0.55 ? std::pow(10.0, -300.0 * u(rng))
                           : 2.0 * u(rng));
    y.push_back(exponents[k % std::size(exponents)]);
  }
  x[7] = NAN;
  x[8] = 0.0;
  x[9] = 1.0;
  std::vector<double> out(x.size());
  for (const auto t : available_targets()) {
    force_target(t);
    clamped_powers(x.data(), y.data(), out.data(), x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!(x[k] > 0.0)) {
        ASSERT_EQ(out[k], 0.0) << target_name(t) << " x = " << x[k];
        continue;
      }
      const double reference = std::pow(x[k], y[k]);
      if (reference > 1e300 || reference < 1e-300) continue;  // overflow and the subnormal range
      const double bound = (4.0 * std::abs(y[k] * std::log(x[k])) + 3.0) * ulp_at(reference);
      ASSERT_LE(std::abs(out[k] - reference), bound)
          << target_name(t) << " " << x[k] << "^" << y[k] << " = " << out[k] << ", libm " << reference;
    }
  }
}

}  // namespace
}  // namespace photogonio::brdf::simd
