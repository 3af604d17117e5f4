#pragma once
// Models registered by name and built from their JSON description:
//   {"model": "ward", "channels": ["r","g","b"], "params": {"kd": [..], "alpha": 0.15}}
// A per-channel parameter is a list, a shared one a number; absent parameters take defaults.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "photogonio/brdf/model.h"

namespace photogonio::brdf {

// Builds a model from its description; `source` names the file or context for messages.
using ModelFactory =
    std::function<std::unique_ptr<Model>(const nlohmann::json& description, const std::string& source)>;

struct ModelInfo {
  std::string name;
  std::string summary;  // one line, with the source paper and equation
  ModelFactory factory;
  // Parameters that the automated fits (run, demo, study) tie, as (source, follower) pairs:
  // a cylinder capture sees only directions near the plane of incidence, where the follower is
  // not determined. Empty for most models.
  std::vector<std::pair<std::string, std::string>> in_plane_ties{};
  // Defined per wavelength and seen through a camera under a light: its description carries
  // "camera" and "spd" (a fit takes them from the samples' sidecar).
  bool per_wavelength = false;
};

// All registered models (the built-in list is in registry.cpp: one line per model file).
const std::vector<ModelInfo>& registered_models();
// The registered model called `name`, or nullptr.
const ModelInfo* find_model_info(const std::string& name);
// Builds from a description; InputError names the source and the bad field.
std::unique_ptr<Model> make_model(const nlohmann::json& description, const std::string& source = "model");
// Reads a MODEL.json (or a FitResult JSON, whose "model" member is used).
std::unique_ptr<Model> load_model(const std::string& path);
// The same with the camera ("generic" | SSF CSV) and light ("A" | … | SPD CSV) of a model defined
// per wavelength replaced when given (non-empty); InputError for any other model.
std::unique_ptr<Model> load_model(const std::string& path, const std::string& camera, const std::string& spd);
// The same, but the camera and light apply only to a model defined per wavelength and are ignored
// for any other (a renderer or simulator that sees every model through its own camera).
std::unique_ptr<Model> load_model_seen_by(const std::string& path, const std::string& camera,
                                          const std::string& spd);

}  // namespace photogonio::brdf
