#pragma once
// A light's two strips across the whole image width: per column the mean over the strip's rows
// and the channels of the HDR-merged radiance (DN/s), NaN where a sample is saturated in every
// exposure. The geometry check and the swapped-strips check (geometry_check.h) and the setup's
// refinement from the pictures (refine_setup.h) read them.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "photogonio/imaging/hdr.h"
#include "photogonio/imaging/image_io.h"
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
// The white levels (file codes) of the files that do not state one, by file: what
// imaging::unstated_white_level finds, the same for extract and the strip rows.
using WhiteLevels = std::map<std::filesystem::path, double>;
// Adds the white level of `file` (its header `header`) to `levels` when it states none and the
// manifest sets no [sensor] saturation_dn (imaging::unstated_white_level), once per file.
void add_unstated_white_level(const std::filesystem::path& file, const imaging::ImageHeader& header,
                              const Manifest& manifest, const imaging::ReadOptions& read,
                              WhiteLevels* levels);

// A light's exposure bracket as the HDR merge reads it (the file, its exposure, its dark frames,
// and where in the manifest they are stated, for error messages; the white levels found for
// the files that state none).
std::vector<imaging::BracketFile> bracket_files(const LightCapture& capture, const Manifest& manifest,
                                                const WhiteLevels* white_levels = nullptr);

// Merges every light's bracket over the sample and the reference rows (as extract does: each
// file's white level where it states none by add_unstated_white_level). Files that cannot be
// read band by band are served from `cache` when given (its bands must hold the two strips'
// rows for them to be decoded once), else from a cache of the two strips' rows of its own.
std::vector<LightStripRows> read_strip_rows(const Manifest& manifest, int chunk_rows = 256,
                                            imaging::BandCache* cache = nullptr);

}  // namespace photogonio::measure
