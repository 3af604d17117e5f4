// `photogonio fit X.binary`: a model fitted to a MERL table. The table is written by
// `photogonio merl export` from a known Ward model, so the fit must give that model back; the
// sampling options are recorded in the FitResult and bad ones are refused.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace photogonio::test {
namespace {

namespace fs = std::filesystem;

const nlohmann::json kTruth = {
    {"model", "ward"}, {"params", {{"kd", {0.3, 0.2, 0.1}}, {"ks", {0.08, 0.06, 0.04}}, {"alpha", 0.15}}}};

TEST(FitMerlCli, FitOfATableWrittenFromAWardModelRecoversItsParameters) {
  const auto dir = temp_dir("fit_merl");
  std::ofstream(dir / "ward.json") << kTruth.dump();
  auto r = run_cli("merl export " + q(dir / "ward.json") + " --out " + q(dir / "ward.binary") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("fit " + q(dir / "ward.binary") +
              " --model ward --cost m2 --seed 3 --merl-step 3,3,6 --merl-max-theta 80 --quiet --out " +
              q(dir / "fit.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(dir / "fit.json");
  const auto& p = j.at("model").at("params");
  // The table holds the model itself (float64 bins at the bins' own angles): only the
  // optimiser's stopping tolerance separates the fit from the truth.
  for (const char* name : {"kd", "ks"})
    for (int c = 0; c < 3; ++c) {
      const double truth = kTruth["params"][name][c].get<double>();
      EXPECT_NEAR(p.at(name).at(c).get<double>(), truth, 0.005 * truth) << name << "[" << c << "]";
    }
  EXPECT_NEAR(p.at("alpha").get<double>(), 0.15, 0.005 * 0.15);
  const auto& sampling = j.at("input").at("merl_sampling");
  EXPECT_EQ(sampling.at("step"), nlohmann::json({3, 3, 6}));
  EXPECT_EQ(sampling.at("max_theta_deg").get<double>(), 80.0);

  // Bad sampling options: exit 2, nothing written.
  for (const std::string bad :
       {"--merl-step 0,3,6", "--merl-step 3,3", "--merl-max-theta 95", "--merl-u 0"}) {
    r = run_cli("fit " + q(dir / "ward.binary") + " --model ward " + bad + " --quiet --out " +
                q(dir / "bad.json"));
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "bad.json")) << bad;
  }
}

}  // namespace
}  // namespace photogonio::test
