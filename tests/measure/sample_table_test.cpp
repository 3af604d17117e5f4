#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>

#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/measure/content_hash.h"
#include "photogonio/measure/sample_table.h"
#include "support/test_support.h"

namespace photogonio::measure {
namespace {

// A sample in the plane of incidence: l at θ_i, v at θ_r (signed in-plane angles, degrees).
Sample in_plane_sample(const std::string& id, double inplane_i_deg, double inplane_r_deg) {
  Sample s;
  const double ti = deg_to_rad(inplane_i_deg), tr = deg_to_rad(inplane_r_deg);
  s.light_id = id;
  s.lx = std::sin(ti);
  s.lz = std::cos(ti);
  s.vx = std::sin(tr);
  s.vz = std::cos(tr);
  s.theta_i_deg = std::abs(inplane_i_deg);
  s.theta_r_deg = std::abs(inplane_r_deg);
  s.phi_i_deg = inplane_i_deg < 0.0 ? 180.0 : 0.0;
  s.phi_r_deg = inplane_r_deg < 0.0 ? 180.0 : 0.0;
  s.inplane_i_deg = inplane_i_deg;
  s.inplane_r_deg = inplane_r_deg;
  return s;
}

SampleTable two_sample_table() {
  SampleTable t;
  t.channels = {"r", "g", "b"};
  for (std::size_t i = 0; i < 2; ++i) {
    Sample s = in_plane_sample(i == 0 ? "L0" : "L-20", 10.0 + 20.0 * static_cast<double>(i), -35.0);
    s.theta_l_deg = i == 0 ? 0.0 : -20.0;
    s.column = 100 + static_cast<int>(i);
    s.beta = {0.9, 0.5 + 0.1 * static_cast<double>(i), 1.0 / 3.0};
    s.u_beta = {0.01, 0.02, 0.03};
    s.flags = i == 1 ? kFlagSaturated | kFlagOutsideUsable : 0u;
    t.append(s);
  }
  t.metadata["setup"] = {{"radius_mm", 56.0}};
  return t;
}

// Every column away from its default, with values that need all 17 significant digits.
SampleTable every_column_table(const std::string& quantity) {
  SampleTable t;
  t.channels = {"X", "Y", "Z", "nm550"};
  t.quantity = quantity;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), positive(0.0, 1.0);
  const auto direction = [&] {
    const double x = unit(rng), y = unit(rng), z = 0.2 + positive(rng);
    const double n = std::sqrt(x * x + y * y + z * z);
    return std::array<double, 3>{x / n, y / n, z / n};
  };
  for (int i = 0; i < 5; ++i) {
    Sample s;
    s.light_id = "L" + std::to_string(-10 * i);
    s.theta_l_deg = -10.0 * i - positive(rng) / 3.0;
    s.column = 1000 * i - 7;
    s.theta_s_deg = 180.0 * unit(rng);
    const auto l = direction(), v = direction();
    s.lx = l[0], s.ly = l[1], s.lz = l[2];
    s.vx = v[0], s.vy = v[1], s.vz = v[2];
    s.theta_i_deg = rad_to_deg(std::acos(s.lz));
    s.phi_i_deg = rad_to_deg(std::atan2(s.ly, s.lx));
    s.theta_r_deg = rad_to_deg(std::acos(s.vz));
    s.phi_r_deg = rad_to_deg(std::atan2(s.vy, s.vx));
    s.inplane_i_deg = rad_to_deg(std::atan2(s.lx, s.lz));
    s.inplane_r_deg = rad_to_deg(std::atan2(s.vx, s.vz));
    for (int c = 0; c < 4; ++c) {
      s.beta.push_back(c == 3 && i == 0 ? -1e-300 : positive(rng) * std::pow(10.0, c - 2));
      s.u_beta.push_back(c == 3 && i == 1 ? std::numeric_limits<double>::denorm_min() : positive(rng) / 7.0);
    }
    s.flags = static_cast<std::uint32_t>(i) * 5u % 32u;  // 0, saturated|outside_usable, ...
    s.u_inplane_i_deg = positive(rng) / 11.0;
    s.u_inplane_r_deg = positive(rng) / 13.0;
    s.u_theta_s_deg = i == 2 ? 0.0 : positive(rng) / 17.0;
    s.image_row = i == 3 ? -1 : 1999 + i;
    t.append(s);
  }
  t.metadata["setup"] = {{"radius_mm", 56.0}};
  return t;
}

// Every field of two samples equal bit for bit (doubles compared with ==, which for finite
// values is bit identity up to the sign of zero, checked separately).
void expect_same_sample(const Sample& a, const Sample& b, std::size_t row) {
#define PHOTOGONIO_EXPECT_FIELD(type, member, csv_name, unit, rule, required, fallback) \
  EXPECT_EQ(a.member, b.member) << "row " << row << " column " << csv_name;
  PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_EXPECT_FIELD)
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_EXPECT_FIELD)
#undef PHOTOGONIO_EXPECT_FIELD
  ASSERT_EQ(a.beta.size(), b.beta.size());
  ASSERT_EQ(a.u_beta.size(), b.u_beta.size());
  for (std::size_t c = 0; c < a.beta.size(); ++c) {
    EXPECT_EQ(a.beta[c], b.beta[c]) << "row " << row << " beta " << c;
    EXPECT_EQ(std::signbit(a.beta[c]), std::signbit(b.beta[c])) << "row " << row << " beta " << c;
    EXPECT_EQ(a.u_beta[c], b.u_beta[c]) << "row " << row << " u_beta " << c;
  }
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// Replaces field `field` of data row `row` (0-based, after the comment and the header).
void edit_field(const std::filesystem::path& csv, std::size_t row, std::size_t field,
                const std::string& value) {
  std::istringstream in(test::read_text(csv));
  std::string line, out;
  std::size_t data_row = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') {
      if (header_seen && data_row++ == row) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
        f.at(field) = value;
        line.clear();
        for (std::size_t k = 0; k < f.size(); ++k) line += (k ? "," : "") + f[k];
      }
      header_seen = true;
    }
    out += line + "\n";
  }
  std::ofstream(csv, std::ios::binary) << out;
}

TEST(SampleTable, EveryColumnRoundTripsBitForBit) {
  for (const std::string quantity : {"radiance_factor", "brdf"}) {
    const auto dir = test::temp_dir("sampletable-every-" + quantity);
    const SampleTable t = every_column_table(quantity);
    write_sample_table(t, dir / "s.csv");
    const SampleTable r = read_sample_table(dir / "s.csv");
    ASSERT_EQ(r.size(), t.size());
    EXPECT_EQ(r.channels, t.channels);
    EXPECT_EQ(r.quantity, quantity);
    EXPECT_EQ(r.metadata["setup"]["radius_mm"], 56.0);
    for (std::size_t i = 0; i < t.size(); ++i) expect_same_sample(r.row(i), t.row(i), i);
    // Written again, the files are the same bytes.
    write_sample_table(r, dir / "again.csv");
    const std::string first = test::read_text(dir / "s.csv"), second = test::read_text(dir / "again.csv");
    EXPECT_EQ(first.substr(first.find('\n')),
              second.substr(second.find('\n')));  // the comment names the file
    EXPECT_EQ(test::read_text(dir / "s.csv.json"), test::read_text(dir / "again.csv.json"));
  }
}

TEST(SampleTable, CsvAndSidecarRoundTripExactly) {
  const auto dir = test::temp_dir("sampletable");
  const auto t = two_sample_table();
  write_sample_table(t, dir / "s.csv");
  ASSERT_TRUE(std::filesystem::exists(dir / "s.csv.json"));
  const auto r = read_sample_table(dir / "s.csv");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.channels, t.channels);
  EXPECT_EQ(r.light_id[1], "L-20");
  EXPECT_EQ(r.column[1], 101);
  EXPECT_EQ(r.lx[1], t.lx[1]);
  EXPECT_EQ(r.beta(0, 2), 1.0 / 3.0);
  EXPECT_EQ(r.flags[1], t.flags[1]);
  EXPECT_EQ(r.flags[0], 0u);
  EXPECT_EQ(r.image_row[0], -1);
  EXPECT_EQ(r.metadata["setup"]["radius_mm"], 56.0);
  const auto meta = test::read_json(dir / "s.csv.json");
  EXPECT_EQ(meta["units"]["angles"], "deg");
  EXPECT_EQ(meta["units"]["values"], "1 (radiance factor)");
  // f_r = β/π [PaperVI, Eq 3].
  EXPECT_DOUBLE_EQ(r.brdf(0, 0), 0.9 / kPi);
}

TEST(SampleTable, ContentHashFollowsTheRowsNotTheMetadata) {
  const auto dir = test::temp_dir("sampletable-hash");
  const auto t = two_sample_table();
  const std::string h = content_hash(t);
  EXPECT_EQ(h.rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(h.size(), 8u + 16u);
  // The empty table: FNV-1a 64 of "radiance_factor" then the separator byte 0x1f, computed here.
  {
    std::uint64_t x = 14695981039346656037ull;
    for (const char c : std::string("radiance_factor") + '\x1f') {
      x ^= static_cast<unsigned char>(c);
      x *= 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(x));
    EXPECT_EQ(content_hash(SampleTable{}), std::string("fnv1a64:") + hex);
  }
  write_sample_table(t, dir / "s.csv");
  EXPECT_EQ(content_hash(read_sample_table(dir / "s.csv")), h);  // read back: the same content
  SampleTable other = t;
  other.metadata["note"] = "metadata is not content";
  EXPECT_EQ(content_hash(other), h);
  Sample s = t.row(1);
  s.beta[1] = std::nextafter(s.beta[1], 1.0);  // one value, one ulp
  SampleTable changed = t.select({0});
  changed.append(s);
  EXPECT_NE(content_hash(changed), h);
  EXPECT_NE(content_hash(t.select({0})), h);
}

TEST(SampleTable, ATableCutShortIsRefused) {
  const auto dir = test::temp_dir("sampletable-cut");
  write_sample_table(two_sample_table(), dir / "s.csv");
  const std::string text = test::read_text(dir / "s.csv");
  // Cut inside the last number: the last line has no line end.
  std::ofstream(dir / "s.csv", std::ios::binary | std::ios::trunc) << text.substr(0, text.size() - 3);
  try {
    (void)read_sample_table(dir / "s.csv");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut short"), std::string::npos) << e.what();
  }
  // Cut at a line end: the sidecar's row count says so.
  std::ofstream(dir / "s.csv", std::ios::binary | std::ios::trunc)
      << text.substr(0, text.rfind('\n', text.size() - 2) + 1);
  try {
    (void)read_sample_table(dir / "s.csv");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has 1 rows but its sidecar"), std::string::npos) << e.what();
  }
}

TEST(SampleTable, HeaderStartsWithTheIssueColumns) {
  const auto dir = test::temp_dir("sampletable-header");
  write_sample_table(two_sample_table(), dir / "s.csv");
  std::ifstream in(dir / "s.csv");
  std::string line;
  std::getline(in, line);  // comment
  std::getline(in, line);
  EXPECT_EQ(
      line,
      "light_id,theta_l_deg,column,theta_s_deg,theta_i_deg,phi_i_deg,theta_r_deg,phi_r_deg,inplane_i_deg,"
      "inplane_r_deg,lx,ly,lz,vx,vy,vz,beta_r,u_beta_r,beta_g,u_beta_g,beta_b,u_beta_b,flags,"
      "u_inplane_i_deg,u_inplane_r_deg,u_theta_s_deg,row");
}

TEST(SampleTable, AppendKeepsEveryColumnTheSameLength) {
  SampleTable t = every_column_table("radiance_factor");
  ASSERT_EQ(t.size(), 5u);
  Sample s = in_plane_sample("extra", 20.0, -20.0);
  s.beta = {1.0, 2.0, 3.0, 4.0};
  s.u_beta = {0.1, 0.2, 0.3, 0.4};
  for (int k = 0; k < 40; ++k) t.append(s);  // past the storage's first growth
  EXPECT_EQ(t.size(), 45u);
#define PHOTOGONIO_EXPECT_LENGTH(type, member, csv_name, unit, rule, required, fallback) \
  EXPECT_EQ(t.member.size(), 45u) << csv_name;
  PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_EXPECT_LENGTH)
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_EXPECT_LENGTH)
#undef PHOTOGONIO_EXPECT_LENGTH
  EXPECT_EQ(t.beta.rows(), 45);
  EXPECT_EQ(t.u_beta.rows(), 45);
  EXPECT_EQ(t.beta.cols(), 4);
  EXPECT_EQ(t.beta(44, 3), 4.0);
  EXPECT_EQ(t.u_beta.col(2).size(), 45);
  EXPECT_EQ(t.beta.array().rows(), 45);
  // The earlier rows are untouched by the growth.
  const SampleTable fresh = every_column_table("radiance_factor");
  for (std::size_t i = 0; i < fresh.size(); ++i) expect_same_sample(t.row(i), fresh.row(i), i);
  EXPECT_NO_THROW(t.validate("grown"));
  // A sample with the wrong number of channel values is refused, and nothing is added.
  Sample short_row = s;
  short_row.beta.pop_back();
  const std::string e = error_of([&] { t.append(short_row); });
  EXPECT_NE(e.find("row 45: field 'beta'"), std::string::npos) << e;
  EXPECT_EQ(t.size(), 45u);
  EXPECT_EQ(t.light_id.size(), 45u);
}

TEST(SampleTable, ValidateNamesTheRowAndFieldOfANanAngle) {
  SampleTable t = two_sample_table();
  Sample s = in_plane_sample("L-40", 40.0, -10.0);
  s.theta_i_deg = std::numeric_limits<double>::quiet_NaN();
  s.beta = {0.1, 0.2, 0.3};
  s.u_beta = {0.01, 0.01, 0.01};
  t.append(s);
  const std::string e = error_of([&] { t.validate("samples"); });
  EXPECT_NE(e.find("samples, row 2: field 'theta_i_deg'"), std::string::npos) << e;
  // An angle out of its range is refused too: φ_r = 190°.
  SampleTable u = two_sample_table();
  Sample w = u.row(1);
  w.phi_r_deg = 190.0;
  u.append(w);
  const std::string e2 = error_of([&] { u.validate("samples"); });
  EXPECT_NE(e2.find("samples, row 2: field 'phi_r_deg'"), std::string::npos) << e2;
}

TEST(SampleTable, ValidateNamesTheRowAndFieldOfANegativeUncertainty) {
  SampleTable t;
  t.channels = {"r", "g", "b"};
  for (int i = 0; i < 3; ++i) {
    Sample s = in_plane_sample("L0", 10.0 * i, -30.0);
    s.beta = {0.5, 0.5, 0.5};
    s.u_beta = {0.01, i == 1 ? -0.01 : 0.01, 0.01};
    t.append(s);
  }
  const std::string e = error_of([&] { t.validate("fit input"); });
  EXPECT_NE(e.find("fit input, row 1: field 'u_beta_g'"), std::string::npos) << e;
  // The geometric uncertainties as well.
  SampleTable u = two_sample_table();
  Sample s = u.row(0);
  s.u_theta_s_deg = -0.5;
  u.append(s);
  const std::string e2 = error_of([&] { u.validate("fit input"); });
  EXPECT_NE(e2.find("fit input, row 2: field 'u_theta_s_deg'"), std::string::npos) << e2;
}

TEST(SampleTable, ValidateNamesTheRowAndFieldOfMismatchedChannels) {
  SampleTable t = two_sample_table();
  t.channels.push_back("ir");  // the rows have three values
  const std::string e = error_of([&] { t.validate("camera table"); });
  EXPECT_NE(e.find("camera table, row 0: field 'beta_ir'"), std::string::npos) << e;
  SampleTable u = two_sample_table();
  u.channels[2] = "r";  // two channels of one name
  const std::string e2 = error_of([&] { u.validate("camera table"); });
  EXPECT_NE(e2.find("camera table: field 'channels'"), std::string::npos) << e2;
}

TEST(SampleTable, WriterRefusesAnInvalidTableAndLeavesNothing) {
  const auto dir = test::temp_dir("sampletable-write");
  SampleTable t = two_sample_table();
  Sample s = t.row(0);
  s.lx = 0.5;  // l no longer a unit vector
  t.append(s);
  const std::string e = error_of([&] { write_sample_table(t, dir / "bad.csv"); });
  EXPECT_NE(e.find("bad.csv, row 2: field 'lx,ly,lz'"), std::string::npos) << e;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.csv.json"));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  // A file that cannot be written is an error, not a success.
  EXPECT_THROW(write_sample_table(two_sample_table(), dir / "no-such-dir" / "s.csv"), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(SampleTable, BadRowsAreRefusedWithFileLineAndField) {
  const auto dir = test::temp_dir("sampletable-bad");
  write_sample_table(two_sample_table(), dir / "bad.csv");
  edit_field(dir / "bad.csv", 0, 10, "0.5");  // lx: l no longer a unit vector
  std::string e = error_of([&] { read_sample_table(dir / "bad.csv"); });
  EXPECT_NE(e.find("bad.csv:3: field 'lx,ly,lz'"), std::string::npos) << e;

  write_sample_table(two_sample_table(), dir / "u.csv");
  edit_field(dir / "u.csv", 1, 21, "-0.1");  // u_beta_b
  e = error_of([&] { read_sample_table(dir / "u.csv"); });
  EXPECT_NE(e.find("u.csv:4: field 'u_beta_b'"), std::string::npos) << e;

  write_sample_table(two_sample_table(), dir / "angle.csv");
  edit_field(dir / "angle.csv", 1, 6, "181");  // theta_r_deg
  e = error_of([&] { read_sample_table(dir / "angle.csv"); });
  EXPECT_NE(e.find("angle.csv:4: field 'theta_r_deg'"), std::string::npos) << e;

  write_sample_table(two_sample_table(), dir / "row.csv");
  edit_field(dir / "row.csv", 0, 26, "12.5");  // row
  e = error_of([&] { read_sample_table(dir / "row.csv"); });
  EXPECT_NE(e.find("row.csv:3: field 'row'"), std::string::npos) << e;

  EXPECT_THROW(read_sample_table(dir / "missing.csv"), InputError);
}

TEST(SampleTable, SelectKeepsRowsAndChannels) {
  const auto t = two_sample_table();
  const auto s = t.select({1});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.light_id[0], "L-20");
  EXPECT_EQ(s.beta(0, 1), t.beta(1, 1));
  EXPECT_EQ(s.channels, t.channels);
  expect_same_sample(s.row(0), t.row(1), 0);
  EXPECT_EQ(t.light_ids(), (std::vector<std::string>{"L0", "L-20"}));
}

}  // namespace
}  // namespace photogonio::measure
