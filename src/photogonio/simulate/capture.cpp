#include "photogonio/simulate/capture.h"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "photogonio/colour/illuminant.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/core/version.h"
#include "photogonio/geometry/batch_geometry.h"
#include "photogonio/geometry/camera_model.h"
#include "photogonio/geometry/pixel_geometry.h"
#include "photogonio/imaging/image.h"
#include "photogonio/imaging/image_io.h"

namespace photogonio::simulate {
namespace fs = std::filesystem;
namespace {

std::string exposure_tag(double t) { return format_number(t); }

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The tile's pixel box and plane.
struct TileGeometry {
  int col_begin = 0, col_end = 0, row_begin = 0, row_end = 0;
  Eigen::Vector3d centre_mm, normal;
  double reflectance = 0.0;
};

std::optional<Eigen::Vector3d> ray_plane(const geometry::CameraModel& cam, double col, double row,
                                         const Eigen::Vector3d& p0, const Eigen::Vector3d& n) {
  const Eigen::Vector3d d = cam.ray_world(col, row);
  const double den = d.dot(n);
  if (std::abs(den) < 1e-12) return std::nullopt;
  const double s = (p0 - cam.centre_mm()).dot(n) / den;
  if (!(s > 0.0)) return std::nullopt;
  return cam.centre_mm() + s * d;
}

// The ruler strip's rows and its pixel-area mean reflectance (row k: image row rows.begin + k).
struct RulerBand {
  measure::RowBand rows;
  Eigen::ArrayXXd reflectance;
  bool contains(int row) const { return row >= rows.begin && row < rows.end; }
};

// Signal rates (e⁻/s) of every pixel of one light: rows × width × channels.
std::vector<double> render_rates(const CaptureSpec& spec, const CameraView& view, int light_index,
                                 int boundary_row, const std::vector<double>& reference_k,
                                 const std::optional<TileGeometry>& tile,
                                 const std::optional<RulerBand>& ruler) {
  const auto& cam = spec.setup.camera;
  const int w = cam.width_px, h = cam.height_px;
  const std::size_t nch = view.channels().size();
  std::vector<double> rates(static_cast<std::size_t>(w) * h * nch, 0.0);
  const auto& light = spec.setup.lights[static_cast<std::size_t>(light_index)];
  const double d2 = light.distance_mm * light.distance_mm;
  const double rate0 = spec.white_rate_full_wells_per_s * spec.sensor.full_well_e * d2;
  tbb::enumerable_thread_specific<geometry::RowGeometryBuilder> builders(
      [&] { return geometry::RowGeometryBuilder(spec.setup); });
  tbb::parallel_for(0, h, [&](int row) {
    const auto& g = builders.local().row(row);
    const auto& pl = g.light[static_cast<std::size_t>(light_index)];
    std::vector<std::size_t> idx;
    for (std::size_t k = 0; k < g.size(); ++k)
      if (g.hit[k] && pl.lit[k] && g.vz[k] > 0.0 && pl.irradiance_rel[k] > 0.0) idx.push_back(k);
    if (idx.empty()) return;
    Eigen::ArrayXXd beta;
    if (ruler && ruler->contains(row)) {
      // A neutral print: the same radiance factor in every channel.
      beta.resize(static_cast<Eigen::Index>(idx.size()), static_cast<Eigen::Index>(nch));
      for (std::size_t j = 0; j < idx.size(); ++j)
        beta.row(static_cast<Eigen::Index>(j))
            .setConstant(ruler->reflectance(row - ruler->rows.begin, g.column[idx[j]]));
    } else if (row < boundary_row) {
      brdf::DirectionBatch b;
      b.resize(idx.size());
      for (std::size_t j = 0; j < idx.size(); ++j) {
        const std::size_t k = idx[j];
        b.set(j, Eigen::Vector3d(pl.lx[k], pl.ly[k], pl.lz[k]), Eigen::Vector3d(g.vx[k], g.vy[k], g.vz[k]));
      }
      view.radiance_factor(b, beta);
    } else {
      beta.resize(static_cast<Eigen::Index>(idx.size()), static_cast<Eigen::Index>(nch));
      for (std::size_t c = 0; c < nch; ++c)
        beta.col(static_cast<Eigen::Index>(c)).setConstant(reference_k[c]);
    }
    for (std::size_t j = 0; j < idx.size(); ++j) {
      const std::size_t k = idx[j];
      const int col = g.column[k];
      for (std::size_t c = 0; c < nch; ++c)
        rates[(static_cast<std::size_t>(row) * w + col) * nch + c] =
            rate0 * pl.irradiance_rel[k] * beta(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(c)) *
            view.white_signal()[c];
    }
  });
  if (tile) {
    // The tile hides the cylinder in its box: a Lambertian plane, E = cos(n, L − P) / |L − P|².
    const geometry::CameraModel cm(spec.setup.camera);
    const Eigen::Vector3d lp = geometry::light_position_mm(light);
    for (int row = tile->row_begin; row < tile->row_end; ++row)
      for (int col = tile->col_begin; col < tile->col_end; ++col) {
        const auto p = ray_plane(cm, col, row, tile->centre_mm, tile->normal);
        double e = 0.0;
        if (p) {
          const Eigen::Vector3d to_l = lp - *p;
          const double cos_t = tile->normal.dot(to_l.normalized());
          e = cos_t > 0.0 ? cos_t / to_l.squaredNorm() : 0.0;
        }
        for (std::size_t c = 0; c < nch; ++c)
          rates[(static_cast<std::size_t>(row) * w + col) * nch + c] =
              rate0 * e * tile->reflectance * view.white_signal()[c];
      }
  }
  return rates;
}

imaging::Image make_image(const CaptureSpec& spec, const std::vector<std::string>& channels,
                          double exposure_s) {
  const auto& cam = spec.setup.camera;
  imaging::Image im(cam.width_px, cam.height_px, static_cast<int>(channels.size()));
  im.meta.exposure_s = exposure_s;
  im.meta.iso = 100.0;
  im.meta.black_level_dn = spec.sensor.black_level_dn;
  im.meta.white_level_dn = spec.sensor.white_level_dn();
  im.meta.channel_names = channels;
  im.meta.source = "simulate";
  return im;
}

std::mt19937_64 image_rng(std::uint64_t seed, int light, int exposure, int kind) {
  std::seed_seq s{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                  static_cast<std::uint32_t>(light + 1), static_cast<std::uint32_t>(exposure + 1),
                  static_cast<std::uint32_t>(kind)};
  return std::mt19937_64(s);
}

}  // namespace

colour::Spectrum default_reference_factor() {
  colour::Spectrum s;
  for (double l = 380.0; l <= 780.0; l += 10.0) {
    s.wavelength_nm.push_back(l);
    s.value.push_back(0.87 + 0.03 / (1.0 + std::exp(-(l - 480.0) / 40.0)));
  }
  return s;
}

std::vector<double> expected_signal_e_per_s(const CaptureSpec& spec, const CameraView& view, int light_index,
                                            double column_px, double row_px) {
  const auto g = geometry::row_geometry(spec.setup, row_px,
                                        {static_cast<int>(column_px), static_cast<int>(column_px) + 1, 1});
  const auto& pl = g.light[static_cast<std::size_t>(light_index)];
  std::vector<double> out(view.channels().size(), 0.0);
  if (g.size() == 0 || !g.hit[0] || !pl.lit[0] || !(g.vz[0] > 0.0)) return out;
  const auto& light = spec.setup.lights[static_cast<std::size_t>(light_index)];
  const Eigen::ArrayXd beta = view.radiance_factor_one(Eigen::Vector3d(pl.lx[0], pl.ly[0], pl.lz[0]),
                                                       Eigen::Vector3d(g.vx[0], g.vy[0], g.vz[0]));
  for (std::size_t c = 0; c < out.size(); ++c)
    out[c] = spec.white_rate_full_wells_per_s * spec.sensor.full_well_e * light.distance_mm *
             light.distance_mm * pl.irradiance_rel[0] * beta[static_cast<Eigen::Index>(c)] *
             view.white_signal()[c];
  return out;
}

CaptureResult simulate_capture(const CaptureSpec& spec, const fs::path& dir) {
  if (!spec.material) throw std::invalid_argument("simulate_capture: no material");
  if (spec.exposures_s.empty()) throw InputError("--exposures", 0, "", "give at least one exposure time");
  for (double t : spec.exposures_s)
    if (!(t > 0.0) || !std::isfinite(t))
      throw InputError("--exposures", 0, "", "exposure times must be positive seconds");
  for (std::size_t k = 0; k < spec.exposures_s.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (exposure_tag(spec.exposures_s[j]) == exposure_tag(spec.exposures_s[k]))
        throw InputError("--exposures", 0, "",
                         format_number(spec.exposures_s[k]) + " s is given twice (one image per exposure)");
  if (spec.setup.lights.empty()) throw InputError("--lights", 0, "", "give at least one light");
  for (std::size_t k = 0; k < spec.setup.lights.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (spec.setup.lights[j].id == spec.setup.lights[k].id)
        throw InputError("--lights", 0, "",
                         "the light '" + spec.setup.lights[k].id +
                             "' is given twice (two lights at one angle would be one capture)");
  if (spec.sensor.bits != 14 && spec.sensor.bits != 16)
    throw InputError("sensor", 0, "bits", "must be 14 or 16");

  const colour::Spectrum spd = colour::illuminant_from_spec(spec.light_spd_spec);
  const CameraView view(*spec.material, spec.camera, spd);
  const auto& channels = view.channels();
  const auto& cam = spec.setup.camera;

  // The reference sheet per channel: [PaperVI, Eq 4–5] for a spectral view.
  const colour::Spectrum ref_spectrum =
      spec.reference_factor.empty() ? default_reference_factor() : spec.reference_factor;
  std::vector<double> ref_k;
  if (spec.material->spectral()) {
    ref_k = view.channel_factor(ref_spectrum);
  } else {
    ref_k.assign(channels.size(), ref_spectrum.at(560.0));
  }

  // Regions: the sample above the optical centre's row, the reference below.
  const int boundary = static_cast<int>(std::ceil(cam.principal_y_px));
  CaptureResult result;
  result.sample_rows = spec.sample_rows;
  result.reference_rows = spec.reference_rows;
  if (result.sample_rows.end == 0) result.sample_rows = {boundary - 7, boundary - 2};
  if (result.reference_rows.end == 0) result.reference_rows = {boundary + 2, boundary + 7};
  if (result.sample_rows.begin < 0 || result.reference_rows.end > cam.height_px ||
      result.sample_rows.end > boundary || result.reference_rows.begin < boundary)
    throw InputError(
        "--setup", 0, "camera.height_px",
        "the sensor is too small for the sample and reference strips (needs 9 rows either side of the "
        "optical centre)");
  result.reference_channel_factor = ref_k;
  std::optional<TileGeometry> tile;
  if (spec.flat_tile) {
    TileGeometry tg;
    const int cc = static_cast<int>(std::floor(cam.principal_x_px + 0.5));
    tg.col_begin = cc - spec.flat_tile->half_width_px;
    tg.col_end = cc + spec.flat_tile->half_width_px + 1;
    tg.row_begin = result.reference_rows.begin;
    tg.row_end = result.reference_rows.end;
    if (tg.col_begin < 0 || tg.col_end > cam.width_px)
      throw InputError("flat tile", 0, "half_width_px", "wider than the image");
    tg.normal = spec.flat_tile->normal.normalized();
    tg.reflectance = spec.flat_tile->reflectance;
    const geometry::CameraModel cm(cam);
    const Eigen::Vector3d p0(0.0, 0.0, spec.setup.cylinder.radius_mm + spec.flat_tile->offset_mm);
    const auto c = ray_plane(cm, 0.5 * (tg.col_begin + tg.col_end - 1), 0.5 * (tg.row_begin + tg.row_end - 1),
                             p0, tg.normal);
    if (!c) throw InputError("flat tile", 0, "normal", "the tile's plane is not in front of the camera");
    tg.centre_mm = *c;
    tile = tg;
  }
  std::optional<RulerBand> ruler;
  if (spec.ruler) {
    validate_ruler(spec.ruler->ruler);
    if (spec.ruler->supersample < 1 || spec.ruler->supersample > 16)
      throw InputError("ruler", 0, "supersample", "must be in [1, 16]");
    RulerBand rb;
    rb.rows = ruler_rows(*spec.ruler, result.sample_rows, result.reference_rows, cam.height_px);
    rb.reflectance = ruler_reflectance_band(spec.setup, *spec.ruler, rb.rows);
    result.ruler_rows = rb.rows;
    ruler = std::move(rb);
  }

  // Dark frames: one set per exposure time, shared by every light (a lens-cap image).
  std::vector<std::vector<std::string>> dark_names(spec.exposures_s.size());
  for (std::size_t e = 0; e < spec.exposures_s.size(); ++e) {
    const double t = spec.exposures_s[e];
    for (int k = 0; k < spec.dark_frames; ++k) {
      auto rng = image_rng(spec.seed, -1, static_cast<int>(e), 100 + k);
      imaging::Image im = make_image(spec, channels, t);
      for (auto& v : im.data)
        v = static_cast<float>(spec.sensor.dark_dn(t, rng) - spec.sensor.black_level_dn);
      const std::string name =
          "dark_" + exposure_tag(t) + "s" + (spec.dark_frames > 1 ? "_" + std::to_string(k) : "") + ".tif";
      imaging::write_tiff16(dir / name, im);
      dark_names[e].push_back(name);
    }
  }

  // Images.
  std::ostringstream lights_toml;
  for (std::size_t li = 0; li < spec.setup.lights.size(); ++li) {
    const auto& light = spec.setup.lights[li];
    const auto rates = render_rates(spec, view, static_cast<int>(li), boundary, ref_k, tile, ruler);
    lights_toml << "\n[[lights]]\nid = " << toml_string(light.id) << "\n";
    for (std::size_t e = 0; e < spec.exposures_s.size(); ++e) {
      const double t = spec.exposures_s[e];
      auto rng = image_rng(spec.seed, static_cast<int>(li), static_cast<int>(e), 0);
      imaging::Image im = make_image(spec, channels, t);
      for (std::size_t i = 0; i < im.data.size(); ++i)
        im.data[i] =
            static_cast<float>(spec.sensor.sample_dn(rates[i] * t, t, rng) - spec.sensor.black_level_dn);
      const std::string name = light.id + "_" + exposure_tag(t) + "s.tif";
      imaging::write_tiff16(dir / name, im);
      result.images.push_back(dir / name);
      lights_toml << "  [[lights.images]]\n  file = " << toml_string(name)
                  << "\n  exposure_s = " << format_number(t) << "\n  dark = [";
      for (std::size_t k = 0; k < dark_names[e].size(); ++k)
        lights_toml << (k ? ", " : "") << toml_string(dark_names[e][k]);
      lights_toml << "]\n";
    }
  }

  write_text_atomic(dir / "setup.toml", geometry::to_toml(spec.setup));

  std::ostringstream m;
  m << "# photogonio capture manifest, written by photogonio simulate (docs/measure.md)\n"
    << "format = \"photogonio-capture-1\"\n"
    << "setup = \"setup.toml\"\n"
    << "camera = "
    << toml_string(spec.camera.spec == "rgb" || spec.camera.spec == "generic"
                       ? spec.camera.spec
                       : fs::absolute(spec.camera.spec).string())
    << "\n"
    << "light_spd = "
    << toml_string(colour::parse_standard_illuminant(spec.light_spd_spec)
                       ? spec.light_spd_spec
                       : fs::absolute(spec.light_spd_spec).string())
    << "\n"
    << "column_stride = " << spec.column_stride << "\n"
    << "row_average = \"mean\"\n"
    << "angle_rows = \"strip-mean\"\n\n"
    << "[regions]\n"
    << "sample_rows = [" << result.sample_rows.begin << ", " << result.sample_rows.end << "]\n"
    << "reference_rows = [" << result.reference_rows.begin << ", " << result.reference_rows.end << "]\n\n";
  if (ruler) {
    const geometry::RulerSpec& r = spec.ruler->ruler;
    write_text_atomic(dir / "ruler_ticks.csv", ruler_ticks_csv(r));
    m << "[ruler]                           # for photogonio calibrate ruler (docs/simulate.md)\n"
      << "rows = [" << ruler->rows.begin << ", " << ruler->rows.end << "]\n"
      << "ticks = \"ruler_ticks.csv\"\n"
      << "tick_width_mm = " << format_number(r.tick_width_mm) << "\n"
      << "paper_reflectance = " << format_number(r.paper_reflectance) << "\n"
      << "ink_reflectance = " << format_number(r.ink_reflectance) << "\n\n";
  }
  m << "[reference]\n";
  if (tile) {
    m << "type = \"flat-tile\"\nradiance_factor = " << format_number(tile->reflectance) << "\n"
      << "centre_mm = [" << format_number(tile->centre_mm.x()) << ", " << format_number(tile->centre_mm.y())
      << ", " << format_number(tile->centre_mm.z()) << "]\n"
      << "normal = [" << format_number(tile->normal.x()) << ", " << format_number(tile->normal.y()) << ", "
      << format_number(tile->normal.z()) << "]\n"
      << "columns = [" << tile->col_begin << ", " << tile->col_end << "]\n\n";
  } else {
    m << "type = \"white-on-cylinder\"\n"
      << "radiance_factor = [";
    for (std::size_t c = 0; c < ref_k.size(); ++c) m << (c ? ", " : "") << format_number(ref_k[c]);
    m << "]\n\n";
  }
  m

      << "[sensor]\n"
      << "gain_e_per_dn = " << format_number(spec.sensor.gain_e_per_dn()) << "\n"
      << "read_noise_dn = " << format_number(spec.sensor.effective_read_noise_dn(spec.dark_frames)) << "\n"
      << "saturation_fraction = 0.98\n"
      << "underexposed_dn = 16\n"
      << lights_toml.str();
  const std::string text = m.str();
  result.manifest = dir / "manifest.toml";
  write_text_atomic(result.manifest, text);

  nlohmann::json sim{{"material", spec.material->to_json()},
                     {"material_spec", spec.material_spec},
                     {"camera", spec.camera.spec},
                     {"channels", channels},
                     {"light_spd", spec.light_spd_spec},
                     {"exposures_s", spec.exposures_s},
                     {"seed", spec.seed},
                     {"white_rate_full_wells_per_s", spec.white_rate_full_wells_per_s},
                     {"reference_channel_factor", ref_k},
                     {"sensor",
                      {{"noise", spec.sensor.noise ? "default" : "none"},
                       {"full_well_e", spec.sensor.full_well_e},
                       {"bits", spec.sensor.bits},
                       {"read_noise_dn", spec.sensor.read_noise_dn},
                       {"dark_current_e_per_s", spec.sensor.dark_current_e_per_s},
                       {"black_level_dn", spec.sensor.black_level_dn},
                       {"gain_e_per_dn", spec.sensor.gain_e_per_dn()}}},
                     {"software", {{"name", "photogonio"}, {"version", kVersion}}},
                     {"provenance", spec.provenance}};
  if (ruler) {
    const geometry::RulerSpec& r = spec.ruler->ruler;
    sim["ruler"] = {{"rows", {ruler->rows.begin, ruler->rows.end}},
                    {"tick_theta_s_deg", r.tick_theta_s_deg},
                    {"tick_width_mm", r.tick_width_mm},
                    {"paper_reflectance", r.paper_reflectance},
                    {"ink_reflectance", r.ink_reflectance},
                    {"supersample", spec.ruler->supersample}};
  }
  write_json_atomic(dir / "simulation.json", sim);
  return result;
}

}  // namespace photogonio::simulate
