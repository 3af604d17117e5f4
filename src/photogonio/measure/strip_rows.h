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

// The HDR merge's options from the manifest's [sensor] noise model and thresholds.
imaging::HdrOptions hdr_options(const Manifest& manifest);
// A light's exposure bracket as the HDR merge reads it (the file, its exposure, its dark frames,
// and where in the manifest they are stated, for error messages).
std::vector<imaging::BracketFile> bracket_files(const LightCapture& capture, const Manifest& manifest);

// Merges every light's bracket over the sample and the reference rows (as extract does).
std::vector<LightStripRows> read_strip_rows(const Manifest& manifest, int chunk_rows = 256);

}  // namespace photogonio::measure
