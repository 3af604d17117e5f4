// The U.csv of `photogonio uncertainty` (geometry/uncertainty_table.h).
#include <gtest/gtest.h>

#include <fstream>

#include "photogonio/core/csv.h"
#include "photogonio/geometry/uncertainty_table.h"
#include "support/test_support.h"

namespace photogonio::geometry {
namespace {

TEST(UncertaintyTable, ALightsAngleMovesOnlyTheIncidence) {
  // θ_S and the view direction do not depend on the light: only u(inplane_i) can be non-zero.
  const geometry::Setup setup = default_setup({0.0, -30.0});
  SetupSigmas sigmas;
  sigmas.lights = {{"*", 1.0, 0.0, 0.0}};
  UncertaintyTableOptions o;
  o.row_px = setup.camera.principal_y_px;
  o.stride = 32;
  o.provenance = "{}";
  const UncertaintyTable t = uncertainty_table(setup, sigmas, o);
  const CsvTable csv = parse_csv(t.csv, "uncertainty table");
  ASSERT_EQ(csv.row_count(), t.rows_written);
  ASSERT_GT(t.rows_written, 4u);
  EXPECT_EQ(t.left_out, 0u);
  for (std::size_t r = 0; r < csv.row_count(); ++r) {
    EXPECT_EQ(csv.number(r, "u_theta_s_deg"), 0.0);
    EXPECT_EQ(csv.number(r, "u_inplane_r_deg"), 0.0);
    EXPECT_GT(csv.number(r, "u_inplane_i_deg"), 0.0);
  }
  // One summary line per light (and one of the worst-case linear sum for first order).
  EXPECT_NE(t.summary.find(setup.lights[0].id + " ("), std::string::npos);
  EXPECT_NE(t.summary.find(setup.lights[1].id + " ("), std::string::npos);
}

TEST(UncertaintyTable, NoSigmasNoUncertainty) {
  const geometry::Setup setup = default_setup({-20.0});
  UncertaintyTableOptions o;
  o.row_px = setup.camera.principal_y_px;
  o.stride = 64;
  const CsvTable csv = parse_csv(uncertainty_table(setup, SetupSigmas{}, o).csv, "uncertainty table");
  ASSERT_GT(csv.row_count(), 0u);
  for (std::size_t r = 0; r < csv.row_count(); ++r)
    for (const char* u : {"u_theta_s_deg", "u_inplane_i_deg", "u_inplane_r_deg"})
      EXPECT_EQ(csv.number(r, u), 0.0);
}

}  // namespace
}  // namespace photogonio::geometry
