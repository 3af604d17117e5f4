#include "photogonio/brdf/registry.h"

#include "photogonio/brdf/models.h"
#include "photogonio/core/error.h"
#include "photogonio/core/provenance.h"

namespace photogonio::brdf {

const std::vector<ModelInfo>& registered_models() {
  static const std::vector<ModelInfo> models{
      detail::lambert_info(),
      detail::phong_info(),
      detail::phong_colour_info(),
      detail::phong_mono_info(),
      detail::modified_phong_info(),
      detail::blinn_phong_info(),
      detail::ward_info(),
      detail::lafortune_info(),
      detail::cook_torrance_info(),
      detail::abc_info(),
      detail::ggx_info(),
      detail::merl_info(),
      detail::thin_film_info(),
  };
  return models;
}

const ModelInfo* find_model_info(const std::string& name) {
  for (const auto& info : registered_models())
    if (info.name == name) return &info;
  return nullptr;
}

std::unique_ptr<Model> make_model(const nlohmann::json& description, const std::string& source) {
  if (!description.is_object()) throw InputError(source, 0, "", "a model description must be a JSON object");
  if (!description.contains("model") || !description["model"].is_string())
    throw InputError(source, 0, "model", "missing: the model name (see `photogonio brdf list`)");
  const auto name = description["model"].get<std::string>();
  std::string known;
  for (const auto& info : registered_models()) {
    if (info.name == name) return info.factory(description, source);
    known += (known.empty() ? "" : ", ") + info.name;
  }
  throw InputError(source, 0, "model", "unknown model '" + name + "'; known models: " + known);
}

std::unique_ptr<Model> load_model(const std::string& path) { return load_model(path, "", ""); }

namespace {

// A MODEL.json's description (a FitResult JSON holds it in its "model" member).
nlohmann::json read_model_description(const std::string& path) {
  auto j = read_json_file(path);
  if (j.is_object() && j.contains("model") && j["model"].is_object()) j = j["model"];
  return j;
}

bool names_per_wavelength_model(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("model") || !j["model"].is_string()) return false;
  const auto* info = find_model_info(j["model"].get<std::string>());
  return info && info->per_wavelength;
}

}  // namespace

std::unique_ptr<Model> load_model_seen_by(const std::string& path, const std::string& camera,
                                          const std::string& spd) {
  auto j = read_model_description(path);
  if (names_per_wavelength_model(j)) {
    if (!camera.empty()) j["camera"] = camera;
    if (!spd.empty()) j["spd"] = spd;
  }
  return make_model(j, path);
}

std::unique_ptr<Model> load_model(const std::string& path, const std::string& camera,
                                  const std::string& spd) {
  auto j = read_model_description(path);
  if (!camera.empty() || !spd.empty()) {
    const bool per_wavelength = names_per_wavelength_model(j);
    if (!per_wavelength)
      throw InputError(
          path, 0, "model",
          "--camera and --spd apply to a model defined per wavelength (thin-film), not to this one");
    if (!camera.empty()) j["camera"] = camera;
    if (!spd.empty()) j["spd"] = spd;
  }
  return make_model(j, path);
}

}  // namespace photogonio::brdf
