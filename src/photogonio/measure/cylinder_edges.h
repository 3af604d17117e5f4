#pragma once
// The cylinder's edges measured in a picture, from the reference strip's profile across the
// image (strip_rows.h): a diffuse white ends at the lit silhouette in a step to the (dark)
// background and at the terminator in a ramp that reaches zero where cos θ_i = 0.
//  - Silhouette: the step's sub-pixel column from the area it covers: with I(c) the inside
//    level extrapolated linearly from the columns beyond the step and B the background,
//    the edge lies Σ_c (v_c − B)/(I(c) − B) columns from the outer end of the step's pixels
//    (exact for pixels that integrate over their area or for an energy-conserving blur; ±0.5 px
//    for point-sampled pixels).
//  - Terminator: the ramp's values between 1 % and 15 % of the profile's peak, fitted by a
//    quadratic in the column, extrapolated to zero.
// Each returns nullopt when the picture shows no such edge (no dark background, no step, a ramp
// too short, saturated or missing columns).
#include <optional>
#include <vector>

#include "photogonio/geometry/cylinder_edges.h"

namespace photogonio::measure {

// The silhouette on `side` (the outside lies towards that side's image border).
std::optional<double> measure_silhouette(const std::vector<double>& profile, geometry::EdgeSide side);

// The terminator bounding the lit part that lies on the left (lit_on_left) or the right.
// `near_column_px` (the setup's prediction) picks the ramp when the profile has several.
std::optional<double> measure_terminator(const std::vector<double>& profile, bool lit_on_left,
                                         double near_column_px);

}  // namespace photogonio::measure
