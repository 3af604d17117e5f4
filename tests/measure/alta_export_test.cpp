// ALTA export read back by a reader written from ALTA's data-format documentation [ALTA]:
// "#" + letter lines are key/value header entries, "# " lines comments, "#ALTA END HEADER" (or
// the first non-comment line) ends the header, then rows of DIM[0] inputs and DIM[1] outputs.
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "photogonio/brdf/registry.h"
#include "photogonio/core/error.h"
#include "photogonio/measure/alta_export.h"

namespace {

using namespace photogonio;
constexpr double kPi = std::numbers::pi;

struct AltaFile {
  std::map<std::string, std::string> header;
  int n_in = 0, n_out = 0;
  std::vector<std::vector<double>> rows;
};

AltaFile read_alta(const std::string& text) {
  AltaFile f;
  std::istringstream in(text);
  std::string line;
  bool in_header = true;
  while (std::getline(in, line)) {
    if (in_header && !line.empty() && line[0] == '#') {
      if (line.size() > 1 && std::isalpha(static_cast<unsigned char>(line[1]))) {
        std::istringstream ls(line.substr(1));
        std::string key, rest;
        ls >> key;
        std::getline(ls >> std::ws, rest);
        if (key == "ALTA" && rest == "END HEADER") {
          in_header = false;
          continue;
        }
        f.header[key] = rest;
      }
      continue;
    }
    in_header = false;
    if (line.empty()) continue;
    std::istringstream ls(line);
    std::vector<double> row;
    double x;
    while (ls >> x) row.push_back(x);
    f.rows.push_back(row);
  }
  std::istringstream dim(f.header.at("DIM"));
  dim >> f.n_in >> f.n_out;
  return f;
}

// (l, v) from Rusinkiewicz's half/difference angles with φ_h = 0 [Rusinkiewicz1998, §3]:
// h = (sin θh, 0, cos θh); d = (sin θd cos φd, sin θd sin φd, cos θd) in the frame whose
// pole is h (rotation by θh about y); l = R_y(θh) d, v = 2(l·h)h − l.
void from_rusin(double th, double td, double pd, Eigen::Vector3d& l, Eigen::Vector3d& v) {
  const Eigen::Vector3d d(std::sin(td) * std::cos(pd), std::sin(td) * std::sin(pd), std::cos(td));
  l = Eigen::Vector3d(std::cos(th) * d.x() + std::sin(th) * d.z(), d.y(),
                      -std::sin(th) * d.x() + std::cos(th) * d.z());
  const Eigen::Vector3d h(std::sin(th), 0.0, std::cos(th));
  v = 2.0 * l.dot(h) * h - l;
}

void expect_close(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, 1e-6 * std::abs(want) + 1e-12) << what;
}

std::unique_ptr<brdf::Model> ggx_model() {
  return brdf::make_model(nlohmann::json::parse(
      R"({"model":"ggx","channels":["r","g","b"],"params":{"kd":[0.2,0.3,0.4],"f0":[0.04,0.05,0.06],"alpha":0.25}})"));
}

TEST(AltaExport, ModelRusinRowsHoldTheModelOnTheStatedGrid) {
  const auto model = ggx_model();
  const measure::AltaGrid grid{6, 5, 8};
  const auto f =
      read_alta(measure::alta_from_model(*model, measure::AltaParamIn::rusin_th_td_pd, grid, "ggx"));
  EXPECT_EQ(f.header.at("PARAM_IN"), "RUSIN_TH_TD_PD");
  EXPECT_EQ(f.header.at("PARAM_OUT"), "RGB_COLOR");
  ASSERT_EQ(f.n_in, 3);
  ASSERT_EQ(f.n_out, 3);
  // Every grid cell centre with both directions above the surface, counted independently.
  std::size_t expected = 0;
  for (int i = 0; i < grid.theta_h; ++i)
    for (int j = 0; j < grid.theta_d; ++j)
      for (int k = 0; k < grid.phi_d; ++k) {
        Eigen::Vector3d l, v;
        from_rusin((i + 0.5) / grid.theta_h * kPi / 2, (j + 0.5) / grid.theta_d * kPi / 2,
                   (k + 0.5) / grid.phi_d * kPi, l, v);
        if (l.z() > 0 && v.z() > 0) ++expected;
      }
  ASSERT_EQ(f.rows.size(), expected);
  for (const auto& r : f.rows) {
    ASSERT_EQ(r.size(), 6u);
    const double ci = r[0] / (kPi / 2) * grid.theta_h - 0.5;  // a cell centre: a whole number
    EXPECT_NEAR(ci, std::round(ci), 1e-9);
    Eigen::Vector3d l, v;
    from_rusin(r[0], r[1], r[2], l, v);
    const auto want = model->eval_one(l, v);
    for (int c = 0; c < 3; ++c) expect_close(r[3 + c], want[c], "channel " + std::to_string(c));
  }
}

TEST(AltaExport, ModelCartesianRowsAreUnitPairsWithTheirValues) {
  const auto model = brdf::make_model(nlohmann::json::parse(
      R"({"model":"ward","channels":["Y"],"params":{"kd":[0.3],"ks":[0.1],"alpha_x":0.1,"alpha_y":0.3}})"));
  const auto f =
      read_alta(measure::alta_from_model(*model, measure::AltaParamIn::cartesian, {4, 4, 8}, "ward"));
  EXPECT_EQ(f.header.at("PARAM_IN"), "CARTESIAN");
  EXPECT_EQ(f.header.at("PARAM_OUT"), "INV_STERADIAN");
  ASSERT_EQ(f.n_in, 6);
  ASSERT_EQ(f.n_out, 1);
  ASSERT_FALSE(f.rows.empty());
  for (const auto& r : f.rows) {
    ASSERT_EQ(r.size(), 7u);
    const Eigen::Vector3d l(r[0], r[1], r[2]), v(r[3], r[4], r[5]);
    EXPECT_NEAR(l.norm(), 1.0, 1e-12);
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_GT(l.z(), 0.0);
    EXPECT_GT(v.z(), 0.0);
    expect_close(r[6], model->eval_one(l, v)[0], "f_r");
  }
}

measure::SampleTable small_table(const std::string& quantity) {
  measure::SampleTable t;
  t.channels = {"r", "g", "b"};
  t.quantity = quantity;
  const double angles[][4] = {{30, 0, 30, 180}, {45, 10, 20, 150}, {60, -20, 70, 200}};
  for (int i = 0; i < 3; ++i) {
    measure::Sample s;
    s.light_id = "L" + std::to_string(i);
    auto dir = [](double th, double ph) {
      th *= kPi / 180, ph *= kPi / 180;
      return Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    };
    const Eigen::Vector3d l = dir(angles[i][0], angles[i][1]), v = dir(angles[i][2], angles[i][3]);
    s.lx = l.x(), s.ly = l.y(), s.lz = l.z(), s.vx = v.x(), s.vy = v.y(), s.vz = v.z();
    s.theta_i_deg = angles[i][0], s.phi_i_deg = angles[i][1], s.theta_r_deg = angles[i][2],
    s.phi_r_deg = angles[i][3];
    s.beta = {0.1 * (i + 1), 0.2 * (i + 1), 0.05 * (i + 1)};
    s.u_beta = {0.01, 0.01, 0.01};
    t.append(s);
  }
  return t;
}

TEST(AltaExport, TableRowsCarryEachSampleAsFrInverseSteradian) {
  for (const std::string quantity : {"radiance_factor", "brdf"}) {
    const auto t = small_table(quantity);
    const double to_fr = quantity == "brdf" ? 1.0 : 1.0 / kPi;  // f_r = β/π [PaperVI, Eq 3]
    for (const auto p : {measure::AltaParamIn::rusin_th_td_pd, measure::AltaParamIn::cartesian}) {
      const auto f = read_alta(measure::alta_from_table(t, p, "t.csv"));
      ASSERT_EQ(f.rows.size(), t.size());
      for (std::size_t i = 0; i < t.size(); ++i) {
        const auto& r = f.rows[i];
        const Eigen::Vector3d l0(t.lx[i], t.ly[i], t.lz[i]), v0(t.vx[i], t.vy[i], t.vz[i]);
        Eigen::Vector3d l, v;
        if (p == measure::AltaParamIn::cartesian) {
          l = {r[0], r[1], r[2]}, v = {r[3], r[4], r[5]};
          EXPECT_NEAR((l - l0).norm(), 0.0, 1e-12);
          EXPECT_NEAR((v - v0).norm(), 0.0, 1e-12);
        } else {
          // φ_h is not carried: the pair comes back turned about the normal; the angles to the
          // normal and between l and v are kept.
          from_rusin(r[0], r[1], r[2], l, v);
          EXPECT_NEAR(l.z(), l0.z(), 1e-9);
          EXPECT_NEAR(v.z(), v0.z(), 1e-9);
          EXPECT_NEAR(l.dot(v), l0.dot(v0), 1e-9);
        }
        for (std::size_t c = 0; c < 3; ++c) expect_close(r[r.size() - 3 + c], t.beta(i, c) * to_fr, "beta");
      }
    }
  }
}

TEST(AltaExport, RefusesChannelCountsWithoutAnAltaOutput) {
  const auto two = brdf::make_model(
      nlohmann::json::parse(R"({"model":"lambert","channels":["a","b"],"params":{"kd":[0.3,0.4]}})"));
  EXPECT_THROW(measure::alta_from_model(*two, measure::AltaParamIn::cartesian, {2, 2, 2}, "two"), InputError);
  EXPECT_THROW(measure::alta_from_model(*ggx_model(), measure::AltaParamIn::cartesian, {0, 2, 2}, "g"),
               InputError);
}

}  // namespace
