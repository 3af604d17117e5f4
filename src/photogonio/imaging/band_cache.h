#pragma once
// Decoding each file once: the row bands a job needs (extract: the sample and the reference
// strips), kept from one decode of every file that cannot be read band by band (OpenCV's
// formats: EXR, PNG, compressed TIFF; camera raw). photogonio's own TIFFs are not cached:
// their band reads touch only the band's bytes. Memory stays bounded: the whole decoded image
// lives only while its bands are copied out.
//
// Install it on ReadOptions::cache; read_image_header and read_image then serve those files
// from it (a band inside one of the cached bands; any other band is read from the file).
// A job that needs a file's whole picture first (capture init's band search) decodes it
// through decode(), which keeps the bands set so far, and adds with keep() the rows it finds
// it will need, before the picture is freed. Files are told apart by their canonical path.
// A file that states no white level gets it here from the same decode's histogram
// (white_level.h; meta.white_level_stated is then true). Not thread-safe: one job at a time.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "photogonio/imaging/image.h"
#include "photogonio/imaging/image_io.h"

namespace photogonio::imaging {

class BandCache {
 public:
  // Row bands [begin, end) of the source image to keep.
  explicit BandCache(std::vector<std::pair<int, int>> bands) : bands_(std::move(bands)) {}

  // The file's header as stored (no response curve applied); decodes the file once.
  ImageHeader header(const std::filesystem::path& path, const ReadOptions& options);
  // Rows [options.row_begin, options.row_end) as stored, when they lie inside a cached band;
  // false otherwise (the caller reads the file).
  bool read(const std::filesystem::path& path, const ReadOptions& options, Image* out);
  // The whole image as stored (the white level as header() gives it), decoded once: the file's
  // header and the bands set so far are kept as if header() had decoded it.
  Image decode(const std::filesystem::path& path, const ReadOptions& options);
  // Keeps rows [begin, end) of each of `bands` from `image`, the whole image decode() gave for
  // the file, beside its bands; nothing when the file was not decoded here.
  void keep(const std::filesystem::path& path, const Image& image,
            const std::vector<std::pair<int, int>>& bands);
  // The bands to keep of the files decoded from now on.
  void set_bands(std::vector<std::pair<int, int>> bands) { bands_ = std::move(bands); }
  // Forgets a file's bands.
  void drop(const std::filesystem::path& path) { entries_.erase(key(path)); }
  // How many times a file was decoded (for tests and the bench).
  int decodes() const { return decodes_; }

 private:
  struct Entry {
    ImageHeader header;
    std::vector<Image> bands;
    double black_override;  // the black level the samples were read with
  };
  Entry& fill(const std::filesystem::path& path, const ReadOptions& options);
  Image decode_whole(const std::filesystem::path& path, const ReadOptions& options);
  Entry& store(const std::filesystem::path& path, const ReadOptions& options, const Image& whole);
  static void copy_bands(Entry& entry, const Image& whole, const std::vector<std::pair<int, int>>& bands);
  static std::string key(const std::filesystem::path& path);

  std::vector<std::pair<int, int>> bands_;
  std::map<std::string, Entry> entries_;
  int decodes_ = 0;
};

}  // namespace photogonio::imaging
