// The setup's refinement from the pictures when the data leave parameters undetermined: a
// diffuse white's profile rendered from the setup's own geometry, every light on one side. On the
// edges alone (the profile left out) the lit silhouette is the same column under every light and
// each terminator fixes only its own θ_L: of the 4 camera parameters and n light angles the data
// fix at most 1 + n combinations, so at least three parameters are not determined, and the
// refinement says so in words and claims no uncertainty for them. With the profile, every
// parameter is determined.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "photogonio/geometry/batch_geometry.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/measure/refine_setup.h"

namespace photogonio::measure {
namespace {

// A manifest of the default setup with its lights at `theta_deg`, a sample and a reference strip
// about the optical centre's row.
Manifest manifest_for(const std::vector<double>& theta_deg) {
  Manifest m;
  m.path = "synthetic.toml";
  m.setup = geometry::default_setup(theta_deg);
  const int c = static_cast<int>(std::lround(m.setup.camera.principal_y_px));
  m.sample_rows = {c - 6, c - 1};
  m.reference_rows = {c + 1, c + 6};
  m.reference.kind = ReferenceKind::kWhiteOnCylinder;
  return m;
}

// Every light's strips as a diffuse white's radiance, ∝ cos θ_i / |PL|² ([PaperVI, Eq 2–3]), at
// each strip's centre row; 0 off the cylinder and where unlit (a dark background).
std::vector<LightStripRows> white_strips(const Manifest& m) {
  std::vector<LightStripRows> out;
  const auto strip = [&](const RowBand& rows, std::size_t light) {
    const geometry::RowGeometry g = geometry::row_geometry(m.setup, 0.5 * (rows.begin + rows.end - 1));
    std::vector<double> v(static_cast<std::size_t>(m.setup.camera.width_px), 0.0);
    for (std::size_t k = 0; k < g.size(); ++k)
      if (g.hit[k]) v[static_cast<std::size_t>(g.column[k])] = 1e6 * g.light[light].irradiance_rel[k];
    return v;
  };
  for (std::size_t li = 0; li < m.setup.lights.size(); ++li)
    out.push_back({m.setup.lights[li].id, strip(m.sample_rows, li), strip(m.reference_rows, li)});
  return out;
}

TEST(RefineSetup, ParametersTheEdgesAloneLeaveOpenAreSaidToBeUndeterminedAndClaimNoUncertainty) {
  const Manifest m = manifest_for({-20.0, -35.0, -50.0, -65.0, -80.0});
  const std::vector<LightStripRows> rows = white_strips(m);
  RefineSetupOptions edges_only;
  edges_only.min_profile_fraction = 2.0;  // no column reaches twice the peak: the profile is left out
  const SetupRefinement r = refine_setup(m, rows, edges_only);
  ASSERT_EQ(r.residuals.at(1).name, "profile");
  ASSERT_EQ(r.residuals[1].count, 0u);
  ASSERT_GT(r.residuals[0].count, r.parameters.size());  // more edges than parameters

  const std::string text = format_refinement(r);
  const std::string toml = refined_setup_toml(r, "a test");
  int undetermined = 0;
  for (const RefinedParameter& p : r.parameters) {
    if (p.determined) continue;
    ++undetermined;
    EXPECT_TRUE(std::isnan(p.uncertainty)) << p.name;
    EXPECT_NE(p.note.find("not determined by these pictures"), std::string::npos) << p.name << ": " << p.note;
    // Said in words, with no "±" beside it, in the report and in the refined setup's comments.
    std::istringstream lines(text + toml);
    int mentioned = 0;
    for (std::string line; std::getline(lines, line);) {
      if (line.find(p.name + " = ") == std::string::npos) continue;
      ++mentioned;
      EXPECT_EQ(line.find("±"), std::string::npos) << line;
      EXPECT_NE(line.find("not determined"), std::string::npos) << line;
    }
    EXPECT_EQ(mentioned, 2) << p.name;
  }
  // The rank of the edge data: one silhouette column and one terminator per light.
  EXPECT_GE(undetermined, 3) << text;

  // The reference strip's profile fixes every parameter.
  RefineSetupOptions sparse;
  sparse.profile_stride = 32;  // a column in 32 is plenty for a smooth profile
  const SetupRefinement with_profile = refine_setup(m, rows, sparse);
  ASSERT_GT(with_profile.residuals.at(1).count, 20u);
  for (const RefinedParameter& p : with_profile.parameters) {
    EXPECT_TRUE(p.determined) << p.name << ": " << p.note;
    EXPECT_TRUE(std::isfinite(p.uncertainty)) << p.name;
  }
  EXPECT_EQ(format_refinement(with_profile).find("not determined"), std::string::npos);
}

}  // namespace
}  // namespace photogonio::measure
