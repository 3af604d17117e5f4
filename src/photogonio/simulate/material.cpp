#include "photogonio/simulate/material.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "photogonio/brdf/registry.h"
#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/simulate/spectral_material.h"

namespace photogonio::simulate {
namespace {

// A brdf::Model (analytic or a MERL table) as a channel material: β_c = π f_r,c.
class ModelMaterial : public Material {
 public:
  ModelMaterial(std::unique_ptr<brdf::Model> model, std::string description)
      : model_(std::move(model)), description_(std::move(description)) {}
  std::string name() const override { return model_->name(); }
  bool spectral() const override { return false; }
  std::vector<std::string> channels() const override { return model_->channels(); }
  void radiance_factor_channels(const brdf::DirectionBatch& dirs, Eigen::ArrayXXd& out) const override {
    out.resize(static_cast<Eigen::Index>(dirs.size()), static_cast<Eigen::Index>(model_->channel_count()));
    model_->eval(dirs, out);
    out *= kPi;
  }
  nlohmann::json to_json() const override {
    nlohmann::json j{{"material", "model"}, {"model", model_->to_json()}};
    if (!description_.empty()) j["source"] = description_;
    return j;
  }

 private:
  std::unique_ptr<brdf::Model> model_;
  std::string description_;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

}  // namespace

void Material::radiance_factor_spectral(const brdf::DirectionBatch&, const std::vector<double>&,
                                        Eigen::ArrayXXd&) const {
  throw ComputeError("material '" + name() + "' is not spectral: evaluate it per channel");
}

void Material::radiance_factor_channels(const brdf::DirectionBatch&, Eigen::ArrayXXd&) const {
  throw ComputeError("material '" + name() + "' is spectral: evaluate it on a wavelength grid");
}

std::unique_ptr<Material> make_model_material(std::unique_ptr<brdf::Model> model, std::string description) {
  return std::make_unique<ModelMaterial>(std::move(model), std::move(description));
}

std::unique_ptr<Material> make_material(const std::string& spec) { return make_material(spec, "rgb", ""); }

std::unique_ptr<Material> make_material(const std::string& spec, const std::string& camera_spec,
                                        const std::string& light_spd_spec) {
  const auto& names = builtin_material_names();
  if (std::find(names.begin(), names.end(), spec) != names.end())
    return std::make_unique<SpectralMaterial>(builtin_material_params(spec));
  if (ends_with(spec, ".json")) {
    if (!std::filesystem::exists(spec)) throw InputError(spec, 0, "--material", "no such model file");
    if (camera_spec == "rgb") return make_model_material(brdf::load_model(spec), spec);
    return make_model_material(brdf::load_model_seen_by(spec, camera_spec, light_spd_spec), spec);
  }
  if (ends_with(spec, ".binary")) {
    if (!std::filesystem::exists(spec)) throw InputError(spec, 0, "--material", "no such MERL file");
    return make_model_material(brdf::make_model({{"model", "merl"}, {"file", spec}}, spec), spec);
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--material", 0, "",
                   "'" + spec + "' is neither a built-in material (" + known +
                       ") nor a MODEL.json nor a MERL .binary file");
}

std::unique_ptr<Material> make_material_from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("material") || !j["material"].is_string())
    throw InputError(source, 0, "material", "expected {\"material\": NAME, ...}");
  const auto name = j["material"].get<std::string>();
  if (name == "model") {
    if (!j.contains("model")) throw InputError(source, 0, "model", "missing model description");
    return make_model_material(brdf::make_model(j["model"], source), j.value("source", ""));
  }
  return std::make_unique<SpectralMaterial>(builtin_material_params(name));
}

}  // namespace photogonio::simulate
