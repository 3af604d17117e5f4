#include "photogonio/measure/extract.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/provenance.h"
#include "photogonio/core/units.h"
#include "photogonio/geometry/batch_geometry.h"
#include "photogonio/geometry/pixel_geometry.h"
#include "photogonio/geometry/uncertainty.h"
#include "photogonio/geometry/usable_region.h"
#include "photogonio/imaging/band_cache.h"
#include "photogonio/imaging/hdr.h"
#include "photogonio/imaging/image_io.h"
#include "photogonio/imaging/strip.h"
#include "photogonio/imaging/white_level.h"
#include "photogonio/measure/geometry_check.h"
#include "photogonio/measure/strip_rows.h"

namespace photogonio::measure {
namespace fs = std::filesystem;
namespace {

// Geometry of a strip per column: l, v (averaged over the strip's rows and renormalised, or
// at the centre row), the irradiance factor cos θ_i / d², and whether every row is hit, lit, seen.
struct StripGeometry {
  std::vector<int> column;
  std::vector<Eigen::Vector3d> l, v;
  std::vector<double> theta_s_rad, irradiance_rel;
  std::vector<std::uint8_t> hit, lit, seen;
  double row_px = 0.0;  // centre row
};

StripGeometry strip_geometry(const geometry::Setup& setup, int light_index, const RowBand& rows,
                             const geometry::ColumnRange& columns, AngleRows mode) {
  std::vector<double> row_list;
  const double centre = 0.5 * (rows.begin + rows.end - 1);
  if (mode == AngleRows::kCentreRow) {
    row_list.push_back(centre);
  } else {
    for (int r = rows.begin; r < rows.end; ++r) row_list.push_back(r);
  }
  StripGeometry g;
  g.row_px = centre;
  bool first = true;
  const auto li = static_cast<std::size_t>(light_index);
  geometry::RowGeometryBuilder builder(setup);
  for (double r : row_list) {
    const auto& rg = builder.row(r, columns);
    const auto& pl = rg.light[li];
    const std::size_t n = rg.size();
    if (first) {
      g.column = rg.column;
      g.l.assign(n, Eigen::Vector3d::Zero());
      g.v.assign(n, Eigen::Vector3d::Zero());
      g.theta_s_rad.assign(n, 0.0);
      g.irradiance_rel.assign(n, 0.0);
      g.hit.assign(n, 1);
      g.lit.assign(n, 1);
      g.seen.assign(n, 1);
      first = false;
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (!rg.hit[k]) {
        g.hit[k] = 0;
        continue;
      }
      g.l[k] += Eigen::Vector3d(pl.lx[k], pl.ly[k], pl.lz[k]);
      g.v[k] += Eigen::Vector3d(rg.vx[k], rg.vy[k], rg.vz[k]);
      g.theta_s_rad[k] += rg.theta_s_rad[k] / static_cast<double>(row_list.size());
      g.irradiance_rel[k] += pl.irradiance_rel[k] / static_cast<double>(row_list.size());
      if (!pl.lit[k]) g.lit[k] = 0;
      if (!(rg.vz[k] > 0.0)) g.seen[k] = 0;
    }
  }
  for (std::size_t k = 0; k < g.column.size(); ++k) {
    if (!g.hit[k]) continue;
    g.l[k].normalize();
    g.v[k].normalize();
  }
  return g;
}

struct MergedStrip {
  imaging::StripProfile profile;
  std::size_t saturated_samples = 0;
};

// HDR-merges the bracket over a band of rows and averages the strip's rows per column.
MergedStrip merged_strip(const LightCapture& cap, const Manifest& m, const RowBand& rows, int column_begin,
                         int column_end, int stride, const ExtractOptions& options,
                         const WhiteLevels& white_levels, imaging::BandCache* cache,
                         std::vector<double>* full_width_mean = nullptr) {
  const std::vector<imaging::BracketFile> files = bracket_files(cap, m, &white_levels);
  const imaging::HdrOptions h = hdr_options(m);
  imaging::ReadOptions read;
  read.row_begin = rows.begin;
  read.row_end = rows.end;
  if (m.response) read.response = &*m.response;
  read.cache = cache;
  const auto hdr = imaging::merge_linear_files(files, h, read, options.chunk_rows);
  if (full_width_mean) *full_width_mean = band_column_mean(hdr);
  imaging::StripOptions so;
  so.row_begin = rows.begin;
  so.row_end = rows.end;
  so.column_begin = column_begin;
  so.column_end = column_end;
  so.column_stride = stride;
  so.method = m.row_average;
  so.clip_sigma = m.clip_sigma;
  MergedStrip out;
  out.profile = imaging::extract_strip(hdr.radiance, so, &hdr.variance, &hdr.flags);
  out.saturated_samples = hdr.saturated_count;
  return out;
}

// The size message of an image that does not match the setup's camera; says so when it is
// half or double the setup's (a raw file decoded as half-size superpixels, or a setup written
// for the other size).
std::string size_mismatch(const imaging::ImageHeader& h, const Manifest& m) {
  const int sw = m.setup.camera.width_px, sh = m.setup.camera.height_px;
  std::string msg = "the image is " + std::to_string(h.width) + "×" + std::to_string(h.height) +
                    " pixels but the setup's camera (" + m.setup_source + ") is " + std::to_string(sw) + "×" +
                    std::to_string(sh);
  const bool raw = h.meta.format == "raw";
  if (2 * h.width == sw && 2 * h.height == sh)
    msg += raw ? ": half the setup's size, because photogonio decodes a camera raw file as half-size "
                 "superpixels (each 2×2 Bayer cell one pixel): give the setup the half-size sensor "
                 "(width_px " +
                     std::to_string(h.width) + ", height_px " + std::to_string(h.height) +
                     ", focal length and principal point in half-size pixels)"
               : ": half the setup's size (was the setup written for the full-size sensor and the images "
                 "saved as half-size superpixels?)";
  else if (h.width == 2 * sw && h.height == 2 * sh)
    msg += raw ? ": double the setup's size: the setup is in half-size superpixels but this raw "
                 "file's sensor is twice that"
               : ": double the setup's size (the setup is written for half-size superpixels, as "
                 "photogonio decodes camera raw files, but this image is full size)";
  return msg;
}

// Validates every image of a light against the setup's sensor size and the camera's channels;
// a non-linear image without a response curve and a bracket mixing formats or bit depths are
// refused.
void check_images(const LightCapture& cap, const Manifest& m, std::size_t channels,
                  std::vector<std::string>* names, WhiteLevels* white_levels, imaging::BandCache* cache) {
  std::optional<imaging::ImageHeader> first;
  for (std::size_t k = 0; k < cap.images.size(); ++k) {
    const auto& im = cap.images[k];
    imaging::ReadOptions ro;
    ro.cache = cache;
    const auto stored = imaging::read_image_header(im.file, ro);
    const std::string field = "lights[" + cap.id + "].images[" + std::to_string(k) + "]";
    if (!stored.meta.linear && !m.response)
      throw InputError(
          im.file.string(), 0, field + ".file",
          "is a non-linear " + imaging::describe_format(stored.meta) + " (" + stored.meta.nonlinear_reason +
              "): its values are not proportional to the light; name a response curve in " + m.path.string() +
              " (response = \"crf.csv\", from photogonio calibrate response) or give "
              "linear images (camera raw, 16-bit linear TIFF, float EXR)");
    if (first && (stored.meta.format != first->meta.format || stored.meta.bit_depth != first->meta.bit_depth))
      throw InputError(im.file.string(), 0, field + ".file",
                       "is a " + imaging::describe_format(stored.meta) + " but " +
                           cap.images.front().file.string() + " (lights[" + cap.id + "].images[0]) is a " +
                           imaging::describe_format(first->meta) +
                           ": a bracket must not mix formats or bit depths");
    if (!first) first = stored;
    const imaging::ImageHeader& h = stored;
    // A file that states no white level: found once from its histogram (white_level.h).
    add_unstated_white_level(im.file, h, m, ro, white_levels);
    if (h.width != m.setup.camera.width_px || h.height != m.setup.camera.height_px)
      throw InputError(im.file.string(), 0, field, size_mismatch(h, m));
    if (channels != 0 && static_cast<std::size_t>(h.channels) != channels)
      throw InputError(im.file.string(), 0, field,
                       "the image has " + std::to_string(h.channels) + " channels but the camera (" +
                           m.camera_spec + ") has " + std::to_string(channels));
    if (!(im.exposure_s > 0.0) && !(h.meta.exposure_s > 0.0))
      throw InputError(im.file.string(), 0, field + ".exposure_s",
                       "missing: the file records no exposure time; give exposure_s in the manifest");
    const double recorded_s = h.meta.exposure_s;
    if (im.exposure_s > 0.0 && recorded_s > 0.0 && !im.exposure_override &&
        std::abs(im.exposure_s - recorded_s) > kExposureTolerance * recorded_s)
      throw InputError(m.path.string(), im.line, field + ".exposure_s",
                       "exposure_s = " + format_number(im.exposure_s) + " s contradicts the exposure " +
                           format_number(recorded_s) + " s that " + im.file.string() + " records (off by " +
                           format_number(100.0 * std::abs(im.exposure_s - recorded_s) / recorded_s) +
                           " %, more than " + format_number(100.0 * kExposureTolerance) +
                           " %); set exposure_override = true if the file is wrong");
    if (names && names->empty()) {
      *names = h.meta.channel_names;
      if (names->size() != static_cast<std::size_t>(h.channels)) {
        names->clear();
        for (int c = 0; c < h.channels; ++c) names->push_back("c" + std::to_string(c));
      }
    }
  }
}

bool any_flag(const imaging::StripProfile& p, std::size_t i, std::uint8_t bits) {
  for (int c = 0; c < p.channels; ++c)
    if (p.flags[i * static_cast<std::size_t>(p.channels) + static_cast<std::size_t>(c)] & bits) return true;
  return false;
}

double noise_error(const imaging::StripProfile& p, std::size_t i, int c) {
  const std::size_t at = i * static_cast<std::size_t>(p.channels) + static_cast<std::size_t>(c);
  const double e =
      p.std_error_noise.empty() ? std::numeric_limits<double>::quiet_NaN() : p.std_error_noise[at];
  return std::isfinite(e) ? e : p.std_error[at];
}

}  // namespace

SampleTable extract(const Manifest& m, const ExtractOptions& options, ExtractSummary* summary) {
  const int stride = options.column_stride > 0 ? options.column_stride : m.column_stride;
  const int min_usable = options.min_usable_samples > 0 ? options.min_usable_samples : m.min_usable_samples;
  if (options.quantity != "radiance_factor" && options.quantity != "brdf")
    throw InputError("extract", 0, "quantity", "must be radiance_factor or brdf");
  const std::size_t nch = m.camera ? m.camera->channel_count() : 0;
  std::vector<std::string> channel_names;
  WhiteLevels white_levels;
  // Files OpenCV or LibRaw decode are decoded once, their strips' rows kept (band_cache.h).
  imaging::BandCache cache(
      {{m.sample_rows.begin, m.sample_rows.end}, {m.reference_rows.begin, m.reference_rows.end}});
  for (const auto& cap : m.lights) check_images(cap, m, nch, &channel_names, &white_levels, &cache);
  if (m.camera) channel_names = m.camera->channels;
  const std::size_t channels = channel_names.size();
  std::vector<double> ref_factor = m.reference.radiance_factor;
  if (ref_factor.size() == 1 && channels > 1 && m.reference.radiance_factor_source == "1")
    ref_factor.assign(channels, ref_factor.front());
  if (ref_factor.size() != channels)
    throw InputError(m.path.string(), 0, "reference.radiance_factor",
                     "has " + std::to_string(m.reference.radiance_factor.size()) +
                         " values but the images have " + std::to_string(channels) + " channels");

  SampleTable t;
  t.channels = channel_names;
  t.quantity = options.quantity;
  const double scale = options.quantity == "brdf" ? 1.0 / kPi : 1.0;
  const geometry::ColumnRange columns{m.column_begin, m.column_end, stride};

  std::size_t done = 0;
  std::vector<LightStripRows> strip_rows;  // for the geometry and swapped-strips checks
  for (const auto& cap : m.lights) {
    const auto lit_it = std::find_if(m.setup.lights.begin(), m.setup.lights.end(),
                                     [&](const geometry::Light& l) { return l.id == cap.id; });
    const int light_index = static_cast<int>(lit_it - m.setup.lights.begin());
    const geometry::Light& light = *lit_it;

    LightStripRows& rows = strip_rows.emplace_back();
    rows.light_id = cap.id;
    const MergedStrip sample = merged_strip(cap, m, m.sample_rows, m.column_begin, m.column_end, stride,
                                            options, white_levels, &cache, &rows.sample);
    const StripGeometry gs = strip_geometry(m.setup, light_index, m.sample_rows, columns, m.angle_rows);
    if (gs.column != sample.profile.column)
      throw ComputeError("extract: the strip's columns and the geometry's columns differ");
    const std::size_t n = gs.column.size();

    // The reference radiance and irradiance per column (sheet) or one value (tile).
    std::vector<double> ref_value(n * channels), ref_error(n * channels), ref_irr(n, 0.0);
    std::vector<std::uint8_t> ref_bad(n, 0), ref_saturated(n, 0), ref_under(n, 0);
    if (m.reference.kind == ReferenceKind::kWhiteOnCylinder) {
      const MergedStrip ref = merged_strip(cap, m, m.reference_rows, m.column_begin, m.column_end, stride,
                                           options, white_levels, &cache, &rows.reference);
      const StripGeometry gr = strip_geometry(m.setup, light_index, m.reference_rows, columns, m.angle_rows);
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < channels; ++c) {
          ref_value[i * channels + c] = ref.profile.at(i, static_cast<int>(c));
          ref_error[i * channels + c] = noise_error(ref.profile, i, static_cast<int>(c));
        }
        ref_irr[i] = gr.irradiance_rel[i];
        ref_saturated[i] = any_flag(ref.profile, i, imaging::kStripSaturated | imaging::kStripNoData);
        ref_under[i] = any_flag(ref.profile, i, imaging::kStripUnderexposed);
        ref_bad[i] = !gr.hit[i] || !gr.lit[i] || !gr.seen[i];
      }
    } else {
      // [PaperIV, Eq 3]: the tile's mean radiance over its box, its irradiance from its centre
      // and normal: E_tile ∝ cos(n_tile, L − P_tile) / |L − P_tile|².
      const int cb = m.reference.tile_column_begin, ce = m.reference.tile_column_end;
      const MergedStrip ref =
          merged_strip(cap, m, m.reference_rows, cb, ce, 1, options, white_levels, &cache);
      const Eigen::Vector3d to_light = geometry::light_position_mm(light) - m.reference.tile_centre_mm;
      const double d2 = to_light.squaredNorm();
      const double cos_t = m.reference.tile_normal.dot(to_light.normalized());
      const double e_tile = cos_t > 0.0 ? cos_t / d2 : 0.0;
      std::vector<double> mean(channels, 0.0), var(channels, 0.0);
      bool saturated = false, under = false;
      const std::size_t nt = ref.profile.size();
      for (std::size_t i = 0; i < nt; ++i) {
        saturated = saturated || any_flag(ref.profile, i, imaging::kStripSaturated | imaging::kStripNoData);
        under = under || any_flag(ref.profile, i, imaging::kStripUnderexposed);
        for (std::size_t c = 0; c < channels; ++c) {
          mean[c] += ref.profile.at(i, static_cast<int>(c)) / static_cast<double>(nt);
          const double e = noise_error(ref.profile, i, static_cast<int>(c));
          var[c] += e * e / static_cast<double>(nt * nt);
        }
      }
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < channels; ++c) {
          ref_value[i * channels + c] = mean[c];
          ref_error[i * channels + c] = std::sqrt(var[c]);
        }
        ref_irr[i] = e_tile;
        ref_saturated[i] = saturated;
        ref_under[i] = under;
        ref_bad[i] = !(e_tile > 0.0);
      }
    }

    // Geometric uncertainty (only when the manifest states it).
    // GUM first-order propagation (geometry module); the half angle's budget is the mean of the
    // in-plane budgets per input, so correlated shifts of θ_i and θ_r are kept.
    std::vector<geometry::AngleUncertainty> au;
    std::vector<double> u_half_deg(n, 0.0);
    if (m.uncertainty.stated) {
      au = geometry::gum_angle_uncertainty(m.setup, m.uncertainty.sigmas, light_index, gs.column, gs.row_px);
      for (std::size_t i = 0; i < n; ++i) {
        double s2 = 0.0;
        for (std::size_t k = 0;
             k < au[i].budget_inplane_i_deg.size() && k < au[i].budget_inplane_r_deg.size(); ++k) {
          const double b = 0.5 * (au[i].budget_inplane_i_deg[k] + au[i].budget_inplane_r_deg[k]);
          s2 += b * b;
        }
        u_half_deg[i] = au[i].valid ? std::sqrt(s2) : 0.0;
      }
    }
    // The usable region of the centre row for every light (geometry module): seen, lit with
    // θ ≤ max_angle_deg and evenly lit.
    geometry::UsableOptions uo;
    uo.min_cos_theta = std::cos(deg_to_rad(m.max_angle_deg));
    const auto usable = geometry::usable_region(geometry::row_geometry(m.setup, gs.row_px, columns), uo);

    std::vector<Sample> light_samples;  // this light's samples, appended once u_β is complete
    std::size_t saturated_columns = 0, lit_columns = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!gs.hit[i]) continue;  // the ray misses the cylinder: nothing measured
      const Eigen::Vector3d& l = gs.l[i];
      const Eigen::Vector3d& v = gs.v[i];
      Sample& s = light_samples.emplace_back();
      s.light_id = cap.id;
      s.theta_l_deg = light.theta_deg;
      s.column = gs.column[i];
      s.theta_s_deg = rad_to_deg(gs.theta_s_rad[i]);
      s.theta_i_deg = rad_to_deg(std::acos(std::clamp(l.z(), -1.0, 1.0)));
      s.phi_i_deg = rad_to_deg(std::atan2(l.y(), l.x()));
      s.theta_r_deg = rad_to_deg(std::acos(std::clamp(v.z(), -1.0, 1.0)));
      s.phi_r_deg = rad_to_deg(std::atan2(v.y(), v.x()));
      s.inplane_i_deg = rad_to_deg(std::atan2(l.x(), l.z()));
      s.inplane_r_deg = rad_to_deg(std::atan2(v.x(), v.z()));
      s.lx = l.x();
      s.ly = l.y();
      s.lz = l.z();
      s.vx = v.x();
      s.vy = v.y();
      s.vz = v.z();
      s.image_row = static_cast<int>(std::lround(std::floor(gs.row_px)));
      const bool has_u = m.uncertainty.stated && au[i].valid;
      s.u_inplane_i_deg = has_u ? au[i].u_inplane_i_deg : 0.0;
      s.u_inplane_r_deg = has_u ? au[i].u_inplane_r_deg : 0.0;
      s.u_theta_s_deg = has_u ? au[i].u_theta_s_deg : 0.0;

      std::uint32_t flags = 0;
      const bool usable_geometry = gs.lit[i] && gs.seen[i] && !ref_bad[i] && gs.irradiance_rel[i] > 0.0 &&
                                   s.theta_i_deg <= m.max_angle_deg && s.theta_r_deg <= m.max_angle_deg;
      if (!usable_geometry || !usable.usable[i]) flags |= kFlagOutsideUsable;
      if (gs.lit[i] && gs.seen[i]) ++lit_columns;
      const bool sat =
          any_flag(sample.profile, i, imaging::kStripSaturated | imaging::kStripNoData) || ref_saturated[i];
      if (sat) flags |= kFlagSaturated;
      if (sat && gs.lit[i] && gs.seen[i]) ++saturated_columns;
      if (any_flag(sample.profile, i, imaging::kStripUnderexposed) || ref_under[i])
        flags |= kFlagUnderexposed;
      s.flags = flags;

      const double e_ratio =
          m.irradiance_correction && gs.irradiance_rel[i] > 0.0 ? ref_irr[i] / gs.irradiance_rel[i] : 1.0;
      s.beta.assign(channels, 0.0);
      s.u_beta.assign(channels, 0.0);
      for (std::size_t c = 0; c < channels; ++c) {
        const double ls = sample.profile.at(i, static_cast<int>(c));
        const double ss = noise_error(sample.profile, i, static_cast<int>(c));
        const double lr = ref_value[i * channels + c];
        const double sr = ref_error[i * channels + c];
        const double k = ref_factor[c] * e_ratio;
        // [PaperVI, Eq 2–3]: β = (L_sample / L_reference) · β_reference.
        const double beta = k * ls / lr;
        // First-order propagation of the two strip means' standard errors ([JCGM100:2008, Eq 10]).
        const double ub = k * std::sqrt(ss * ss / (lr * lr) + ls * ls * sr * sr / (lr * lr * lr * lr));
        if (std::isfinite(beta) && std::isfinite(ub) && lr > 0.0) {
          s.beta[c] = beta * scale;
          s.u_beta[c] = ub * scale;
        } else {
          s.flags |= kFlagOutsideUsable;
        }
      }
    }
    const auto region_text = [&](const RowBand& rows) {
      return "rows [" + std::to_string(rows.begin) + ", " + std::to_string(rows.end) + ") × columns [" +
             std::to_string(m.column_begin) + ", " + std::to_string(m.column_end) + ")";
    };
    if (light_samples.empty())
      throw InputError(m.path.string(), 0, "regions.sample_rows",
                       "the sample strip (" + region_text(m.sample_rows) +
                           ") is off the cylinder: the setup (" + m.setup_source +
                           ") puts none of its pixels on the cylinder's image; check the rows and the setup");
    if (m.reference.kind == ReferenceKind::kWhiteOnCylinder &&
        std::find(ref_bad.begin(), ref_bad.end(), std::uint8_t{0}) == ref_bad.end()) {
      bool ref_on_cylinder = false;
      geometry::RowGeometryBuilder builder(m.setup);
      const double centre = 0.5 * (m.reference_rows.begin + m.reference_rows.end - 1);
      for (std::uint8_t hit : builder.row(centre, columns).hit) ref_on_cylinder = ref_on_cylinder || hit;
      if (!ref_on_cylinder)
        throw InputError(
            m.path.string(), 0, "regions.reference_rows",
            "the reference strip (" + region_text(m.reference_rows) + ") is off the cylinder: the setup (" +
                m.setup_source +
                ") puts none of its pixels on the cylinder's image; check the rows and the setup");
    }
    if (lit_columns == 0)
      throw ComputeError("extract: light '" + cap.id + "' (theta_deg = " + format_number(light.theta_deg) +
                         " in " + m.setup_source +
                         ") lights none of the sample strip's columns the camera sees (it is behind the "
                         "cylinder): none of its samples could be measured");
    if (lit_columns > 0 && saturated_columns == lit_columns)
      throw InputError(
          cap.images.front().file.string(), 0, "lights[" + cap.id + "].images",
          "every lit column of the sample or reference strip is saturated in every exposure of light '" +
              cap.id + "': add shorter exposures");

    // The geometric part of u_β: the lobe's slope along the curve, dβ/dh from neighbouring
    // columns (central differences), times u(h), the half angle's uncertainty.
    if (m.uncertainty.stated) {
      std::vector<double> h;
      for (const Sample& s : light_samples) h.push_back(0.5 * (s.inplane_i_deg + s.inplane_r_deg));
      std::vector<double> uh;
      for (std::size_t i = 0; i < n; ++i)
        if (gs.hit[i]) uh.push_back(u_half_deg[i]);
      const std::size_t nn = light_samples.size();
      for (std::size_t j = 0; j < nn && nn >= 2; ++j) {
        const std::size_t a = j == 0 ? 0 : j - 1, b = j + 1 == nn ? nn - 1 : j + 1;
        const double dh = h[b] - h[a];
        if (!(std::abs(dh) > 0.0)) continue;
        for (std::size_t c = 0; c < channels; ++c) {
          const double slope = (light_samples[b].beta[c] - light_samples[a].beta[c]) / dh;
          const double ug = slope * uh[j];
          double& ub = light_samples[j].u_beta[c];
          ub = std::sqrt(ub * ub + ug * ug);
        }
      }
    }
    const std::size_t usable_count = static_cast<std::size_t>(std::count_if(
        light_samples.begin(), light_samples.end(), [](const Sample& s) { return s.flags == 0; }));
    if (usable_count < static_cast<std::size_t>(min_usable)) {
      std::size_t n_sat = 0, n_under = 0, n_out = 0;
      for (const Sample& s : light_samples) {
        n_sat += (s.flags & kFlagSaturated) != 0;
        n_under += (s.flags & kFlagUnderexposed) != 0;
        n_out += (s.flags & kFlagOutsideUsable) != 0;
      }
      throw InputError(m.path.string(), 0, "min_usable_samples",
                       "light '" + cap.id + "' gives " + std::to_string(usable_count) +
                           " usable samples, fewer than the minimum " + std::to_string(min_usable) + " (of " +
                           std::to_string(light_samples.size()) + " columns on the cylinder in " +
                           region_text(m.sample_rows) + ": " + std::to_string(n_sat) + " saturated, " +
                           std::to_string(n_under) + " underexposed, " + std::to_string(n_out) +
                           " outside the usable region); check the strips' rows and columns and the "
                           "exposures, or lower min_usable_samples (extract --min-usable-samples)");
    }
    for (const Sample& s : light_samples) t.append(s);
    for (const auto& im : cap.images) cache.drop(im.file);  // its dark frames serve other lights
    ++done;
    if (options.progress) options.progress(done, m.lights.size());
  }

  check_strips_not_swapped(m, strip_rows);
  measure::require_geometry(m, check_geometry(m, strip_rows, options.geometry_check));
  t.validate("extract " + m.path.string());

  if (summary) {
    *summary = {};
    summary->samples = t.size();
    for (auto f : t.flags) {
      if (f == 0) ++summary->usable;
      if (f & kFlagSaturated) ++summary->saturated;
      if (f & kFlagUnderexposed) ++summary->underexposed;
      if (f & kFlagOutsideUsable) ++summary->outside;
    }
  }

  // Metadata for the sidecar.
  nlohmann::json refj{{"type", std::string(enum_name(m.reference.kind))},
                      {"radiance_factor", m.reference.radiance_factor},
                      {"radiance_factor_source", m.reference.radiance_factor_source}};
  if (m.reference.kind == ReferenceKind::kFlatTile) {
    refj["centre_mm"] = {m.reference.tile_centre_mm.x(), m.reference.tile_centre_mm.y(),
                         m.reference.tile_centre_mm.z()};
    refj["normal"] = {m.reference.tile_normal.x(), m.reference.tile_normal.y(), m.reference.tile_normal.z()};
    refj["columns"] = {m.reference.tile_column_begin, m.reference.tile_column_end};
  }
  t.metadata["setup"] = geometry::to_toml(m.setup);
  t.metadata["capture"] = {
      {"manifest", m.path.string()},
      {"camera", m.camera_spec},
      {"light_spd", m.light_spd_spec},
      {"sample_rows", {m.sample_rows.begin, m.sample_rows.end}},
      {"reference_rows", {m.reference_rows.begin, m.reference_rows.end}},
      {"columns", {m.column_begin, m.column_end}},
      {"column_stride", stride},
      {"row_average", imaging::to_string(m.row_average)},
      {"angle_rows", std::string(enum_name(m.angle_rows))},
      {"max_angle_deg", m.max_angle_deg},
      {"irradiance_correction", m.irradiance_correction},
      {"reference", refj},
      {"sensor", {{"gain_e_per_dn", m.sensor.gain_e_per_dn}, {"read_noise_dn", m.sensor.read_noise_dn}}},
      {"geometric_uncertainty",
       m.uncertainty.stated ? nlohmann::json(m.uncertainty.source) : nlohmann::json(nullptr)},
  };
  t.metadata["u_beta_includes_geometry"] = m.uncertainty.stated;
  t.metadata["u_beta"] =
      m.uncertainty.stated ? "image noise (sample and reference strips) and geometry (slope × u(half angle))"
                           : "image noise of the sample and reference strips";
  Provenance p;
  p.command = "photogonio::measure::extract";
  p.inputs = m.input_files();
  p.options = {{"column_stride", stride}, {"quantity", options.quantity}};
  t.metadata["provenance"] = provenance_json(p);
  return t;
}

}  // namespace photogonio::measure
