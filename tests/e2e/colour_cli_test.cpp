// End-to-end tests of `photogonio colour …` and `photogonio calibrate sensitivity|matrix`.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "photogonio/core/csv.h"
#include "support/test_support.h"

namespace fs = std::filesystem;
using photogonio::test::run_cli;

namespace {

using photogonio::test::q;

}  // namespace

TEST(ColourCli, DeltaEOnSharmaPairsCarriesColumnsThrough) {
  const fs::path dir = photogonio::test::temp_dir("colour-de");
  const fs::path out = dir / "out.csv";
  const auto r = run_cli("colour delta-e " + q(photogonio::test::reference_data("ciede2000_sharma.csv")) +
                         " --formula ciede2000 --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = photogonio::read_csv(out);
  ASSERT_EQ(t.row_count(), 34u);
  EXPECT_TRUE(t.has_column("dE00"));  // carried through
  for (std::size_t i = 0; i < t.row_count(); ++i) EXPECT_NEAR(t.number(i, "dE"), t.number(i, "dE00"), 1e-4);
  // Existing output without --force is refused and left untouched.
  const std::string before = photogonio::test::read_text(out);
  const auto again = run_cli("colour delta-e " + q(photogonio::test::reference_data("ciede2000_sharma.csv")) +
                             " --formula cie76 --out " + q(out));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos);
  EXPECT_EQ(photogonio::test::read_text(out), before);
  fs::remove_all(dir);
}

TEST(ColourCli, DeltaEBadInput) {
  const fs::path dir = photogonio::test::temp_dir("colour-de-bad");
  photogonio::test::write_text(dir / "missing.csv", "L1,a1,b1,L2,a2\n50,0,0,50,0\n");
  auto r = run_cli("colour delta-e " + q(dir / "missing.csv") + " --out " + q(dir / "o.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("b2"), std::string::npos) << r.err;
  photogonio::test::write_text(dir / "nan.csv", "L1,a1,b1,L2,a2,b2\n50,0,0,50,0,0\n50,nan,0,50,0,0\n");
  r = run_cli("colour delta-e " + q(dir / "nan.csv") + " --out " + q(dir / "o.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nan.csv:3"), std::string::npos) << r.err;
  r = run_cli("colour delta-e " + q(dir / "nan.csv") + " --formula cie94 --out " + q(dir / "o.csv"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "o.csv"));
  fs::remove_all(dir);
}

TEST(ColourCli, XyzOfPerfectDiffuserAndGrey) {
  const fs::path dir = photogonio::test::temp_dir("colour-xyz");
  photogonio::test::write_text(dir / "s.csv", "# two samples\nwavelength_nm,white,grey\n360,1,0.18\n830,1,0.18\n");
  const auto r = run_cli("colour xyz " + q(dir / "s.csv") + " --illuminant D65 --observer 1931-2 --out " +
                         q(dir / "xyz.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = photogonio::read_csv(dir / "xyz.csv");
  ASSERT_EQ(t.header, (std::vector<std::string>{"sample", "X", "Y", "Z", "x", "y", "L", "a", "b", "u_prime",
                                                "v_prime"}));
  EXPECT_EQ(t.text(0, 0), "white");
  EXPECT_NEAR(t.number(0, "X"), 95.047, 1e-3);  // D65 2° white [CIE015:2018]
  EXPECT_NEAR(t.number(0, "Y"), 100.0, 1e-9);
  EXPECT_NEAR(t.number(0, "Z"), 108.883, 1e-3);
  EXPECT_NEAR(t.number(0, "L"), 100.0, 1e-9);
  EXPECT_NEAR(t.number(1, "L"), 116.0 * std::cbrt(0.18) - 16.0, 1e-9);
  EXPECT_NEAR(t.number(1, "a"), 0.0, 1e-9);
  EXPECT_NEAR(t.number(0, "u_prime"), 0.19784, 1e-5);
  fs::remove_all(dir);
}

TEST(ColourCli, XyzBadInput) {
  const fs::path dir = photogonio::test::temp_dir("colour-xyz-bad");
  photogonio::test::write_text(dir / "pct.csv", "wavelength_nm,s\n400,50\n700,60\n");
  auto r = run_cli("colour xyz " + q(dir / "pct.csv") + " --out " + q(dir / "o.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("percent"), std::string::npos) << r.err;
  photogonio::test::write_text(dir / "order.csv", "wavelength_nm,s\n500,0.5\n400,0.5\n");
  r = run_cli("colour xyz " + q(dir / "order.csv") + " --out " + q(dir / "o.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("increase"), std::string::npos) << r.err;
  r = run_cli("colour xyz " + q(dir / "order.csv") + " --illuminant " + q(dir / "nope.csv") + " --out " +
              q(dir / "o.csv"));
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("colour xyz " + q(dir / "order.csv") + " --observer 1976 --out " + q(dir / "o.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "o.csv"));
  fs::remove_all(dir);
}

TEST(ColourCli, BuiltInCheckerWritesTheWholeEvaluation) {
  const fs::path dir = photogonio::test::temp_dir("colour-checker");
  const fs::path out = dir / "sub" / "checker";  // parent directories are created
  const auto r = run_cli("colour checker --out " + q(out) + " --force --no-plot --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto patches = photogonio::read_csv(out / "patches.csv");
  EXPECT_EQ(patches.row_count(), 24u);
  std::ifstream js(out / "summary.json");
  const auto j = nlohmann::json::parse(js);
  EXPECT_EQ(j["patches"], 24);
  EXPECT_GT(j["dE_ab"]["mean"].get<double>(), 0.1);
  EXPECT_LT(j["dE_ab"]["mean"].get<double>(), 10.0);
  EXPECT_TRUE(j.contains("provenance"));
  const auto h = photogonio::read_csv(out / "histogram.csv");
  int total = 0;
  for (std::size_t i = 0; i < h.row_count(); ++i) total += static_cast<int>(h.number(i, "count_dE_ab"));
  EXPECT_EQ(total, 24);
  // Without --force an existing directory is kept.
  EXPECT_EQ(run_cli("colour checker --out " + q(out) + " --quiet").exit_code, 2);
  fs::remove_all(dir);
}

TEST(ColourCli, SensitivityMatrixCheckerChain) {
  // Monochromator data of the generic camera → SSF.csv → M.json → checker from an RGB table.
  const fs::path dir = photogonio::test::temp_dir("colour-chain");
  std::ostringstream resp, bands;
  resp.precision(17);
  bands.precision(17);
  resp << "band,r,g,b\n";
  bands << "band,wavelength_nm,radiance\n";
  // Gaussian bands of 10 nm FWHM every 10 nm seen by a camera of flat sensitivities 0.5, 0.25,
  // 0.1: C_k = Q_k Σ L Δλ, so [PaperII, Eq 4] must return exactly those values.
  for (int p = 420; p <= 680; p += 10) {
    const double sigma = 10.0 / 2.3548200450309493;
    double sum = 0.0;
    for (int l = p - 30; l <= p + 30; ++l) {
      const double v = std::exp(-0.5 * std::pow((l - p) / sigma, 2));
      bands << "m" << p << "," << l << "," << v << "\n";
      sum += v;
    }
    resp << "m" << p << "," << 0.5 * sum << "," << 0.25 * sum << "," << 0.1 * sum << "\n";
  }
  photogonio::test::write_text(dir / "R.csv", resp.str());
  photogonio::test::write_text(dir / "B.csv", bands.str());
  auto r = run_cli("calibrate sensitivity --responses " + q(dir / "R.csv") + " --bands " + q(dir / "B.csv") +
                   " --method peak --quiet --out " + q(dir / "SSF.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ssf = photogonio::read_csv(dir / "SSF.csv");
  ASSERT_EQ(ssf.row_count(), 27u);
  // Flat sensitivities are recovered exactly by [PaperII, Eq 4].
  EXPECT_NEAR(ssf.number(5, "r"), 0.5, 1e-9);
  EXPECT_NEAR(ssf.number(5, "b"), 0.1, 1e-9);
  std::ifstream side(dir / "SSF.csv.json");
  const auto sj = nlohmann::json::parse(side);
  EXPECT_NEAR(sj["bands"][0]["fwhm_nm"].get<double>(), 10.0, 0.2);
  r = run_cli("calibrate sensitivity --responses " + q(dir / "R.csv") + " --bands " + q(dir / "B.csv") +
              " --quiet --out " + q(dir / "SSF_nnls.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = run_cli("calibrate matrix --sensitivities generic --observer 1931-2 --white D65 --quiet --out " +
              q(dir / "M.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream mj(dir / "M.json");
  const auto m = nlohmann::json::parse(mj);
  EXPECT_EQ(m["to_xyz"].size(), 3u);
  EXPECT_GT(m["residual"]["rms"].get<double>(), 0.0);

  // Camera values of a perfect white and three built-in patches (reference from their spectra).
  photogonio::test::write_text(dir / "rgb.csv",
        "patch,r,g,b\nperfect_white,1,1,1\nwhite_9.5,0.9,0.9,0.9\nneutral_5,0.19,0.19,0.19\ncyan,0.1,0.3,0."
        "5\n");
  r = run_cli("colour checker --rgb " + q(dir / "rgb.csv") + " --matrix " + q(dir / "M.json") +
              " --no-plot --json --out " + q(dir / "ck"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = nlohmann::json::parse(r.out);
  EXPECT_EQ(s["patches"], 3);
  EXPECT_EQ(s["camera_scaling"], "perfect_white");
  fs::remove_all(dir);
}

TEST(ColourCli, CalibrateBadInput) {
  const fs::path dir = photogonio::test::temp_dir("colour-cal-bad");
  photogonio::test::write_text(dir / "R.csv", "band,r\nb1,1\nb2,2\nb3,3\n");
  photogonio::test::write_text(dir / "B.csv", "band,wavelength_nm,radiance\nb1,500,1\nb1,501,2\nb1,502,1\nb2,510,1\nb2,511,-2\n");
  auto r = run_cli("calibrate sensitivity --responses " + q(dir / "R.csv") + " --bands " + q(dir / "B.csv") +
                   " --out " + q(dir / "S.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("B.csv:6"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "S.csv"));
  EXPECT_FALSE(fs::exists(dir / "S.csv.json"));
  photogonio::test::write_text(dir / "M.json", "{\"channels\": [\"r\", \"g\"], \"to_xyz\": [[1, 2], [3]]}");
  photogonio::test::write_text(dir / "rgb.csv", "patch,r,g\ncyan,1,2\n");
  r = run_cli("colour checker --rgb " + q(dir / "rgb.csv") + " --matrix " + q(dir / "M.json") + " --out " +
              q(dir / "ck"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("to_xyz"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "ck"));
  r = run_cli("calibrate matrix --sensitivities " + q(dir / "none.csv") + " --out " + q(dir / "M2.json"));
  EXPECT_EQ(r.exit_code, 2);
  fs::remove_all(dir);
}
