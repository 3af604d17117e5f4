// The m2 cost's vector sum (fit/simd/m2_cost_simd.cpp) against the formula summed in order with
// std::log1p, on every instruction set the kernels are compiled for and this CPU runs.
//
// Tolerance: Highway's Log1p is within 2 ULP, libm's within 1; a difference d = g_m − g_e with
// |g_e| ≤ 250 |d| (the samples below: model values 1–10 % off, f cos ≤ 5) then carries ≤ 750 ULP
// relative error, its square 1500; the sum of positive terms in another order adds ≤ n ULP
// (n = 2001). The cost's relative difference is then ≤ 3501 · 2⁻⁵³ ≈ 3.9e-13 < 1e-12.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "photogonio/brdf/simd/kernels.h"
#include "photogonio/fit/cost.h"

namespace photogonio::fit {
namespace {

// n samples of two channels with cos θ_i in (0.05, 1), f_m in (0.01, 5), weights in (0, 2).
measure::SampleTable random_table(std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  measure::SampleTable t;
  t.channels = {"a", "b"};
  t.quantity = "brdf";
  for (std::size_t i = 0; i < n; ++i) {
    measure::Sample s;
    s.light_id = "L0";
    s.lz = 0.05 + 0.95 * u(rng);
    s.lx = std::sqrt(1.0 - s.lz * s.lz);
    s.vz = 1.0;
    s.beta = {0.01 + 5.0 * u(rng), 0.01 + 5.0 * u(rng)};
    s.u_beta = {0.01, 0.01};
    t.append(s);
  }
  return t;
}

TEST(M2CostSimd, MatchesTheOrderedScalarSumOnEveryTarget) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = 2001;  // not a multiple of a vector width
  const auto table = random_table(n, rng);
  std::vector<std::size_t> rows(n);
  for (std::size_t i = 0; i < n; ++i) rows[i] = i;
  std::vector<double> weights(n);
  for (auto& w : weights) w = 2.0 * u(rng);
  const SampleSet s = make_sample_set(table, rows, std::nullopt, weights);
  // Model values 1–10 % off the measured ones; in the second set a few below zero (−f cos > −1),
  // which the kernel hands to std::log1p.
  Eigen::ArrayXXd fe(static_cast<Eigen::Index>(n), 2), fe_negative;
  for (Eigen::Index k = 0; k < fe.size(); ++k)
    fe.data()[k] =
        s.f_measured.data()[k] * (u(rng) < 0.5 ? 1.0 - (0.01 + 0.09 * u(rng)) : 1.0 + 0.01 + 0.09 * u(rng));
  fe_negative = fe;
  for (Eigen::Index k = 0; k < fe.size(); k += 97) fe_negative.data()[k] = -0.5 * u(rng);

  auto ordered = [&](const Eigen::ArrayXXd& f) {
    double total = 0.0, weight_sum = 0.0;
    for (Eigen::Index k = 0; k < s.weight.size(); ++k) weight_sum += s.weight(k);
    for (Eigen::Index c = 0; c < 2; ++c) {
      double acc = 0.0;
      for (Eigen::Index k = 0; k < f.rows(); ++k) {
        const double cz = s.cos_theta_i(k);
        const double d = std::log1p(s.f_measured(k, c) * cz) - std::log1p(std::max(f(k, c) * cz, -0.999999));
        acc += s.weight(k) * d * d;
      }
      total += std::sqrt(acc / weight_sum);
    }
    return total;
  };
  const Cost cost(CostKind::m2, s);
  for (const auto target : brdf::simd::available_targets()) {
    brdf::simd::force_target(target);
    for (const Eigen::ArrayXXd* f : {&fe, &fe_negative}) {
      const double expected = ordered(*f);
      EXPECT_NEAR(cost.value(*f), expected, 1e-12 * expected) << brdf::simd::target_name(target);
    }
  }
  brdf::simd::force_target(0);
}

}  // namespace
}  // namespace photogonio::fit
