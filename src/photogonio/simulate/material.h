#pragma once
// A virtual material for the simulator: the radiance factor
// β = π f_r at a pair of directions (l, v) in the local surface frame (z = normal, x = in-plane
// tangent, y = cylinder axis; directions point away from the surface).
//
// Two kinds:
//  - spectral materials (the built-ins): β(λ; l, v) on any wavelength grid, so the camera
//    signal is rendered per wavelength (reflectance × SPD × sensitivity);
//  - channel materials (a brdf::Model from MODEL.json, a MERL .binary): β per named channel,
//    no spectra; a camera sees them directly when its channels carry the same names.
//
// Built-in names (docs/simulate.md gives their spectral definitions): munsell-white, cyan,
// magenta, red, gold, blue-green, pearl-stack.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "photogonio/brdf/model.h"

namespace photogonio::simulate {

class Material {
 public:
  virtual ~Material() = default;

  // "gold", "ward", "merl", ...
  virtual std::string name() const = 0;
  // true: β depends on wavelength and is evaluated by radiance_factor_spectral.
  virtual bool spectral() const = 0;
  // The channels of a channel material (empty for a spectral material).
  virtual std::vector<std::string> channels() const { return {}; }

  // Spectral radiance factor: out(i, k) = β(λ_k; l_i, v_i) for direction pair i of `dirs` and
  // wavelength grid_nm[k]; out is resized here to (dirs.size(), grid_nm.size()). Pairs below
  // the surface (l_z <= 0 or v_z <= 0) give 0. Only for spectral materials (ComputeError else).
  virtual void radiance_factor_spectral(const brdf::DirectionBatch& dirs, const std::vector<double>& grid_nm,
                                        Eigen::ArrayXXd& out) const;
  // Channel radiance factor: out(i, c) = β_c(l_i, v_i) for the material's channels(); out is
  // resized here. Only for channel materials (ComputeError else).
  virtual void radiance_factor_channels(const brdf::DirectionBatch& dirs, Eigen::ArrayXXd& out) const;

  // A description that make_material_from_json() turns back into the same material:
  // {"material": "gold"} for a built-in, {"material": "model", "model": {...}} for a model.
  virtual nlohmann::json to_json() const = 0;
};

// The built-in material names, in documentation order.
const std::vector<std::string>& builtin_material_names();
// Whether a built-in material is goniochromatic (its lobe's Fresnel term is an interference
// film's, so its colour changes with angle); false for any other name.
bool builtin_material_goniochromatic(const std::string& name);

// A material from the CLI's --material value: a built-in name, a MODEL.json (docs/brdf.md) or a
// MERL .binary file. InputError (naming the value) when it is none of these.
std::unique_ptr<Material> make_material(const std::string& spec);
// The same for a capture through `camera_spec` ("generic" | SSF CSV | "rgb") under the light
// `light_spd_spec`: a model defined per wavelength (thin-film) in a MODEL.json is seen through
// that camera under that light (its own camera and light are replaced), so that its channels
// are the capture's; with "rgb" (no sensitivities) it keeps its own.
std::unique_ptr<Material> make_material(const std::string& spec, const std::string& camera_spec,
                                        const std::string& light_spd_spec);
// A material from a channel model (takes ownership).
std::unique_ptr<Material> make_model_material(std::unique_ptr<brdf::Model> model,
                                              std::string description = "");
// The inverse of Material::to_json (`source` names the file for messages).
std::unique_ptr<Material> make_material_from_json(const nlohmann::json& j, const std::string& source);

}  // namespace photogonio::simulate
