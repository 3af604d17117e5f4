#include "photogonio/simulate/ruler_strip.h"

#include <algorithm>
#include <cmath>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"

namespace photogonio::simulate {

geometry::RulerSpec RulerStripSpec::default_ruler() {
  geometry::RulerSpec r;
  for (int t = -80; t <= 80; t += 10) r.tick_theta_s_deg.push_back(t);
  return r;
}

namespace {

std::string band_text(const measure::RowBand& b) {
  return "[" + std::to_string(b.begin) + ", " + std::to_string(b.end) + ")";
}

bool overlaps(const measure::RowBand& a, const measure::RowBand& b) {
  return a.begin < b.end && b.begin < a.end;
}

}  // namespace

measure::RowBand ruler_rows(const RulerStripSpec& spec, const measure::RowBand& sample_rows,
                            const measure::RowBand& reference_rows, int height_px) {
  measure::RowBand rows = spec.rows;
  if (rows.end == 0) {
    rows.end = sample_rows.begin - kRulerGapRows;
    rows.begin = std::max(0, rows.end - kAutoRulerRows);
    if (rows.end - rows.begin < 4)
      throw InputError("--ruler-rows", 0, "",
                       "no room for a ruler strip above the sample strip " + band_text(sample_rows) +
                           " (needs " + std::to_string(kRulerGapRows + 4) +
                           " rows above it): give the rows, or a taller sensor");
  }
  if (rows.begin < 0 || rows.end <= rows.begin || rows.end > height_px)
    throw InputError("--ruler-rows", 0, "",
                     "rows " + band_text(rows) + " are not inside the image (height " +
                         std::to_string(height_px) + " rows)");
  if (overlaps(rows, sample_rows))
    throw InputError(
        "--ruler-rows", 0, "",
        "rows " + band_text(rows) + " overlap the sample strip's rows " + band_text(sample_rows));
  if (overlaps(rows, reference_rows))
    throw InputError(
        "--ruler-rows", 0, "",
        "rows " + band_text(rows) + " overlap the reference strip's rows " + band_text(reference_rows));
  return rows;
}

void validate_ruler(const geometry::RulerSpec& ruler) {
  if (ruler.tick_theta_s_deg.size() < 3)
    throw InputError("ruler", 0, "ticks", "at least 3 ticks are needed for a calibration");
  for (double t : ruler.tick_theta_s_deg)
    if (!std::isfinite(t) || std::abs(t) >= 90.0)
      throw InputError("ruler", 0, "ticks",
                       "a tick at " + format_number(t) + " deg cannot be seen (need |theta_S| < 90)");
  if (!(ruler.tick_width_mm > 0.0) || !std::isfinite(ruler.tick_width_mm))
    throw InputError("ruler", 0, "tick_width_mm", "must be a positive width in mm");
  if (!(ruler.ink_reflectance >= 0.0) || !(ruler.paper_reflectance <= 1.0) ||
      !(ruler.ink_reflectance < ruler.paper_reflectance))
    throw InputError("ruler", 0, "ink_reflectance",
                     "need 0 <= ink_reflectance < paper_reflectance <= 1 (dark ticks on white paper)");
}

Eigen::ArrayXXd ruler_reflectance_band(const geometry::Setup& setup, const RulerStripSpec& spec,
                                       const measure::RowBand& rows) {
  geometry::RulerImageOptions o;
  o.row_begin = rows.begin;
  o.row_end = rows.end;
  o.supersample = spec.supersample;
  o.blur_sigma_px = 0.0;
  o.noise_sd = 0.0;
  o.background = 0.0;
  return geometry::render_ruler_image(setup, spec.ruler, o);
}

std::string ruler_ticks_csv(const geometry::RulerSpec& ruler) {
  CsvWriter w({"theta_s_deg"});
  w.comment("printed ticks of the angular ruler (photogonio simulate --ruler): theta_S in degrees,");
  w.comment("tick width " + format_number(ruler.tick_width_mm) + " mm, paper " +
            format_number(ruler.paper_reflectance) + ", ink " + format_number(ruler.ink_reflectance));
  for (double t : ruler.tick_theta_s_deg) w.row({format_number(t)});
  return w.str();
}

}  // namespace photogonio::simulate
