#pragma once
// `photogonio capture check MANIFEST.toml [--refine-setup]`: the geometry check of a capture
// (geometry_check.h) on every light's merged strip rows and, on request, the setup refined from
// the pictures (refine_setup.h; with the angular ruler's ticks from the first light's merged
// ruler band when the manifest has a [ruler] table) written as SETUP.refined.toml beside the manifest, whose
// `setup =` line is then pointed at it (the previous value kept in a comment on that line).
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "photogonio/measure/geometry_check.h"
#include "photogonio/measure/refine_setup.h"

namespace photogonio::measure {

struct CaptureCheckOptions {
  GeometryCheckOptions geometry;
  bool refine_setup = false;
  bool force = false;   // replace an existing SETUP.refined.toml
  std::string command;  // recorded in the refined setup's comments
  int chunk_rows = 256;
};

struct CaptureCheckResult {
  GeometryCheck check;  // with the manifest's setup
  std::optional<SetupRefinement> refinement;
  std::optional<GeometryCheck> refined_check;  // with the refined setup
  std::filesystem::path refined_setup;         // written (empty: none)
  bool manifest_rewritten = false;
  std::string text;  // what happened, for the terminal
  nlohmann::json json;
};

// Without refine_setup: reads, checks and returns (the caller reports a failed check, e.g. by
// require_geometry). With it: a failed refinement (the refined setup still fails the check) is
// an InputError and nothing is written.
CaptureCheckResult capture_check(const std::filesystem::path& manifest, const CaptureCheckOptions& options);

// The manifest text with its top-level `setup = "…"` line pointing at `new_setup` (relative to
// the manifest's folder) and the old value in a comment; nullopt when there is no such line
// (an inline [setup] table).
std::optional<std::string> point_manifest_setup(const std::string& manifest_text,
                                                const std::string& new_setup, const std::string& note);

}  // namespace photogonio::measure
