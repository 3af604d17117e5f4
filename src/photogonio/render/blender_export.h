#pragma once
// A Blender Python script (Blender 3.4, Cycles) that builds a render scene of photogonio's
// (camera, lights or world, the sphere, the test object or the setup's cylinder) with the
// material as a node-group stand-in: Cycles' Diffuse BSDF (roughness 0: Lambert) plus its
// Glossy BSDF (GGX, no Fresnel factor), i.e.
//   f(l, v) = D_c / π + S_c · D(h) G₁(l) G₁(v) / (4 cosθ_l cosθ_v)
// with Cycles' α = roughness² and its separable Smith G₁ [Walter2007, Eq 33, 34] — the
// Mitsuba stand-in's GGX form with F = 1 (mitsuba_bsdf.h), fitted by least squares on the
// hemisphere. `blender -b -P scene.py -- --render out.png` renders it.
//
// Coordinates: photogonio's world (+Y up, the camera on +Z) is turned into Blender's (+Z up)
// by the rotation (x, y, z) → (x, −z, y). A point light of intensity I (E = I cosθ / d²)
// becomes a Cycles point light of power 4π I and radius 0; a directional light of irradiance E
// a sun of strength E and angle 0; an environment an equirectangular world texture (an EXR
// embedded in the script).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "photogonio/brdf/model.h"
#include "photogonio/render/display_colour.h"
#include "photogonio/render/integrator.h"
#include "photogonio/render/mitsuba_bsdf.h"
#include "photogonio/render/scene.h"

namespace photogonio::render {

// Cycles' Glossy roughness for a GGX α: r = √α ([Walter2007]'s α = r² in Cycles' closure setup).
double cycles_roughness(double alpha);

// The stand-in: GGX, F = 1, α ≤ 1 (Cycles clamps the roughness to [0, 1]).
StandInFit fit_blender_standin(const brdf::Model& model, const Eigen::MatrixXd& to_output, std::size_t pairs,
                               std::uint64_t seed);

// The stand-in as a renderer material in output channels (for photogonio's own render of it).
std::shared_ptr<const Reflectance> standin_reflectance(const MitsubaStandIn& s,
                                                       std::vector<std::string> channel_names);

// The colour transform of images already in output space: camera mode keeps `t`; srgb maps
// linear sRGB (D65) to XYZ.
ColourTransform output_space_transform(const ColourTransform& t);

// How far the stand-in is from the model in the scene: photogonio renders the scene once with the
// model (converted to output channels) and once with the stand-in, same seed and options, and
// takes CIEDE2000 per pixel over the object's pixels, relative to the scene's white.
struct SceneError {
  double delta_e00_mean = 0.0, delta_e00_p95 = 0.0;
  int width = 0, height = 0, spp = 0, bounces = 0;
};
SceneError standin_scene_error(std::shared_ptr<const brdf::Model> model, const StandInFit& fit,
                               const ColourTransform& colour,
                               const std::function<Scene(std::shared_ptr<const Reflectance>)>& make_scene_for,
                               const RenderOptions& options);

struct BlenderSceneOptions {
  int spp = 64;
  int bounces = 3;  // path length as in `photogonio render` (Cycles max_bounces = bounces − 1)
  std::uint64_t seed = 1;
  bool background = true;      // false: a transparent film (the world is not seen directly)
  bool uniform_world = false;  // the environment is uniform: a world colour, not a texture
  double exposure = 1.0;       // linear factor before the view transform (1 / the scene's white)
  std::string colour_space;    // what the colours are (written into the header)
  std::string material_description;
  SceneError scene_error;
  nlohmann::json provenance;  // provenance_json(...)
};

// The script. `scene` is the scene photogonio renders (built with the model's material, in model
// channels); its other materials (Lambertian strips) and its lights and environment are carried
// over through `colour.to_output`. InputError for a shape Blender export cannot express.
std::string blender_script(const StandInFit& fit, const Scene& scene, const ColourTransform& colour,
                           const BlenderSceneOptions& options);

}  // namespace photogonio::render
