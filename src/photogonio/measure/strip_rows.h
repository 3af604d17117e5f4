#pragma once
// A light's two strips across the whole image width: per column the mean over the strip's rows
// and the channels of the HDR-merged radiance (DN/s), NaN where a sample is saturated in every
// exposure. The geometry check and the swapped-strips check (geometry_check.h) and the setup's
// refinement from the pictures (refine_setup.h) read them.
#include <string>
#include <vector>

#include "photogonio/imaging/hdr.h"
#include "photogonio/measure/manifest.h"

namespace photogonio::measure {

struct LightStripRows {
  std::string light_id;
  std::vector<double> sample;     // per image column
  std::vector<double> reference;  // per image column
};

// The per-column mean of a merged band (every row and channel of `hdr`).
std::vector<double> band_column_mean(const imaging::HdrResult& hdr);

// Merges every light's bracket over the sample and the reference rows (as extract does).
std::vector<LightStripRows> read_strip_rows(const Manifest& manifest, int chunk_rows = 256);

}  // namespace photogonio::measure
