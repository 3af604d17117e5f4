#pragma once
// From a capture to a SampleTable: per light, HDR-merge the bracket
// (dark frames subtracted), average the sample strip's and the reference strip's rows per
// column, and form the radiance factor against the reference white
//   β_k = (L_sample,k / L_reference,k) · β_reference,k · (E_reference / E_sample)
// ([PaperVI, Eq 2–3]; the irradiance ratio from the exact geometry, cos θ_i / d², is the
// flat-tile route's correction of [PaperIV, Eq 3] and ≈ 1 for a sheet on the cylinder).
// Each sample's l and v come from the geometry at its own strip rows.
#include <functional>
#include <string>

#include "photogonio/measure/geometry_check.h"
#include "photogonio/measure/manifest.h"
#include "photogonio/measure/sample_table.h"

namespace photogonio::measure {

struct ExtractOptions {
  // Column stride; 0 = the manifest's column_stride.
  int column_stride = 0;
  // "radiance_factor" (β, default) or "brdf" (f_r = β/π in 1/sr).
  std::string quantity = "radiance_factor";
  // A light with fewer usable samples (no flag) than this is an InputError; 0 = the manifest's
  // min_usable_samples (default kDefaultMinUsableSamples).
  int min_usable_samples = 0;
  // Rows read per band from the image files (bounded memory for large images).
  int chunk_rows = 256;
  // The geometry check and the swapped-strips check (geometry_check.h) on the merged strips;
  // a failed check is an InputError. tolerance_deg = 0 turns the geometry check off.
  GeometryCheckOptions geometry_check;
  // Called after each light with (lights done, lights in total).
  std::function<void(std::size_t, std::size_t)> progress;
};

// What extract() did, for the CLI's summary.
struct ExtractSummary {
  std::size_t samples = 0;
  std::size_t usable = 0;     // without flags
  std::size_t saturated = 0;  // flagged saturated
  std::size_t underexposed = 0;
  std::size_t outside = 0;  // flagged outside_usable
};

// Throws InputError for bad captures (unreadable or truncated images, sizes that do not match
// the setup or each other, strips outside the image or off the cylinder, a strip saturated in
// every exposure at every column, non-linear images without a response curve, a bracket mixing
// formats or bit depths, a light with fewer than min_usable_samples usable samples, swapped
// strips, a setup that fails the geometry check). The table's metadata holds the setup,
// channels, units and the manifest.
SampleTable extract(const Manifest& manifest, const ExtractOptions& options = {},
                    ExtractSummary* summary = nullptr);

}  // namespace photogonio::measure
