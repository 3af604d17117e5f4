// `photogonio export alta` and `export brdf-explorer` through the CLI: the files written, read
// back by the format's documented layout [ALTA], [BrdfExplorer]; bad input exits 2 and
// writes nothing.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace photogonio::test {
namespace {

namespace fs = std::filesystem;

// Two samples of a SampleTable (radiance factor β per channel).
constexpr const char* kTable =
    "light_id,theta_l_deg,column,theta_s_deg,theta_i_deg,phi_i_deg,theta_r_deg,phi_r_deg,inplane_i_deg,"
    "inplane_r_deg,lx,ly,lz,vx,vy,vz,beta_r,u_beta_r,beta_g,u_beta_g,beta_b,u_beta_b,flags\n"
    "L0,-30,10,0,30,180,30,0,-30,30,-0.5,0,0.8660254037844386,0.5,0,0.8660254037844386,0.9,0.01,0.6,0.01,0.3,"
    "0.01,\n"
    "L0,-30,11,5,20,180,40,0,-20,40,-0.3420201433256687,0,0.9396926207859084,0.6427876096865394,0,"
    "0.766044443118978,0.5,0.01,0.4,0.01,0.2,0.01,\n";

// Header entries ("#" + letter) up to "#ALTA END HEADER", then the numeric rows.
struct Alta {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};
Alta read_alta(const fs::path& p) {
  Alta a;
  std::istringstream in(read_text(p));
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header && line.rfind('#', 0) == 0) {
      if (line == "#ALTA END HEADER")
        header = false;
      else if (line.size() > 1 && std::isalpha(static_cast<unsigned char>(line[1])))
        a.header.push_back(line);
      continue;
    }
    header = false;
    std::istringstream ls(line);
    std::vector<double> row;
    for (double x; ls >> x;) row.push_back(x);
    if (!row.empty()) a.rows.push_back(row);
  }
  return a;
}

TEST(ExportFormatsCli, AltaOfASampleTableHasOneRowPerSampleInInverseSteradian) {
  const auto dir = temp_dir("export_alta_table");
  std::ofstream(dir / "s.csv") << kTable;
  const auto r =
      run_cli("export alta " + q(dir / "s.csv") + " --param-in cartesian --out " + q(dir / "s.alta"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = read_alta(dir / "s.alta");
  ASSERT_EQ(a.header.size(), 3u);
  EXPECT_EQ(a.header[0], "#DIM 6 3");
  EXPECT_EQ(a.header[1], "#PARAM_IN CARTESIAN");
  EXPECT_EQ(a.header[2], "#PARAM_OUT RGB_COLOR");
  ASSERT_EQ(a.rows.size(), 2u);
  const double beta[2][3] = {{0.9, 0.6, 0.3}, {0.5, 0.4, 0.2}};
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(a.rows[i].size(), 9u);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.rows[i][6 + c], beta[i][c] / std::numbers::pi, 1e-12);
  }
  EXPECT_NEAR(a.rows[1][0], -0.3420201433256687, 1e-15);
}

TEST(ExportFormatsCli, AltaOfAModelOnTheGridAsked) {
  const auto dir = temp_dir("export_alta_model");
  std::ofstream(dir / "lambert.json") << R"({"model":"lambert","channels":["Y"],"params":{"kd":[0.5]}})";
  const auto r =
      run_cli("export alta " + q(dir / "lambert.json") + " --grid 3,2,4 --out " + q(dir / "l.alta"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = read_alta(dir / "l.alta");
  EXPECT_EQ(a.header[0], "#DIM 3 1");
  EXPECT_EQ(a.header[1], "#PARAM_IN RUSIN_TH_TD_PD");
  EXPECT_EQ(a.header[2], "#PARAM_OUT INV_STERADIAN");
  ASSERT_FALSE(a.rows.empty());
  EXPECT_LE(a.rows.size(), 3u * 2u * 4u);
  for (const auto& row : a.rows)
    EXPECT_NEAR(row[3], 0.5 / std::numbers::pi, 1e-12);  // kd/π [Sole2019, Eq 2.10]
}

TEST(ExportFormatsCli, BrdfExplorerFileOfAModel) {
  const auto dir = temp_dir("export_brdf_explorer");
  std::ofstream(dir / "bp.json")
      << R"({"model":"blinn-phong","channels":["r","g","b"],"params":{"kd":[0.2,0.3,0.4],"ks":[0.1,0.2,0.3],"n":60}})";
  const auto r = run_cli("export brdf-explorer " + q(dir / "bp.json") + " --out " + q(dir / "bp.brdf"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string t = read_text(dir / "bp.brdf");
  EXPECT_EQ(t.rfind("analytic\n", 0), 0u);
  EXPECT_NE(t.find("::begin parameters\nfloat kd_r 0.0 1.0 0.2\n"), std::string::npos);
  EXPECT_NE(t.find("float n 1.0 10000.0 60.0\n::end parameters\n"), std::string::npos);
  EXPECT_NE(t.find("::begin shader"), std::string::npos);
  EXPECT_NE(t.find("vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)"), std::string::npos);
  EXPECT_NE(t.find("::end shader"), std::string::npos);
}

TEST(ExportFormatsCli, BadInputExitsTwoAndWritesNothing) {
  const auto dir = temp_dir("export_formats_bad");
  std::ofstream(dir / "s.csv") << kTable;
  std::ofstream(dir / "film.json") << R"({"model":"thin-film","channels":["r","g","b"],"params":{}})";
  std::ofstream(dir / "l.json") << R"({"model":"lambert","channels":["Y"],"params":{"kd":[0.5]}})";
  const std::vector<std::pair<std::string, fs::path>> cases{
      {"export alta " + q(dir / "s.csv") + " --param-in polar --out " + q(dir / "a.alta"), dir / "a.alta"},
      {"export alta " + q(dir / "l.json") + " --grid 3,0,4 --out " + q(dir / "b.alta"), dir / "b.alta"},
      {"export alta " + q(dir / "l.json") + " --grid 3,4 --out " + q(dir / "c.alta"), dir / "c.alta"},
      {"export brdf-explorer " + q(dir / "l.json") + " --out " + q(dir / "l.txt"), dir / "l.txt"},
      {"export brdf-explorer " + q(dir / "film.json") + " --out " + q(dir / "f.brdf"), dir / "f.brdf"}};
  for (const auto& [args, out] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  EXPECT_NE(run_cli("export brdf-explorer " + q(dir / "film.json") + " --out " + q(dir / "f.brdf"))
                .err.find("no closed-form formula"),
            std::string::npos);
}

}  // namespace
}  // namespace photogonio::test
