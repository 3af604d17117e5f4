#pragma once
// Where the setup puts the cylinder's edges in a picture: the silhouettes (the columns whose ray
// is tangent to the cylinder) and the terminators (the columns where cos θ_i = 0 for a light),
// on one image row, exact to 1e-6 px (root-finding on the ray–circle discriminant and on
// n·(L − P)). The geometry check (measure/geometry_check.h) compares them with the columns
// measured in the pictures.
#include <optional>
#include <vector>

#include "photogonio/geometry/setup.h"

namespace photogonio::geometry {

enum class EdgeSide { kLeft, kRight };  // smaller / larger column than the cylinder's axis

struct PredictedSilhouette {
  EdgeSide side = EdgeSide::kLeft;
  double column_px = 0.0;  // sub-pixel column of the tangent ray
  bool lit = false;        // the surface just inside it is lit by the light (cos θ_i > 0)
  bool in_image = true;    // column inside [−0.5, width − 0.5]
};

struct PredictedTerminator {
  bool lit_on_left = false;  // the lit part of the cylinder lies at smaller columns
  double column_px = 0.0;
  double theta_s_deg = 0.0;
};

struct PredictedEdges {
  std::vector<PredictedSilhouette> silhouettes;  // left, right (also those outside the image)
  std::vector<PredictedTerminator> terminators;  // those on the visible cylinder (also outside the image)
  double axis_column_px = 0.0;                   // midway between the two tangent rays
  double dtheta_s_dcolumn_deg = 0.0;             // |dθ_S/dcolumn| at the axis column, degrees per px
};

// The edges on image row `row_px` for light `light_index` of the setup.
PredictedEdges predict_edges(const Setup& setup, int light_index, double row_px);

// θ_S (degrees) the setup gives pixel (column, row); nullopt when the ray misses the cylinder.
std::optional<double> theta_s_at_deg(const Setup& setup, double column_px, double row_px);

}  // namespace photogonio::geometry
