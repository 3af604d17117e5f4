// The Blender export's script: the data it hands to Blender, read back from the script's JSON
// blocks, against the scene photogonio renders (Cycles' conventions: a point light of power
// 4π I, GGX roughness = √α, Lambert exact), and the stand-in's stated errors. The picture
// itself is compared with Cycles in tests/e2e (BlenderCli).
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "photogonio/brdf/registry.h"
#include "photogonio/render/blender_export.h"

namespace photogonio::render {
namespace {

nlohmann::json block(const std::string& script, const std::string& name) {
  const std::string start = name + " = json.loads(r'''";
  const auto a = script.find(start);
  EXPECT_NE(a, std::string::npos) << name;
  const auto b = script.find("''')", a);
  return nlohmann::json::parse(script.substr(a + start.size(), b - a - start.size()));
}

struct BlenderExported {
  std::string script;
  StandInFit fit;
  Scene scene;
};

BlenderExported export_blender(const nlohmann::json& description, const std::string& scene_name,
                               const std::string& light) {
  std::shared_ptr<const brdf::Model> model = brdf::make_model(description, "test");
  const auto colour = make_colour_transform(ColourMode::srgb, model->channels(), std::nullopt);
  SceneOptions so;
  so.width_px = 40;
  so.height_px = 30;
  so.lighting.kind = light;
  auto make = [&](std::shared_ptr<const Reflectance> m) { return make_scene(scene_name, std::move(m), so); };
  BlenderExported e{"", fit_blender_standin(*model, colour.to_output, 4096, 1),
                    make(std::make_shared<ModelReflectance>(model, model->name()))};
  BlenderSceneOptions o;
  RenderOptions ro;
  ro.samples_per_pixel = 2;
  ro.max_bounces = 1;
  o.scene_error = standin_scene_error(model, e.fit, colour, make, ro);
  o.exposure = 1.0 / e.scene.white_radiance();
  e.script = blender_script(e.fit, e.scene, colour, o);
  return e;
}

TEST(BlenderExport, LambertIsExactAndThePointLightHasPowerFourPiI) {
  const auto e =
      export_blender({{"model", "lambert"}, {"params", {{"kd", {0.2, 0.5, 0.8}}}}}, "sphere", "point");
  EXPECT_TRUE(e.fit.exact);
  EXPECT_EQ(e.fit.relative_error, 0.0);
  const auto scene = block(e.script, "SCENE");
  const auto error = block(e.script, "ERROR");
  EXPECT_NEAR(error.at("scene_delta_e00_mean").get<double>(), 0.0, 1e-9);  // the same BRDF twice
  const auto& m = scene.at("materials").at(0);
  const double kd[3] = {0.2, 0.5, 0.8};
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(m.at("diffuse").at(c).get<double>(), kd[c], 1e-12);
    EXPECT_EQ(m.at("glossy").at(c).get<double>(), 0.0);
  }
  ASSERT_EQ(scene.at("point_lights").size(), 1u);
  const auto& l = scene.at("point_lights").at(0);
  const auto& pl = e.scene.point_lights.at(0);
  // Cycles: intensity = power / (4π); photogonio's I gives E = I cosθ / d².
  EXPECT_NEAR(l.at("power_w").get<double>(), 4.0 * std::numbers::pi * pl.intensity[0],
              1e-9 * pl.intensity[0]);
  // Blender's +Z is photogonio's +Y; Blender's −Y is photogonio's +Z.
  EXPECT_NEAR(l.at("position").at(0).get<double>(), pl.position.x(), 1e-12);
  EXPECT_NEAR(l.at("position").at(1).get<double>(), -pl.position.z(), 1e-12);
  EXPECT_NEAR(l.at("position").at(2).get<double>(), pl.position.y(), 1e-12);
  // Direct light only: Cycles' max_bounces 0; the exposure is 1 / the scene's white.
  EXPECT_NEAR(scene.at("exposure_stops").get<double>(), -std::log2(e.scene.white_radiance()), 1e-12);
  EXPECT_NE(e.script.find("import bpy"), std::string::npos);
}

TEST(BlenderExport, GlossyRoughnessIsTheSquareRootOfAlpha) {
  const auto e = export_blender(
      {{"model", "ggx"}, {"params", {{"kd", {0.05, 0.1, 0.2}}, {"f0", {0.9, 0.7, 0.4}}, {"alpha", 0.25}}}},
      "sphere", "studio");
  EXPECT_FALSE(e.fit.exact);
  EXPECT_GT(e.fit.relative_error, 0.0);
  EXPECT_LT(e.fit.relative_error, 0.5);
  EXPECT_LE(e.fit.standin.alpha, 1.0);
  const auto scene = block(e.script, "SCENE");
  const auto& m = scene.at("materials").at(0);
  EXPECT_NEAR(std::pow(m.at("roughness").get<double>(), 2.0), e.fit.standin.alpha, 1e-12);
  for (int c = 0; c < 3; ++c) EXPECT_GT(m.at("glossy").at(c).get<double>(), 0.0);
  EXPECT_EQ(scene.at("world").at("kind"), "map");
  EXPECT_NEAR(block(e.script, "ERROR").at("relative_l2").get<double>(), e.fit.relative_error, 1e-12);
}

TEST(BlenderExport, CylinderBandsCoverTheCylinderWithTheirMaterials) {
  const auto e = export_blender({{"model", "lambert"}, {"params", {{"kd", 0.5}}}}, "cylinder", "setup");
  const auto scene = block(e.script, "SCENE");
  const auto& shapes = scene.at("shapes");
  // grey [−150, −60), white [−60, −10), grey [−10, 0), sample [0, 60), grey [60, 150].
  const double edges[6] = {-150, -60, -10, 0, 60, 150};
  const int material[5] = {2, 1, 2, 0, 2};
  ASSERT_EQ(shapes.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(shapes[i].at("kind"), "cylinder");
    EXPECT_NEAR(shapes[i].at("z_min").get<double>(), edges[i], 1e-12);
    EXPECT_NEAR(shapes[i].at("z_max").get<double>(), edges[i + 1], 1e-12);
    EXPECT_EQ(shapes[i].at("material").get<int>(), material[i]);
  }
  const auto& mats = scene.at("materials");
  EXPECT_NEAR(mats.at(1).at("diffuse").at(0).get<double>(), 1.0, 1e-12);   // the reference white
  EXPECT_NEAR(mats.at(2).at("diffuse").at(1).get<double>(), 0.18, 1e-12);  // the bare cylinder
}

}  // namespace
}  // namespace photogonio::render
