// The ANGLES.csv of `photogonio geometry` (geometry/angles_table.h): its columns agree with
// one another and with the setup.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "photogonio/core/csv.h"
#include "photogonio/core/units.h"
#include "photogonio/geometry/angles_table.h"
#include "support/test_support.h"

namespace photogonio::geometry {
namespace {

TEST(AnglesTable, ColumnsAgreeWithOneAnother) {
  const geometry::Setup setup = default_setup({0.0, -30.0});
  AnglesTableOptions o;
  o.columns = {0, -1, 16};
  o.provenance = "{}";
  const AnglesTable t = angles_table(setup, {setup.camera.principal_y_px}, o);
  const CsvTable csv = parse_csv(t.csv, "angles table");
  ASSERT_EQ(csv.row_count(), t.rows_written);
  ASSERT_GT(t.rows_written, 10u);
  std::size_t per_light[2] = {0, 0};
  for (std::size_t r = 0; r < csv.row_count(); ++r) {
    const double theta_i = deg_to_rad(csv.number(r, "theta_i_deg"));
    const double lz = csv.number(r, "lz"), vz = csv.number(r, "vz");
    // θ_i = acos(l_z), θ_r = acos(v_z); l and v are unit vectors; E = max(cos θ_i, 0) / |PL|².
    EXPECT_NEAR(std::cos(theta_i), lz, 1e-6);
    EXPECT_NEAR(std::cos(deg_to_rad(csv.number(r, "theta_r_deg"))), vz, 1e-6);
    EXPECT_NEAR(std::hypot(csv.number(r, "lx"), csv.number(r, "ly"), lz), 1.0, 1e-6);
    EXPECT_NEAR(std::hypot(csv.number(r, "vx"), csv.number(r, "vy"), vz), 1.0, 1e-6);
    const double d = csv.number(r, "dist_light_mm");
    EXPECT_NEAR(csv.number(r, "irradiance_rel") * d * d, std::max(lz, 0.0), 1e-5);
    per_light[csv.text(r, csv.column_index("light_id")) == setup.lights[0].id ? 0 : 1]++;
  }
  // Every light sees the same pixels.
  EXPECT_EQ(per_light[0], per_light[1]);
  EXPECT_NE(t.csv.find("# provenance: {}"), std::string::npos);
}

}  // namespace
}  // namespace photogonio::geometry
