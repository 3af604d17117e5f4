// End-to-end tests of `photogonio geometry`, `uncertainty`, `calibrate ruler` and
// `calibrate projector`.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "photogonio/core/csv.h"
#include "photogonio/core/provenance.h"
#include "support/test_support.h"

namespace photogonio {
namespace {

namespace fs = std::filesystem;

// A small camera so the tests stay fast: 800 × 60 pixels, focal 2000 px.
std::string small_setup(double distance_mm = 630.0, const std::string& extra_camera = "") {
  return "[cylinder]\nradius_mm = 56.0\n[camera]\ndistance_mm = " + std::to_string(distance_mm) +
         "\nfocal_px = 2000.0\nwidth_px = 800\nheight_px = 60\n" + extra_camera +
         "\n[[light]]\nid = \"L29\"\ntheta_deg = 29.0\ndistance_mm = 1922.0\n"
         "[[light]]\nid = \"L47\"\ntheta_deg = 47.0\ndistance_mm = 1922.0\n";
}

const std::string kGeometryHeader =
    "light_id,column,row,theta_s_deg,theta_i_deg,phi_i_deg,theta_r_deg,phi_r_deg,inplane_i_deg,inplane_r_deg,"
    "lx,ly,"
    "lz,vx,vy,vz,dist_light_mm,dist_camera_mm,irradiance_rel,usable";

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ",") + e;
  return s;
}

TEST(GeometryCli, WritesEveryColumnOfTheCentralRowAndTheClosedFormsAgree) {
  const fs::path dir = test::temp_dir("geometry-cli");
  photogonio::test::write_text(dir / "setup.toml", small_setup());
  const auto r = test::run_cli("geometry '" + (dir / "setup.toml").string() + "' --out '" +
                               (dir / "a.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = read_csv(dir / "a.csv");
  EXPECT_EQ(joined(t.header), kGeometryHeader);
  // The cylinder spans 2 f tan(asin(R/d_C)) ≈ 357 columns; two lights.
  EXPECT_GT(t.row_count(), 2u * 350);
  EXPECT_LT(t.row_count(), 2u * 362);
  const auto col = t.numbers("column");
  const auto ts = t.numbers("theta_s_deg");
  const auto tr = t.numbers("theta_r_deg");
  const auto dc = t.numbers("dist_camera_mm");
  const auto row = t.numbers("row");
  bool centre = false;
  for (std::size_t i = 0; i < t.row_count(); ++i) {
    EXPECT_EQ(row[i], 29.5);
    if (col[i] == 400) {  // 0.5 px right of the principal point (399.5)
      centre = true;
      EXPECT_NEAR(ts[i], 0.5 / 2000 * (630.0 / 56.0 - 1) * 180 / std::numbers::pi, 1e-3);
      EXPECT_LT(tr[i], 0.2);
      EXPECT_NEAR(dc[i], 574.0, 0.01);
    }
  }
  EXPECT_TRUE(centre);
  EXPECT_NE(t.comment_value("provenance").find("\"command\""), std::string::npos);

  const auto c = test::run_cli("geometry '" + (dir / "setup.toml").string() + "' --closed-form --out '" +
                               (dir / "c.csv").string() + "'");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const CsvTable k = read_csv(dir / "c.csv");
  EXPECT_EQ(joined(k.header), kGeometryHeader);
  ASSERT_EQ(k.row_count(), t.row_count());
  for (const char* name : {"theta_s_deg", "inplane_i_deg", "inplane_r_deg", "theta_i_deg", "dist_light_mm"}) {
    const auto a = t.numbers(name), b = k.numbers(name);
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-7) << name << " line " << i;
  }
  fs::remove_all(dir);
}

TEST(GeometryCli, RowsAndStride) {
  const fs::path dir = test::temp_dir("geometry-rows");
  photogonio::test::write_text(dir / "setup.toml", small_setup());
  const auto r = test::run_cli("geometry '" + (dir / "setup.toml").string() +
                               "' --rows 10:20 --stride 4 --out '" + (dir / "a.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = read_csv(dir / "a.csv");
  std::set<double> rows, cols;
  for (double v : t.numbers("row")) rows.insert(v);
  for (double v : t.numbers("column")) cols.insert(v);
  EXPECT_EQ(rows, (std::set<double>{10, 14, 18}));
  for (double c : cols) EXPECT_EQ(std::fmod(c, 4.0), 0.0);
  // Rows above the centre see points above the camera's height: v (to the camera) points down.
  const auto vy = t.numbers("vy");
  const auto row = t.numbers("row");
  for (std::size_t i = 0; i < vy.size(); ++i) EXPECT_LT(vy[i], 0.0) << row[i];
  fs::remove_all(dir);
}

TEST(GeometryCli, BadInputFailsCleanlyAndNothingIsOverwritten) {
  const fs::path dir = test::temp_dir("geometry-bad");
  photogonio::test::write_text(dir / "bad.toml", small_setup(40.0));
  auto r = test::run_cli("geometry '" + (dir / "bad.toml").string() + "' --out '" + (dir / "a.csv").string() +
                         "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("field 'camera.distance_mm'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "a.csv"));
  r = test::run_cli("geometry '" + (dir / "missing.toml").string() + "' --out '" + (dir / "a.csv").string() +
                    "'");
  EXPECT_EQ(r.exit_code, 2);
  photogonio::test::write_text(dir / "setup.toml", small_setup());
  photogonio::test::write_text(dir / "a.csv", "keep me\n");
  r = test::run_cli("geometry '" + (dir / "setup.toml").string() + "' --out '" + (dir / "a.csv").string() +
                    "'");
  EXPECT_EQ(r.exit_code, 2);
  std::ifstream in(dir / "a.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "keep me");
  r = test::run_cli("geometry '" + (dir / "setup.toml").string() + "' --row 900 --out '" +
                    (dir / "b.csv").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "b.csv"));
  fs::remove_all(dir);
}

TEST(UncertaintyCli, GumAndMonteCarloWithTable31Inputs) {
  const fs::path dir = test::temp_dir("uncertainty-cli");
  photogonio::test::write_text(dir / "setup.toml", small_setup());
  photogonio::test::write_text(dir / "sigmas.toml",
        "# thesis Table 3.1\n[cylinder]\nradius_mm = 5.0\n[camera]\ndistance_mm = 10.0\npixel_px = 5.0\n"
        "[[light]]\nid = \"*\"\ntheta_deg = 4.0\ndistance_mm = 20.0\n");
  const std::string base = "uncertainty '" + (dir / "setup.toml").string() + "' --sigmas '" +
                           (dir / "sigmas.toml").string() + "' --stride 20 ";
  auto r = test::run_cli(base + "--method gum --out '" + (dir / "gum.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("worst-case linear sum"), std::string::npos);
  const CsvTable g = read_csv(dir / "gum.csv");
  EXPECT_EQ(joined(g.header),
            "light_id,column,theta_s_deg,u_theta_s_deg,inplane_i_deg,u_inplane_i_deg,inplane_r_deg,u_inplane_"
            "r_deg");
  r = test::run_cli(base + "--method mc --draws 400 --seed 9 --out '" + (dir / "mc.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable m = read_csv(dir / "mc.csv");
  EXPECT_EQ(
      joined(m.header),
      "light_id,column,theta_s_deg,u_theta_s_deg,inplane_i_deg,u_inplane_i_deg,inplane_r_deg,u_inplane_r_deg,"
      "lo95_theta_s_deg,hi95_theta_s_deg,lo95_inplane_i_deg,hi95_inplane_i_deg,lo95_inplane_r_deg,"
      "hi95_inplane_r_deg");
  EXPECT_NE(m.comment_value("provenance").find("\"seed\":9"), std::string::npos);
  // Near the centre the model is close to linear: MC sd within 20 % of GUM (400 draws).
  const auto gc = g.numbers("column"), gu = g.numbers("u_theta_s_deg");
  const auto mcol = m.numbers("column"), mu = m.numbers("u_theta_s_deg");
  const auto lo = m.numbers("lo95_theta_s_deg"), hi = m.numbers("hi95_theta_s_deg"),
             mv = m.numbers("theta_s_deg");
  int compared = 0;
  for (std::size_t i = 0; i < gc.size(); ++i)
    for (std::size_t j = 0; j < mcol.size(); ++j)
      if (gc[i] == mcol[j] && g.text(i, 0) == m.text(j, 0) && std::abs(gc[i] - 400) < 60) {
        EXPECT_NEAR(mu[j] / gu[i], 1.0, 0.2) << gc[i];
        EXPECT_LT(lo[j], mv[j]);
        EXPECT_GT(hi[j], mv[j]);
        ++compared;
      }
  EXPECT_GE(compared, 4);
  // Same seed, same numbers.
  r = test::run_cli(base + "--method mc --draws 400 --seed 9 --out '" + (dir / "mc2.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(read_csv(dir / "mc2.csv").rows, m.rows);
  r = test::run_cli(base + "--method bayes --out '" + (dir / "x.csv").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  fs::remove_all(dir);
}

TEST(CalibrateCli, ProjectorVirtualOrigin) {
  // Half-angle 5° from 150 mm behind the lens: widths at 800 and 1900 mm.
  const double t = std::tan(5.0 * std::numbers::pi / 180.0);
  const auto w = [&](double d) { return std::to_string(2 * t * (d + 150.0)); };
  const auto r =
      test::run_cli("calibrate projector --near 800," + w(800) + " --far 1900," + w(1900) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["virtual_origin_mm"].get<double>(), -150.0, 1e-3);
  EXPECT_NEAR(j["full_beam_angle_deg"].get<double>(), 10.0, 1e-4);
  EXPECT_EQ(test::run_cli("calibrate projector --near 800,100 --far 700,120").exit_code, 2);
  EXPECT_EQ(test::run_cli("calibrate projector --near 800 --far 900,120").exit_code, 2);
}

// A 16-bit PGM of the ruler seen by a pinhole camera with the closed forms (an independent
// renderer): ticks 0.5 mm wide every 10°, 4× supersampled along the row.
void write_ruler_pgm(const fs::path& p, double distance_mm) {
  const int w = 800, h = 60;
  const double f = 2000.0, cx = 399.5, R = 56.0;
  std::string data;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      double acc = 0;
      for (int s = 0; s < 4; ++s) {
        const double a = std::atan((c - 0.375 + 0.25 * s - cx) / f);
        const double q = distance_mm / R * std::sin(a);
        double v = 0.02;
        if (std::abs(q) <= 1) {
          const double ts = (std::asin(q) - a) * 180 / std::numbers::pi;
          const double nearest = std::round(ts / 10.0) * 10.0;
          v = std::abs(ts - nearest) * std::numbers::pi / 180 * R <= 0.25 ? 0.05 : 0.85;
        }
        acc += v / 4;
      }
      const auto q = static_cast<std::uint16_t>(std::lround(acc * 60000));
      data.push_back(static_cast<char>(q >> 8));
      data.push_back(static_cast<char>(q & 0xff));
    }
  std::ofstream o(p, std::ios::binary);
  o << "P5\n" << w << " " << h << "\n65535\n" << data;
}

TEST(CalibrateCli, RulerBeforeAndAfterRefinement) {
  const fs::path dir = test::temp_dir("ruler-cli");
  write_ruler_pgm(dir / "ruler.pgm", 650.0);  // the camera really is 20 mm farther away
  photogonio::test::write_text(dir / "setup.toml", small_setup(630.0));
  std::string ticks = "# printed ticks\ntheta_s_deg\n";
  for (int t = -80; t <= 80; t += 10) ticks += std::to_string(t) + "\n";
  photogonio::test::write_text(dir / "ticks.csv", ticks);
  const std::string base = "calibrate ruler '" + (dir / "ruler.pgm").string() + "' --setup '" +
                           (dir / "setup.toml").string() + "' --ticks '" + (dir / "ticks.csv").string() +
                           "' --band 20:40 ";
  auto r = test::run_cli(base + "--refine --out '" + (dir / "cal.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = read_json_file(dir / "cal.json");
  EXPECT_GT(j["before"]["rms_deg"].get<double>(), 0.5) << r.out;
  EXPECT_LE(j["refinement"]["after"]["rms_deg"].get<double>(), 0.2) << r.out;
  // A distance error is symmetric about the centre: the mean ([Sole2019]'s offset) is ~0 and
  // removing it leaves the RMS as it was; only the refinement helps. (d_C and f trade off, so
  // the refined values are not checked, only the angles.)
  EXPECT_LE(j["offset_calibration"]["after"]["rms_deg"].get<double>(),
            j["before"]["rms_deg"].get<double>() + 1e-9);
  ASSERT_TRUE(fs::exists(dir / "cal_setup.toml"));
  r = test::run_cli("geometry '" + (dir / "cal_setup.toml").string() + "' --out '" +
                    (dir / "g.csv").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Without --refine: the comparison and the offset only.
  r = test::run_cli(base + "--out '" + (dir / "cal2.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(read_json_file(dir / "cal2.json").contains("refinement"));
  // A band outside the image, a missing image.
  EXPECT_EQ(test::run_cli("calibrate ruler '" + (dir / "ruler.pgm").string() + "' --setup '" +
                          (dir / "setup.toml").string() + "' --ticks '" + (dir / "ticks.csv").string() +
                          "' --band 50:70 --out '" + (dir / "x.json").string() + "'")
                .exit_code,
            2);
  EXPECT_EQ(test::run_cli("calibrate ruler '" + (dir / "none.png").string() + "' --setup '" +
                          (dir / "setup.toml").string() + "' --ticks '" + (dir / "ticks.csv").string() +
                          "' --band 20:40 --out '" + (dir / "x.json").string() + "'")
                .exit_code,
            2);
  EXPECT_FALSE(fs::exists(dir / "x.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace photogonio
