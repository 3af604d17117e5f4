#pragma once
// The white level of an integer image that does not state it (a plain 16-bit TIFF or PNG):
// found from the histogram of its codes as a pile-up at the top. A sensor or a converter that
// clips puts every brighter pixel on one code (or two or three neighbouring codes after a
// rescale), far more than the codes just below hold; a picture that does not clip ends in a
// thin tail. The pixels at the level are then saturated like any others (hdr.h).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "photogonio/imaging/image_io.h"

namespace photogonio::imaging {

struct PileUpOptions {
  int spread_codes = 3;          // the pile-up may cover the top code and the ones just below
  int window_codes = 256;        // the codes below the pile-up it is compared with
  std::uint64_t min_count = 16;  // fewer pixels than this at the top are never a pile-up
  double min_ratio = 8.0;        // the pile-up's count per code over the window's mean count per code
};

// The top code (the white level, in file codes) when counts[code] (a histogram of every sample's
// code) ends in a pile-up; NaN otherwise.
double white_level_from_histogram(const std::vector<std::uint64_t>& counts,
                                  const PileUpOptions& options = {});

// The pile-up's level (file codes) of a whole decoded image of a file that states no white
// level (meta.white_level_dn its full scale, meta.black_level_dn subtracted); NaN when its
// histogram ends in no pile-up.
double white_level_of_image(const Image& whole);

// Reads the whole file once (in bands, for photogonio's TIFF reader) and returns its white level
// in file codes: the stated one when meta.white_level_stated, else the pile-up's, else the
// full scale of its bit depth.
double white_level_of_file(const std::filesystem::path& path, const ReadOptions& options = {});

// The white level (file codes) a reader of `file` must be given so that its pixels saturate where
// the file clips: NaN when `header` (the file's) states a level or the job sets a saturation level
// (saturation_dn finite), else white_level_of_file's. The one rule of every HDR merge of files
// (hdr.h), extract, the geometry check's strip rows and capture init.
double unstated_white_level(const std::filesystem::path& file, const ImageHeader& header,
                            double saturation_dn, const ReadOptions& options = {});

}  // namespace photogonio::imaging
