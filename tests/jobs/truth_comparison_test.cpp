// The truth beside fits (jobs/truth_comparison.h): a material compared with itself differs by
// nothing, a visibly different one by more than a just-noticeable difference, and a built-in
// simulator truth borrows the first fit's lobe sampler; the noise floor is Monte Carlo noise.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "photogonio/brdf/registry.h"
#include "photogonio/colour/illuminant.h"
#include "photogonio/jobs/simulator_reflectance.h"
#include "photogonio/jobs/truth_comparison.h"
#include "photogonio/simulate/camera_view.h"
#include "photogonio/simulate/material.h"
#include "support/test_support.h"

namespace photogonio::jobs {
namespace {

std::shared_ptr<const render::Reflectance> model(const nlohmann::json& description) {
  return std::make_shared<render::ModelReflectance>(brdf::make_model(description, "test"));
}
std::shared_ptr<const render::Reflectance> lambert(double r, double g, double b) {
  return model({{"model", "lambert"}, {"params", {{"kd", {r, g, b}}}}});
}
std::shared_ptr<const render::Reflectance> ward() {
  return model(
      {{"model", "ward"}, {"params", {{"kd", {0.2, 0.2, 0.2}}, {"ks", {0.1, 0.1, 0.1}}, {"alpha", 0.2}}}});
}

TruthComparisonOptions small_sphere(const render::Reflectance& truth) {
  render::SceneOptions so;
  so.width_px = so.height_px = 24;
  so.lighting.kind = "studio";
  TruthComparisonOptions o;
  o.make_scene = [so](std::shared_ptr<const render::Reflectance> r) {
    return render::make_scene("sphere", std::move(r), so, nullptr);
  };
  o.render.samples_per_pixel = 4;
  o.render.seed = 7;
  o.quiet = true;
  o.colour = render::make_colour_transform(render::ColourMode::camera, truth.channels(), std::nullopt);
  o.white_level = o.make_scene(lambert(0.5, 0.5, 0.5)).white_radiance();
  o.display.exposure = 1.0 / o.white_level;
  return o;
}

TEST(TruthComparison, AMaterialAgainstItselfDiffersByNothing) {
  const auto truth = lambert(0.6, 0.4, 0.2);
  const auto dir = test::temp_dir("truth_self");
  const auto summary = render_truth_comparison(dir, {"truth", truth}, nullptr,
                                               {{"same", lambert(0.6, 0.4, 0.2)}}, small_sphere(*truth));
  ASSERT_EQ(summary["fits"].size(), 1u);
  EXPECT_EQ(summary["fits"][0]["label"], "same");
  EXPECT_EQ(summary["fits"][0]["delta_e00_mean"].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "side_by_side.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "comparison.json"));
}

// The truth rendered again with another seed differs by Monte Carlo noise alone: more than the
// same material with the same random numbers (0), and less with more samples per pixel.
TEST(TruthComparison, TheNoiseFloorIsMonteCarloNoiseThatFallsWithTheSamples) {
  const auto truth = ward();
  auto floor_at = [&](int spp) {
    const auto dir = test::temp_dir("truth_floor_" + std::to_string(spp));
    auto o = small_sphere(*truth);
    o.render.samples_per_pixel = spp;
    o.noise_floor = true;
    const auto summary = render_truth_comparison(dir, {"truth", truth}, nullptr, {{"same", ward()}}, o);
    EXPECT_EQ(summary["fits"][0]["delta_e00_mean"].get<double>(), 0.0);
    EXPECT_EQ(test::read_json(dir / "comparison.json")["noise_floor"], summary["noise_floor"]);
    EXPECT_EQ(summary["noise_floor"]["seeds"], nlohmann::json({7, 8}));
    return summary["noise_floor"]["delta_e00_mean"].get<double>();
  };
  const double coarse = floor_at(1), fine = floor_at(16);
  EXPECT_GT(coarse, 0.0);
  EXPECT_LT(fine, coarse);
}

TEST(TruthComparison, AHalvedAlbedoIsVisible) {
  const auto truth = lambert(0.6, 0.4, 0.2);
  const auto dir = test::temp_dir("truth_other");
  const auto summary = render_truth_comparison(dir, {"truth", truth}, nullptr,
                                               {{"darker", lambert(0.3, 0.2, 0.1)}}, small_sphere(*truth));
  // ΔE00 = 1 is about one just-noticeable difference; half the albedo is far above it.
  EXPECT_GT(summary["fits"][0]["delta_e00_mean"].get<double>(), 1.0);
}

TEST(TruthComparison, ABuiltinTruthBorrowsTheFirstLobeSampler) {
  const auto cosine_fit = lambert(0.5, 0.5, 0.5);
  const auto lobe_fit = ward();
  ASSERT_EQ(cosine_fit->sampling_name(), "cosine");
  ASSERT_NE(lobe_fit->sampling_name(), "cosine");
  auto truth = std::make_shared<SimulatorReflectance>(
      simulate::make_material("gold"), simulate::camera_choice("rgb"), colour::illuminant_from_spec("A"));
  EXPECT_EQ(truth->sampling_name(), "cosine");
  EXPECT_FALSE(lend_fit_sampler(*truth, {{"lambert", cosine_fit}}));
  EXPECT_EQ(truth->sampling_name(), "cosine");

  auto o = small_sphere(*truth);
  o.metadata = {{"material_sampling", truth->sampling_name()}};
  const auto dir = test::temp_dir("truth_builtin");
  render_truth_comparison(dir, {"gold", truth}, truth, {{"lambert", cosine_fit}, {"ward", lobe_fit}}, o);
  const std::string borrowed = "that of " + lobe_fit->description() + " (" + lobe_fit->sampling_name() + ")";
  EXPECT_EQ(truth->sampling_name(), borrowed);
  EXPECT_EQ(test::read_json(dir / "comparison.json")["material_sampling"], borrowed);
}

TEST(SimulatorReflectance, KnowsTheBuiltinMaterials) {
  for (const auto& name : simulate::builtin_material_names()) EXPECT_TRUE(is_builtin_material(name)) << name;
  EXPECT_FALSE(is_builtin_material("MODEL.json"));
}

}  // namespace
}  // namespace photogonio::jobs
