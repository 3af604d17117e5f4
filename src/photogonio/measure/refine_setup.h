#pragma once
// The setup refined from the pictures themselves: least squares (Levenberg–Marquardt) of the
// camera distance, focal length, principal point x, camera yaw and each light's θ_L on
//  - the edge columns the geometry check measures (each light's lit silhouette and terminator),
//  - the reference strip's column profile, a diffuse white's radiance ∝ cos θ_i / |PL|² with one
//    free scale per light ([PaperVI, Eq 2–3]; the scale is solved in closed form inside the
//    residuals), which depends on every one of these parameters — the edges alone leave three
//    of the four camera parameters undetermined when every light is on one side,
//  - and the angular ruler's ticks (geometry/ruler.h) when the manifest has a ruler band.
// Each group's residuals are weighted by its own RMS from a first fit (so that none dominates by
// its units), then refitted. Standard uncertainties: residual variance × (JᵀJ)⁻¹ at the solution
// (JCGM 100 first-order; [JCGM100:2008, Eq 10] for the propagation); a parameter the data do not
// fix is reported in words instead.
#include <string>
#include <vector>

#include "photogonio/geometry/ruler.h"
#include "photogonio/measure/geometry_check.h"
#include "photogonio/measure/strip_rows.h"

namespace photogonio::measure {

struct RefineSetupOptions {
  int profile_stride = 4;  // every how many columns of the reference profile enter the fit
  // Columns of the profile this far from a measured edge are left out (partial pixels, the
  // ramp's end where the relative noise is large).
  double edge_margin_px = 12.0;
  double min_profile_fraction = 0.1;  // of the light's peak: darker columns are left out
};

// Ticks of the angular ruler found in the pictures (geometry::find_ticks) with their printed θ_S.
struct RulerObservation {
  std::vector<geometry::FoundTick> found;
  std::vector<double> tick_theta_s_deg;
  double row_px = 0.0;
};

struct RefinedParameter {
  std::string name;  // as in the setup file: camera.distance_mm, light[L-20].theta_deg, …
  std::string unit;
  double before = 0.0, after = 0.0;
  double uncertainty = 0.0;  // standard uncertainty; NaN when not determined
  bool determined = true;
  std::string note;  // why it is not determined, or a strong correlation
};

struct ResidualGroup {
  std::string name;  // "edges", "profile", "ruler"
  std::string unit;  // "px", "of peak", "deg"
  std::size_t count = 0;
  double rms_before = 0.0, rms_after = 0.0;
};

struct SetupRefinement {
  geometry::Setup before, refined;
  std::vector<RefinedParameter> parameters;
  std::vector<ResidualGroup> residuals;
  int iterations = 0;
  std::string status;  // the Levenberg–Marquardt stop reason
  bool converged = false;
};

// Throws InputError when there is too little to fit (no edge measured, no profile).
SetupRefinement refine_setup(const Manifest& manifest, const std::vector<LightStripRows>& rows,
                             const RefineSetupOptions& options = {}, const RulerObservation* ruler = nullptr);

// The refined setup as TOML (geometry::to_toml) preceded by comments: where it comes from,
// each refined value with its standard uncertainty and its value before, and the residuals.
std::string refined_setup_toml(const SetupRefinement& r, const std::string& origin);

// Text lines of a refinement (the parameters and the residuals).
std::string format_refinement(const SetupRefinement& r);
nlohmann::json refinement_json(const SetupRefinement& r);

}  // namespace photogonio::measure
