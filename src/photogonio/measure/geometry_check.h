#pragma once
// The geometry check: the cylinder's lit silhouette and each light's terminator measured in the
// pictures (cylinder_edges.h) against the columns the setup predicts (geometry/cylinder_edges.h),
// in degrees of θ_S; and the swapped-strips check: the reference strip must have a diffuse
// white's column profile, ∝ cos θ_i / |PL|² ([PaperVI, Eq 2–3]). extract, `capture check` and
// `capture init` run them on every light's merged strip rows (strip_rows.h).
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "photogonio/measure/manifest.h"
#include "photogonio/measure/strip_rows.h"

namespace photogonio::measure {

struct GeometryCheckOptions {
  // An edge whose measured column is off the setup's by more than this many degrees of θ_S fails
  // the check; 0 turns the check off.
  double tolerance_deg = 0.5;
  // ... and by more than this many pixels: a picture places an edge to about a pixel (point
  // sampling, blur), which on a coarse picture is more than the tolerance in θ_S.
  double min_error_px = 1.0;
};

struct EdgeCheck {
  std::string light_id;
  std::string edge;  // "silhouette left", "silhouette right", "terminator"
  double predicted_column_px = 0.0;
  double measured_column_px = 0.0;  // NaN: not measured (the note says why)
  double error_px = 0.0;            // measured − predicted
  // The disagreement in θ_S: for a terminator, θ_S of the measured column minus θ_S of the
  // predicted one under the setup; for a silhouette (where θ_S is not defined beyond the edge)
  // the error in columns times |dθ_S/dcolumn| at the cylinder's axis, i.e. the θ_S error of the
  // samples in the middle of the picture that the same shift of the image gives.
  double error_deg = 0.0;
  bool measured = false;
  std::string note;
};

struct GeometryCheck {
  double tolerance_deg = 0.5;
  double row_px = 0.0;  // the reference strip's centre row, where the edges are predicted
  std::vector<EdgeCheck> edges;
  std::size_t measured = 0;
  double max_abs_error_deg = 0.0;  // over the measured edges
  double min_error_px = 1.0;
  bool passed = true;                 // no measured edge off by more than both the tolerance and min_error_px
  std::vector<std::string> suspects;  // the setup values that are likely wrong (words)

  // Off by more than the tolerance in θ_S and min_error_px in columns.
  bool off(const EdgeCheck& e) const {
    return tolerance_deg > 0.0 && e.measured && std::abs(e.error_deg) > tolerance_deg &&
           std::abs(e.error_px) > min_error_px;
  }
};

GeometryCheck check_geometry(const Manifest& manifest, const std::vector<LightStripRows>& rows,
                             const GeometryCheckOptions& options = {});

// Throws InputError naming the manifest's setup when `check` failed: which edges, by how much,
// which setup values are likely wrong, and how to refine (`capture check --refine-setup`,
// `calibrate ruler`).
void require_geometry(const Manifest& manifest, const GeometryCheck& check);

// The misfit of a strip's profile to a diffuse white's, s · cos θ_i / |PL|² with the best
// scale s, over the columns the setup sees lit with at least 10 % of the light's largest
// irradiance: the RMS residual over s · max(cos θ_i / |PL|²). NaN when too few columns.
double diffuse_profile_misfit(const geometry::Setup& setup, int light_index, const RowBand& rows,
                              const std::vector<double>& profile);

// The swapped-strips check: InputError naming both row ranges when, for some light, the
// reference strip misfits a diffuse white's profile by more than 0.2 while the sample strip
// fits it within 0.05.
void check_strips_not_swapped(const Manifest& manifest, const std::vector<LightStripRows>& rows);

// Text lines (one per edge, and the verdict) and JSON of a check.
std::string format_geometry_check(const GeometryCheck& check);
nlohmann::json geometry_check_json(const GeometryCheck& check);

}  // namespace photogonio::measure
