#include "photogonio/measure/capture_init.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/geometry/batch_geometry.h"
#include "photogonio/geometry/pixel_geometry.h"
#include "photogonio/geometry/usable_region.h"
#include "photogonio/imaging/band_cache.h"
#include "photogonio/imaging/image_io.h"
#include "photogonio/imaging/response_curve.h"
#include "photogonio/imaging/white_level.h"
#include "photogonio/measure/manifest_writer.h"
#include "photogonio/measure/strip_rows.h"

namespace photogonio::measure {

namespace fs = std::filesystem;

namespace {

std::string fmt(double v, int digits = 3) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

std::string rows_text(const RowBand& b) {
  return "[" + std::to_string(b.begin) + ", " + std::to_string(b.end) + ")";
}

// The saturation threshold (black-subtracted DN) of an image; +inf when the file states none.
double saturation_level(const imaging::ImageMeta& meta, const SensorSettings& sensor) {
  if (std::isfinite(sensor.saturation_dn)) return sensor.saturation_dn;
  const double s = meta.saturation_dn();
  return std::isfinite(s) ? sensor.saturation_fraction * s : std::numeric_limits<double>::infinity();
}

imaging::Image read_rows(const fs::path& file, const imaging::RawDecode& raw, int row_begin = 0,
                         int row_end = -1) {
  imaging::ReadOptions ro;
  ro.raw = raw;
  ro.row_begin = row_begin;
  ro.row_end = row_end;
  return imaging::read_image(file, ro);
}

// Fraction of the pixels of columns [c0, c1) with a channel at or above `level`.
double saturated_fraction(const imaging::Image& im, int c0, int c1, double level) {
  if (!std::isfinite(level)) return 0.0;
  std::size_t n = 0, sat = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = c0; x < c1; ++x) {
      bool s = false;
      for (int c = 0; c < im.channels; ++c) s = s || im.at(x, y, c) >= level;
      sat += s ? 1 : 0;
      ++n;
    }
  return n ? static_cast<double>(sat) / static_cast<double>(n) : 0.0;
}

// Per column: the channel mean over rows `b` (source rows) of `im`, and whether any of its
// pixels is saturated.
struct StripProfile {
  std::vector<float> mean;
  std::vector<std::uint8_t> saturated;
};
StripProfile strip_profile(const imaging::Image& im, const RowBand& b, double level) {
  StripProfile p;
  p.mean.assign(static_cast<std::size_t>(im.width), 0.0f);
  p.saturated.assign(static_cast<std::size_t>(im.width), 0);
  for (int y = b.begin; y < b.end; ++y) {
    const int iy = y - im.meta.row_offset;
    for (int x = 0; x < im.width; ++x)
      for (int c = 0; c < im.channels; ++c) {
        const float v = im.at(x, iy, c);
        p.mean[static_cast<std::size_t>(x)] += v;
        if (v >= level) p.saturated[static_cast<std::size_t>(x)] = 1;
      }
  }
  const float n = static_cast<float>(b.count() * im.channels);
  for (auto& v : p.mean) v /= n;
  return p;
}

// Relative RMS residual of a profile from s · E (E = cos θ_i/|PL|² of the band's centre row,
// s by least squares) over the usable columns where the profile is lit and unsaturated in both
// strips (`ok`).
double diffuse_white_residual(const StripProfile& p, const std::vector<double>& irradiance,
                              const std::vector<std::uint8_t>& ok, int* count) {
  double pe = 0.0, ee = 0.0, sum = 0.0;
  int n = 0;
  for (std::size_t c = 0; c < p.mean.size(); ++c) {
    if (!ok[c] || !(irradiance[c] > 0.0)) continue;
    pe += p.mean[c] * irradiance[c];
    ee += irradiance[c] * irradiance[c];
    sum += p.mean[c];
    ++n;
  }
  *count = n;
  if (n < 3 || !(ee > 0.0) || !(sum > 0.0)) return std::numeric_limits<double>::infinity();
  const double s = pe / ee;
  double rr = 0.0;
  for (std::size_t c = 0; c < p.mean.size(); ++c) {
    if (!ok[c] || !(irradiance[c] > 0.0)) continue;
    const double r = p.mean[c] - s * irradiance[c];
    rr += r * r;
  }
  return std::sqrt(rr / n) / (sum / n);
}

std::vector<double> light_irradiance(const geometry::Setup& setup, std::size_t light_index, double row) {
  const geometry::RowGeometry g = geometry::row_geometry(setup, row);
  std::vector<double> e(g.size(), 0.0);
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g.hit[k]) e[k] = g.light[light_index].irradiance_rel[k];
  return e;
}

double centre_of(const RowBand& b) { return 0.5 * (b.begin + b.end - 1); }

// The image with each k × k block averaged (the last partial blocks dropped).
imaging::Image bin_picture(const imaging::Image& im, int k) {
  if (k <= 1) return im;
  imaging::Image out(im.width / k, im.height / k, im.channels, 0.0f);
  out.meta = im.meta;
  const float w = 1.0f / static_cast<float>(k * k);
  for (int y = 0; y < out.height * k; ++y)
    for (int x = 0; x < out.width * k; ++x)
      for (int c = 0; c < im.channels; ++c) out.at(x / k, y / k, c) += w * im.at(x, y, c);
  return out;
}

// The reference factor option: a number, or a spectrum file (resolved).
struct ReferenceFactor {
  double value = 1.0;
  fs::path file;
  bool given = false;
};
ReferenceFactor parse_reference_factor(const std::string& text) {
  ReferenceFactor f;
  if (text.empty()) return f;
  f.given = true;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end && *end == '\0' && end != text.c_str()) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError("--reference-factor", 0, "",
                       "must be a positive number or a spectrum CSV, not " + text);
    if (v > 1.5)
      throw InputError("--reference-factor", 0, "",
                       text + " is not a radiance factor (a fraction, at most about 1): did you mean " +
                           format_number(v / 100.0) + "?");
    f.value = v;
    return f;
  }
  if (!fs::is_regular_file(text))
    throw InputError("--reference-factor", 0, "",
                     "'" + text + "' is neither a number nor an existing spectrum CSV");
  f.file = text;
  return f;
}

// The longest run of set entries of `ok` inside [first, end); {0, 0} when none.
std::pair<int, int> longest_run(const std::vector<std::uint8_t>& ok, int first, int end) {
  int best_b = 0, best_e = 0, b = -1;
  for (int c = first; c <= end; ++c) {
    const bool on = c < end && ok[static_cast<std::size_t>(c)];
    if (on && b < 0) b = c;
    if (!on && b >= 0) {
      if (c - b > best_e - best_b) best_b = b, best_e = c;
      b = -1;
    }
  }
  return {best_b, best_e};
}

}  // namespace

nlohmann::json CaptureInitResult::summary() const {
  nlohmann::json lights_j = nlohmann::json::array();
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  for (const auto& l : lights) {
    lights_j.push_back({{"id", l.id},
                        {"image", l.image.string()},
                        {"exposure_s", l.exposure_s},
                        {"bands",
                         [&] {
                           nlohmann::json b = nlohmann::json::array();
                           for (const auto& r : l.bands.bands) b.push_back({r.begin, r.end});
                           return b;
                         }()},
                        {"residual_above", num(l.residual_above)},
                        {"residual_below", num(l.residual_below)},
                        {"good_columns", l.good_columns},
                        {"silhouette_predicted_px", num(l.edges.silhouette_predicted)},
                        {"silhouette_measured_px", num(l.edges.silhouette_measured)},
                        {"terminator_predicted_px", num(l.edges.terminator_predicted)},
                        {"terminator_measured_px", num(l.edges.terminator_measured)}});
  }
  return {{"sample_rows", {sample_rows.begin, sample_rows.end}},
          {"reference_rows", {reference_rows.begin, reference_rows.end}},
          {"columns", {column_begin, column_end}},
          {"reference", reference_below ? "below" : "above"},
          {"reference_decided_by", reference_decided_by},
          {"usable_region", {usable_first, usable_end}},
          {"lights", lights_j},
          {"geometry_check", geometry_check_json(geometry)},
          {"refinement", refinement ? refinement_json(*refinement) : nlohmann::json(nullptr)},
          {"refined_check", refined_check ? geometry_check_json(*refined_check) : nlohmann::json(nullptr)},
          {"refined_setup",
           refined_setup.empty() ? nlohmann::json(nullptr) : nlohmann::json(refined_setup.string())},
          {"decodes", decodes},
          {"warnings", warnings}};
}

CaptureInitResult capture_init(const CaptureInitOptions& o) {
  const geometry::Setup setup = geometry::load_setup(o.setup);
  const ReferenceFactor factor = parse_reference_factor(o.reference_factor);
  CaptureInitResult r;
  r.scan = scan_capture(o.scan, setup);
  // Non-linear pictures (8-bit, an sRGB or gamma tag) are refused before anything is decoded:
  // the manifest written names no response curve.
  const auto require_linear = [](const ScannedImage& im) {
    const imaging::ImageMeta& meta = im.header.meta;
    if (!meta.linear)
      throw InputError(im.file.string(), 0, "",
                       "is a non-linear " + imaging::describe_format(meta) + " (" + meta.nonlinear_reason +
                           "): its values are not proportional to the light; give linear images (camera raw, "
                           "16-bit linear TIFF, float EXR), or linearise these with a response curve "
                           "(photogonio calibrate response) named in a manifest (response = \"crf.csv\")");
  };
  for (const auto& sl : r.scan.lights)
    for (const auto& im : sl.images) require_linear(im);
  for (const auto& dark : r.scan.darks) require_linear(dark);

  const double centre_row = setup.camera.principal_y_px;
  const geometry::RowGeometry centre = geometry::row_geometry(setup, centre_row);
  const geometry::UsableRegion usable = geometry::usable_region(centre);
  if (usable.empty())
    throw InputError(
        o.setup.string(), 0, "",
        "the setup has no usable region on the optical centre's row (no column is seen and lit by every "
        "light): check the setup's lights");
  r.usable_first = centre.column[static_cast<std::size_t>(usable.first)];
  r.usable_end = centre.column[static_cast<std::size_t>(usable.last)] + 1;
  const int width = setup.camera.width_px;
  for (std::size_t k = 0; k < centre.size(); ++k)
    if (centre.hit[k]) {
      if (r.cylinder_end == 0) r.cylinder_first = centre.column[k];
      r.cylinder_end = centre.column[k] + 1;
    }

  // Files that cannot be read band by band (OpenCV's formats, camera raw) are decoded once
  // (imaging/band_cache.h): each whole picture of the band search keeps the rows where the
  // strips may lie before it is freed, the other files are decoded once the strips' rows are
  // known. photogonio's own TIFFs are read band by band.
  imaging::BandCache cache(std::vector<std::pair<int, int>>{});
  imaging::ReadOptions whole;
  whole.raw = o.scan.raw;
  const auto read_whole = [&](const ScannedImage& im) {
    if (!im.header.band_readable) return cache.decode(im.file, whole);
    imaging::Image picture = read_rows(im.file, o.scan.raw);
    // A file that states no white level: its pile-up, as imaging::unstated_white_level finds it.
    if (!picture.meta.white_level_stated && !std::isfinite(o.sensor.saturation_dn)) {
      const double level = imaging::white_level_of_image(picture);
      if (std::isfinite(level)) picture.meta.white_level_dn = level;
      picture.meta.white_level_stated = true;
    }
    return picture;
  };
  // The rows a band's strip may take once the bands of every light are intersected: its strip
  // rows with kept_rows_slack rows on each side.
  const auto strip_window = [&](const RowBand& band) {
    RowBand s = band;
    try {
      s = strip_rows(band, centre_row, o.strips, "");
    } catch (const InputError&) {
    }
    return std::pair<int, int>{std::max(0, s.begin - o.kept_rows_slack), s.end + o.kept_rows_slack};
  };
  // Keeps those rows of a whole picture in the cache; `bands`: the picture's own, when found.
  const auto keep_strip_rows = [&](const ScannedImage& im, const imaging::Image& picture,
                                   const DetectedBands* bands) {
    if (im.header.band_readable) return;
    try {
      DetectedBands own;
      if (!bands) own = detect_bands(picture, r.usable_first, r.usable_end, o.strips), bands = &own;
      const auto [a, b] = bands_nearest(*bands, centre_row, im.file.string());
      cache.keep(im.file, picture, {strip_window(a), strip_window(b)});
    } catch (const InputError&) {
      // no strips in this picture: its rows are decoded again when they are read
    }
  };

  // 1. Per light, the best-exposed image and its bands.
  for (std::size_t li = 0; li < r.scan.lights.size(); ++li) {
    const ScannedLight& sl = r.scan.lights[li];
    LightDetection d;
    d.id = sl.id;
    double best_fraction = 2.0;
    const ScannedImage* best = nullptr;
    for (auto it = sl.images.rbegin(); it != sl.images.rend(); ++it) {
      imaging::Image im = read_whole(*it);
      const double f =
          saturated_fraction(im, r.usable_first, r.usable_end, saturation_level(im.meta, o.sensor));
      if (f < best_fraction) {
        if (best) keep_strip_rows(*best, d.picture, nullptr);  // passed over: too saturated
        best_fraction = f;
        d.picture = std::move(im);
        d.image = it->file;
        d.exposure_s = it->exposure_s;
        best = &*it;
      } else {
        keep_strip_rows(*it, im, nullptr);
      }
      if (f <= o.max_saturated_fraction) break;
    }
    d.saturated_fraction = best_fraction;
    d.bands = detect_bands(d.picture, r.usable_first, r.usable_end, o.strips);
    std::tie(d.above, d.below) = bands_nearest(d.bands, centre_row, d.image.string());
    keep_strip_rows(*best, d.picture, &d.bands);
    // Only the preview needs the picture from here on: binned to about 1000 columns over the
    // cylinder (a 24-MP image is not held once per light).
    d.picture_bin = std::max(1, (r.cylinder_end - r.cylinder_first) / 1000);
    d.picture = bin_picture(d.picture, d.picture_bin);
    r.lights.push_back(std::move(d));
  }

  // 2. The bands common to every light.
  RowBand above = r.lights[0].above, below = r.lights[0].below;
  for (const auto& d : r.lights) {
    const RowBand a = band_intersection(above, d.above), b = band_intersection(below, d.below);
    if (a.count() < o.strips.min_band_rows || b.count() < o.strips.min_band_rows)
      throw InputError(d.image.string(), 0, "",
                       "the strips found here (rows " + rows_text(d.above) + " and " + rows_text(d.below) +
                           ") do not overlap those of " + r.lights[0].image.string() + " (rows " +
                           rows_text(r.lights[0].above) + " and " + rows_text(r.lights[0].below) +
                           "): did the cylinder or the camera move between the lights?");
    above = a, below = b;
  }
  const RowBand above_rows = strip_rows(above, centre_row, o.strips, r.lights[0].image.string());
  const RowBand below_rows = strip_rows(below, centre_row, o.strips, r.lights[0].image.string());
  // The strips' rows of every file decoded from here on.
  cache.set_bands({{above_rows.begin, above_rows.end}, {below_rows.begin, below_rows.end}});

  // 3. Per light and exposure: the columns where both strips are lit and unsaturated; the
  // strips' profiles in the best image against a diffuse white's.
  std::vector<std::uint8_t> good_all(static_cast<std::size_t>(width), 1);
  double brightest = 0.0;
  bool unknown_saturation = false;
  for (std::size_t li = 0; li < r.lights.size(); ++li) {
    LightDetection& d = r.lights[li];
    const ScannedLight& sl = r.scan.lights[li];
    // Each pixel and channel of both strips must be usable (unsaturated and above the
    // under-exposure floor, as the HDR merge judges it) in at least one exposure.
    const int channels = d.picture.channels;
    StripProfile a, b;  // the strips in the best-exposed image
    const auto samples = [&](const RowBand& strip) {
      return static_cast<std::size_t>(strip.count()) * static_cast<std::size_t>(width) *
             static_cast<std::size_t>(channels);
    };
    std::vector<std::uint8_t> usable_above(samples(above_rows), 0), usable_below(samples(below_rows), 0);
    for (const auto& im_info : sl.images) {
      imaging::ReadOptions ro;
      ro.raw = o.scan.raw;
      ro.cache = &cache;
      // Saturation at the level the HDR merge will judge it by (a white level the file does not
      // state: its pile-up).
      ro.white_level_dn = imaging::unstated_white_level(
          im_info.file, imaging::read_image_header(im_info.file, ro), o.sensor.saturation_dn, ro);
      for (const RowBand* strip : {&above_rows, &below_rows}) {
        ro.row_begin = strip->begin;
        ro.row_end = strip->end;
        const imaging::Image band = imaging::read_image(im_info.file, ro);
        const double level = saturation_level(band.meta, o.sensor);
        unknown_saturation = unknown_saturation || !std::isfinite(level);
        for (float v : band.data) brightest = std::max(brightest, static_cast<double>(v));
        if (im_info.file == d.image) (strip == &above_rows ? a : b) = strip_profile(band, *strip, level);
        std::vector<std::uint8_t>& ever_usable = strip == &above_rows ? usable_above : usable_below;
        for (std::size_t i = 0; i < band.data.size() && i < ever_usable.size(); ++i) {
          const double v = band.data[i];
          if (v < level && v >= o.sensor.underexposed_dn) ever_usable[i] = 1;
        }
      }
    }
    std::vector<std::uint8_t> good(static_cast<std::size_t>(width), 1);
    for (const RowBand* strip : {&above_rows, &below_rows}) {
      const std::vector<std::uint8_t>& ever_usable = strip == &above_rows ? usable_above : usable_below;
      for (int y = 0; y < strip->count(); ++y)
        for (int c = 0; c < width; ++c)
          for (int ch = 0; ch < channels; ++ch)
            if (!ever_usable[(static_cast<std::size_t>(y) * width + c) * channels + ch])
              good[static_cast<std::size_t>(c)] = 0;
    }
    for (int c = 0; c < width; ++c) {
      const auto k = static_cast<std::size_t>(c);
      good_all[k] = good_all[k] && good[k] && c >= r.usable_first && c < r.usable_end;
      d.good_columns += good[k] && c >= r.usable_first && c < r.usable_end ? 1 : 0;
    }
    d.above_profile = a.mean;
    d.below_profile = b.mean;
    std::vector<std::uint8_t> ok(static_cast<std::size_t>(width), 0);
    for (int c = r.usable_first; c < r.usable_end; ++c) {
      const auto k = static_cast<std::size_t>(c);
      ok[k] = !a.saturated[k] && !b.saturated[k] && a.mean[k] > o.sensor.underexposed_dn &&
              b.mean[k] > o.sensor.underexposed_dn;
    }
    int n_above = 0, n_below = 0;
    d.residual_above =
        diffuse_white_residual(a, light_irradiance(setup, li, centre_of(above_rows)), ok, &n_above);
    d.residual_below =
        diffuse_white_residual(b, light_irradiance(setup, li, centre_of(below_rows)), ok, &n_below);
    d.profile_columns = std::min(n_above, n_below);
  }

  // 4. Which strip is the reference.
  double rms_above = 0.0, rms_below = 0.0;
  for (const auto& d : r.lights) {
    rms_above += d.residual_above * d.residual_above;
    rms_below += d.residual_below * d.residual_below;
  }
  rms_above = std::sqrt(rms_above / r.lights.size());
  rms_below = std::sqrt(rms_below / r.lights.size());
  if (o.reference == ReferenceSide::kAuto) {
    const bool below_better = rms_below <= rms_above;
    const double best = below_better ? rms_below : rms_above, other = below_better ? rms_above : rms_below;
    if (!(best < o.reference_residual_ratio * other))
      throw InputError(
          r.lights[0].image.string(), 0, "",
          "cannot tell the reference white from the sample: the strips' column profiles differ from a "
          "diffuse white's by " +
              fmt(100.0 * rms_above) + " % (rows " + rows_text(above_rows) + ") and " +
              fmt(100.0 * rms_below) + " % (rows " + rows_text(below_rows) +
              "); say which is the reference with --reference above|below");
    r.reference_below = below_better;
    r.reference_decided_by = "profile";
  } else {
    r.reference_below = o.reference == ReferenceSide::kBelow;
    r.reference_decided_by = "--reference";
  }
  r.sample_band = r.reference_below ? above : below;
  r.reference_band = r.reference_below ? below : above;
  r.sample_rows = r.reference_below ? above_rows : below_rows;
  r.reference_rows = r.reference_below ? below_rows : above_rows;
  const double ref_rms = r.reference_below ? rms_below : rms_above;
  if (ref_rms > 0.05)
    r.warnings.push_back("the reference strip's column profile differs from a diffuse white's by " +
                         fmt(100.0 * ref_rms) +
                         " % (RMS): is the setup right, and the reference a matt white?");

  // 5. The columns.
  const auto [cb, ce] = longest_run(good_all, r.usable_first, r.usable_end);
  if (ce - cb < 1)
    throw InputError(r.lights[0].image.string(), 0, "",
                     "no column of the setup's usable region [" + std::to_string(r.usable_first) + ", " +
                         std::to_string(r.usable_end) +
                         ") has both strips lit and unsaturated in at least one exposure of every light");
  r.column_begin = cb;
  r.column_end = ce;
  if (ce - cb < (r.usable_end - r.usable_first) / 2)
    r.warnings.push_back(
        "only " + std::to_string(ce - cb) + " of the usable region's " +
        std::to_string(r.usable_end - r.usable_first) +
        " columns have both strips lit and unsaturated in every light: add shorter exposures?");

  for (auto& d : r.lights) d.reference_profile = r.reference_below ? d.below_profile : d.above_profile;

  // 6. The manifest.
  ManifestDraft m;
  m.setup = o.setup;
  m.sample_rows = r.sample_rows;
  m.reference_rows = r.reference_rows;
  m.column_begin = r.column_begin;
  m.column_end = r.column_end;
  if (!factor.file.empty()) {
    m.camera = "generic";
    m.camera_note = "a spectral camera is needed for the reference's spectrum: give your camera's SSF CSV";
    m.radiance_factor_file = factor.file;
  } else {
    m.radiance_factor = factor.value;
    if (!factor.given) {
      m.radiance_factor_note = "not given (--reference-factor): replace with the white's calibrated value";
      r.warnings.push_back("no --reference-factor: the reference white's radiance factor is taken as 1");
    }
  }
  if (unknown_saturation) {
    m.saturation_dn = 2.0 * brightest;
    m.saturation_note =
        "the files state no saturation level: twice the brightest strip pixel; lower it if they "
        "were made from clipped data";
  }
  if (!r.scan.exposures_without_dark.empty()) {
    std::string list;
    for (double e : r.scan.exposures_without_dark)
      list += (list.empty() ? "" : ", ") + format_number(e) + " s";
    r.warnings.push_back("no dark frame of exposure " + list + ": those images have dark = []");
  }
  for (const auto& sl : r.scan.lights) {
    ManifestLightEntry le;
    le.id = sl.id;
    for (const auto& im : sl.images) le.images.push_back({im.file, im.exposure_s, im.dark});
    m.lights.push_back(std::move(le));
  }

  // The comment block: what was found, and how well.
  auto& c = m.comment;
  c.push_back(
      "photogonio capture manifest, written by `photogonio capture init` (docs/measure.md); edit freely.");
  c.push_back("");
  c.push_back("What was detected:");
  c.push_back("  images: " + std::to_string(r.scan.lights.size()) + " lights, grouped by " +
              (r.scan.grouping == "name" ? std::string("the light id in each file name") : r.scan.grouping) +
              "; " + std::to_string(r.scan.darks.size()) + " dark frame(s), matched by exposure time");
  {
    const auto& h = r.scan.lights[0].images[0].header;
    std::string levels = "black level " + format_number(h.meta.black_level_dn) + " DN, white level " +
                         (std::isfinite(h.meta.white_level_dn) ? format_number(h.meta.white_level_dn) + " DN"
                                                               : std::string("not stated"));
    if (std::isfinite(h.meta.iso)) levels += ", ISO " + format_number(h.meta.iso);
    c.push_back("  from the files: " + levels + " (" + r.scan.lights[0].images[0].file.filename().string() +
                ")");
  }
  c.push_back("  strips: sample rows " + rows_text(r.sample_rows) + " in the uniform band " +
              rows_text(r.sample_band) + ", reference rows " + rows_text(r.reference_rows) + " in " +
              rows_text(r.reference_band) + " (the two bands nearest the optical centre's row " +
              fmt(centre_row, 6) + ")");
  c.push_back("  reference: the strip " + std::string(r.reference_below ? "below" : "above") +
              (r.reference_decided_by == "profile" ? ", whose column profile is a diffuse white's"
                                                   : ", as --reference says") +
              "; profile residual from s * cos(theta_i)/|PL|^2: " + fmt(100.0 * ref_rms) +
              " % RMS (the sample's: " + fmt(100.0 * (r.reference_below ? rms_above : rms_below)) + " %)");
  c.push_back("  columns: [" + std::to_string(r.column_begin) + ", " + std::to_string(r.column_end) +
              ") of the setup's usable region [" + std::to_string(r.usable_first) + ", " +
              std::to_string(r.usable_end) +
              "), where both strips are lit and unsaturated in an exposure of every light");
  c.push_back("  per light (best-exposed image; its bands; edge threshold; profile residual above / below):");
  for (const auto& d : r.lights) {
    std::string bands;
    for (const auto& b : d.bands.bands) bands += (bands.empty() ? "" : " ") + rows_text(b);
    c.push_back("    " + d.id + ": " + d.image.filename().string() + " (" + format_number(d.exposure_s) +
                " s, " + fmt(100.0 * d.saturated_fraction, 2) + " % saturated); bands " + bands +
                "; threshold " + fmt(d.bands.edge_threshold, 2) + "; " + fmt(100.0 * d.residual_above) +
                " % / " + fmt(100.0 * d.residual_below) + " %; " + std::to_string(d.good_columns) +
                " good columns");
  }
  if (!r.warnings.empty()) {
    c.push_back("");
    c.push_back("Warnings:");
    for (const auto& w : r.warnings) c.push_back("  " + w);
  }
  // What is written must load as any manifest does.
  const Manifest found = parse_manifest(manifest_text(m, o.manifest.parent_path()), o.manifest);

  // 7. The geometry check on every light's merged strips, as extract will run it; with
  // refine_setup, the setup fitted to the pictures.
  const std::vector<LightStripRows> strip_rows = read_strip_rows(found, 256, &cache);
  r.decodes = cache.decodes();
  check_strips_not_swapped(found, strip_rows);
  r.geometry = check_geometry(found, strip_rows, o.geometry);
  const GeometryCheck* final_check = &r.geometry;
  if (o.refine_setup) {
    r.refinement = refine_setup(found, strip_rows);
    Manifest refined = found;
    refined.setup = r.refinement->refined;
    r.refined_check = check_geometry(refined, strip_rows, o.geometry);
    if (!r.refined_check->passed)
      throw InputError(o.setup.string(), 0, "",
                       "the setup refined from the pictures still disagrees with them by " +
                           format_number(r.refined_check->max_abs_error_deg) + "° of θ_S (tolerance " +
                           format_number(o.geometry.tolerance_deg) + "°): nothing was written. " +
                           format_refinement(*r.refinement) +
                           "Measure the setup again, or calibrate it with `photogonio calibrate ruler`");
    r.refined_setup = o.manifest.parent_path() / (o.setup.stem().string() + ".refined.toml");
    r.refined_setup_text = refined_setup_toml(
        *r.refinement, o.command.empty() ? "photogonio capture init --refine-setup" : o.command);
    m.setup = r.refined_setup;
    final_check = &*r.refined_check;
  } else {
    require_geometry(found, r.geometry);
  }
  for (auto& d : r.lights)
    for (const EdgeCheck& e : final_check->edges) {
      if (e.light_id != d.id) continue;
      const double measured = e.measured ? e.measured_column_px : std::numeric_limits<double>::quiet_NaN();
      if (e.edge == "terminator") {
        d.edges.terminator_predicted = e.predicted_column_px;
        d.edges.terminator_measured = measured;
      } else if (e.measured || !std::isfinite(d.edges.silhouette_predicted)) {
        d.edges.silhouette_predicted = e.predicted_column_px;
        d.edges.silhouette_measured = measured;
      }
    }

  // The geometry check's figures join the comment block (before the warnings).
  std::vector<std::string> figures;
  auto add_lines = [&](const std::string& heading, const std::string& text) {
    figures.push_back(heading);
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) figures.push_back("    " + line);
  };
  add_lines("  geometry check with " + o.setup.filename().string() + ":", format_geometry_check(r.geometry));
  if (r.refinement) {
    add_lines("  setup refined from the pictures (" + r.refined_setup.filename().string() + "):",
              format_refinement(*r.refinement));
    add_lines("  geometry check with the refined setup:", format_geometry_check(*r.refined_check));
  }
  const auto warnings_at =
      std::find(c.begin(), c.end(), std::string("Warnings:")) - (r.warnings.empty() ? 0 : 1);
  c.insert(r.warnings.empty() ? c.end() : warnings_at, figures.begin(), figures.end());
  r.manifest_text = manifest_text(m, o.manifest.parent_path());
  return r;
}

}  // namespace photogonio::measure
