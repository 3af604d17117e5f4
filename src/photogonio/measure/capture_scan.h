#pragma once
// The photographs of a capture, found and grouped (what `photogonio capture init` starts from):
// the files or folders given, each image's exposure time, ISO, black and white level from the
// file itself, the light each image belongs to (a light id of the setup in its file name, or a
// CSV `file,light_id[,exposure_s]`), and the dark frames (given apart, or named `dark*`) matched
// to the images by exposure time. Every problem is an InputError naming the file.
#include <filesystem>
#include <string>
#include <vector>

#include "photogonio/geometry/setup.h"
#include "photogonio/imaging/image_io.h"

namespace photogonio::measure {

// One photograph and what its file says about it.
struct ScannedImage {
  std::filesystem::path file;
  imaging::ImageHeader header;
  double exposure_s = 0.0;                  // from the file, or from the grouping CSV when the file has none
  bool exposure_from_csv = false;           // true: the file records no exposure time; the CSV gave it
  std::vector<std::filesystem::path> dark;  // the dark frames of its exposure time (may be empty)
};

struct ScannedLight {
  std::string id;                    // a light of the setup
  std::vector<ScannedImage> images;  // by increasing exposure time
};

struct CaptureScan {
  std::vector<ScannedLight> lights;  // in the setup's order; every light of the setup has images
  std::vector<ScannedImage> darks;   // every dark frame, by increasing exposure time
  // Exposure times (s) of images that have no dark frame of their exposure, when dark frames
  // were given at all (an image of such an exposure gets dark = []).
  std::vector<double> exposures_without_dark;
  std::string grouping;  // "name" or the CSV's path
};

struct ScanOptions {
  std::vector<std::filesystem::path> photos;  // files or folders
  std::vector<std::filesystem::path> darks;   // --dark: files or folders
  std::string lights_from = "name";           // "name" | a CSV file,light_id[,exposure_s]
  imaging::RawDecode raw;
  // Files a folder's listing leaves out (this run's own outputs: a preview PNG beside the photos).
  std::vector<std::filesystem::path> exclude;
};

// The file extensions a folder's images are recognised by (lower case, with the dot): TIFF,
// EXR, PNG, JPEG and the camera raw formats LibRaw reads. A file named explicitly is read
// whatever its extension.
bool is_image_extension(const std::string& extension_lower);

// The light id of the setup that the file name `stem` names, or "" when none does: an id
// matches where it is neither preceded by a letter or digit nor followed by a letter, a digit
// or a decimal point and digit (so "L2" does not match "L29_0.04s" nor "L2.5_0.01s"). Two ids
// matching is an InputError naming `file`.
std::string light_in_name(const std::string& stem, const geometry::Setup& setup,
                          const std::filesystem::path& file);

// Whether a file is a dark frame by its name (its name starts with "dark", any case).
bool is_dark_name(const std::filesystem::path& file);

// Finds, reads the headers of and groups every photograph; checks each image's size against
// the setup's camera. Throws InputError: a missing file or folder, an unreadable image, an
// image without an exposure time, an image matching no light (or two), a light of the setup
// without images, two images of one light with the same exposure time, a CSV row naming a
// file that is not among the photographs, an image's size unlike the setup's.
CaptureScan scan_capture(const ScanOptions& options, const geometry::Setup& setup);

}  // namespace photogonio::measure
