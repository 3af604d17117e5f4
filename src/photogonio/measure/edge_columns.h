#pragma once
// The lit silhouette's and the terminator's columns in one light's image, measured simply on the
// reference strip's column profile, beside the setup's prediction (a tangent ray; cos θ_i = 0).
// capture init reports them in its manifest's comment block and draws them on its preview; the
// geometry check measures the same edges with its own method and takes their place there.
#include <limits>
#include <string>
#include <vector>

#include "photogonio/geometry/setup.h"

namespace photogonio::measure {

// A column of an edge of the cylinder's picture in one light's image; NaN when not found /
// not in the picture.
struct EdgeColumns {
  double silhouette_predicted = std::numeric_limits<double>::quiet_NaN();  // the lit side's
  double silhouette_measured = std::numeric_limits<double>::quiet_NaN();
  double terminator_predicted = std::numeric_limits<double>::quiet_NaN();
  double terminator_measured = std::numeric_limits<double>::quiet_NaN();
};

// A simple measurement of the lit silhouette and the terminator on the reference strip's
// column profile (half-height crossing of the step at the silhouette; the ramp near the
// terminator extrapolated to zero), beside the setup's predicted columns. The preview draws it;
// the geometry check measures these edges with its own method.
EdgeColumns simple_edge_columns(const geometry::Setup& setup, const std::string& light_id,
                                double reference_row, const std::vector<float>& profile);

}  // namespace photogonio::measure
