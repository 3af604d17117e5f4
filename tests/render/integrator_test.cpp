// The renderer against independent values: the furnace test (a Lambertian sphere of albedo ρ
// under a uniform environment of radiance L shows ρ·L everywhere), the point and directional
// light closed forms ρ/π · E cos θ, agreement of the three sampling strategies, determinism.
#include <cmath>

#include <gtest/gtest.h>

#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/render/integrator.h"
#include "render_test_support.h"

namespace photogonio::render {
namespace {

using testing::lambert;
using testing::material;

SceneOptions small(const std::string& light, int size = 24) {
  SceneOptions o;
  o.width_px = size;
  o.height_px = size;
  o.lighting.kind = light;
  return o;
}

struct ObjectStats {
  double mean[3] = {0, 0, 0};
  double max_rel_dev = 0.0;
  int pixels = 0;
};
ObjectStats object_stats(const RenderImage& img, const double expected[3]) {
  ObjectStats s;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (!img.object[static_cast<std::size_t>(y) * img.width + x]) continue;
      ++s.pixels;
      for (int c = 0; c < 3; ++c) {
        s.mean[c] += img.at(x, y, c);
        s.max_rel_dev = std::max(s.max_rel_dev, std::abs(img.at(x, y, c) / expected[c] - 1.0));
      }
    }
  for (double& m : s.mean) m /= s.pixels;
  return s;
}

TEST(Furnace, LambertSphereUnderUniformEnvironmentIsAlbedoTimesRadianceWithMaterialSampling) {
  auto opts = small("uniform");
  opts.lighting.strength = 2.0;
  const Scene scene = sphere_scene(lambert(0.2, 0.5, 0.8), opts);
  RenderOptions ro;
  ro.samples_per_pixel = 4;
  ro.sampling = Sampling::material;
  ro.environment_background = false;
  ro.jitter = false;
  const auto img = render(scene, ro);
  const double expected[3] = {0.4, 1.0, 1.6};
  const auto s = object_stats(img, expected);
  ASSERT_GT(s.pixels, 100);
  // Cosine sampling of a Lambertian surface: every sample is exactly ρ·L.
  EXPECT_LT(s.max_rel_dev, 1e-6);
}

TEST(Furnace, LambertSphereUnderUniformEnvironmentWithMisAndLightSampling) {
  auto opts = small("uniform");
  opts.lighting.strength = 2.0;
  const Scene scene = sphere_scene(lambert(0.2, 0.5, 0.8), opts);
  const double expected[3] = {0.4, 1.0, 1.6};
  for (Sampling s : {Sampling::mis, Sampling::light})
    for (SampleSequence q : {SampleSequence::sobol, SampleSequence::independent}) {
      RenderOptions ro;
      ro.samples_per_pixel = 4;
      ro.sampling = s;
      ro.sequence = q;
      ro.environment_background = false;
      ro.jitter = false;
      const auto img = render(scene, ro);
      const auto st = object_stats(img, expected);
      ASSERT_GT(st.pixels, 100);
      // A uniform environment is drawn cosine-weighted about the normal, the density of the
      // Lambertian's own sampling: each light sample, each material sample and so their
      // MIS-weighted sum is exactly ρ·L, whatever the numbers.
      EXPECT_LT(st.max_rel_dev, 1e-6) << sampling_name(s) << " " << enum_name(q);
    }
}

TEST(Furnace, LambertSphereUnderANonUniformMapConvergesToTheMapsIrradianceOverPi) {
  // A map that is uniform but for one darker pixel is sampled by its 2D distribution, not the
  // cosine shortcut: the furnace still holds for the mean to Monte Carlo accuracy.
  auto opts = small("uniform");
  opts.lighting.strength = 2.0;
  Scene scene = sphere_scene(lambert(0.2, 0.5, 0.8), opts);
  ASSERT_TRUE(scene.environment->constant());
  const int w = scene.environment->width(), h = scene.environment->height();
  std::vector<float> map(static_cast<std::size_t>(w) * h * 3, 2.0f);
  map[0] = map[1] = map[2] = 1.9f;  // the top-left pixel (near the pole: a tiny solid angle)
  scene.environment = std::make_shared<Environment>(w, h, 3, map, "almost uniform");
  ASSERT_FALSE(scene.environment->constant());
  RenderOptions ro;
  ro.samples_per_pixel = 64;
  ro.environment_background = false;
  ro.jitter = false;
  const auto img = render(scene, ro);
  const double expected[3] = {0.4, 1.0, 1.6};
  const auto st = object_stats(img, expected);
  // The dark pixel lowers the irradiance by less than 0.1 %; 64 samples per pixel over a few
  // hundred pixels give the mean to well under 1 %.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(st.mean[c] / expected[c], 1.0, 0.01) << "channel " << c;
}

// Solves the camera ray against the unit sphere independently of the renderer's sphere.
bool hit_unit_sphere(const Ray& r, Eigen::Vector3d& p) {
  const double b = r.origin.dot(r.dir), c = r.origin.squaredNorm() - 1.0, disc = b * b - c;
  if (disc < 0.0) return false;
  p = r.origin + (-b - std::sqrt(disc)) * r.dir;
  return true;
}

TEST(ClosedForm, PointLightLambertSphereIsRhoOverPiTimesIrradiance) {
  auto opts = small("point", 32);
  opts.lighting.direction = Eigen::Vector3d(0.6, 0.3, 0.74).normalized();
  const Scene scene = sphere_scene(lambert(0.9, 0.5, 0.25), opts);
  RenderOptions ro;
  ro.samples_per_pixel = 1;
  ro.max_bounces = 1;
  ro.jitter = false;
  const auto img = render(scene, ro);
  const auto& light = scene.point_lights.at(0);
  const double rho[3] = {0.9, 0.5, 0.25};
  int checked = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      Eigen::Vector3d p;
      if (!hit_unit_sphere(scene.camera.ray(x, y), p)) continue;
      const Eigen::Vector3d to = light.position - p;
      const double cos_i = std::max(0.0, p.dot(to.normalized()));
      for (int c = 0; c < 3; ++c) {
        // L = ρ/π · I cos θ_i / d² (a point light's irradiance, inverse-square law).
        const double expected = rho[c] / kPi * light.intensity[c] * cos_i / to.squaredNorm();
        EXPECT_NEAR(img.at(x, y, c), expected, 1e-5 * (1.0 + expected));
      }
      ++checked;
    }
  EXPECT_GT(checked, 300);
}

TEST(ClosedForm, DirectionalLightOnTheSphereCentreIsRhoTimesCosine) {
  auto opts = small("directional", 33);
  const double alpha = deg_to_rad(35.0);
  opts.lighting.direction = Eigen::Vector3d(std::sin(alpha), 0.0, std::cos(alpha));
  const Scene scene = sphere_scene(lambert(0.5, 0.5, 0.5), opts);
  RenderOptions ro;
  ro.samples_per_pixel = 1;
  ro.max_bounces = 1;
  ro.jitter = false;
  const auto img = render(scene, ro);
  // The centre pixel sees the normal +z: E = π cos α (strength 1 means E⊥ = π), L = ρ/π E.
  EXPECT_NEAR(img.at(16, 16, 0), 0.5 * std::cos(alpha), 1e-6);
}

TEST(Strategies, MisMaterialAndLightSamplingAgreeForAGlossyWardSphereInTheStudio) {
  auto opts = small("studio", 10);
  const Scene scene = sphere_scene(
      material({{"model", "ward"},
                {"params", {{"kd", {0.1, 0.2, 0.3}}, {"ks", {0.3, 0.3, 0.3}}, {"alpha", 0.12}}}}),
      opts);
  double means[3] = {0, 0, 0};
  const Sampling strategies[3] = {Sampling::mis, Sampling::material, Sampling::light};
  for (int k = 0; k < 3; ++k) {
    RenderOptions ro;
    ro.samples_per_pixel = 1024;
    ro.max_bounces = 1;
    ro.jitter = false;
    ro.sampling = strategies[k];
    ro.environment_background = false;
    const auto img = render(scene, ro);
    double sum = 0.0;
    for (float v : img.radiance) sum += v;
    means[k] = sum / static_cast<double>(img.radiance.size());
  }
  // Three unbiased estimators of the same image: their means agree within noise.
  EXPECT_NEAR(means[1] / means[0], 1.0, 0.02);
  EXPECT_NEAR(means[2] / means[0], 1.0, 0.04);  // light sampling alone is the noisiest for a glossy lobe
}

TEST(Determinism, SameSeedSameImageWhateverTheThreadCountOtherSeedDiffers) {
  const Scene scene =
      sphere_scene(material({{"model", "ward"},
                             {"params", {{"kd", {0.3, 0.2, 0.1}}, {"ks", {0.2, 0.2, 0.2}}, {"alpha", 0.2}}}}),
                   small("studio", 20));
  RenderOptions ro;
  ro.samples_per_pixel = 4;
  ro.seed = 7;
  ro.threads = 1;
  const auto a = render(scene, ro);
  ro.threads = 2;
  ro.samples_per_pass = 1;
  const auto b = render(scene, ro);
  EXPECT_EQ(a.radiance, b.radiance);
  ro.seed = 8;
  const auto c = render(scene, ro);
  EXPECT_NE(a.radiance, c.radiance);
}

TEST(Progress, ReportsEveryPassUpToTheTotal) {
  const Scene scene = sphere_scene(lambert(0.5, 0.5, 0.5), small("uniform", 8));
  RenderOptions ro;
  ro.samples_per_pixel = 8;
  ro.samples_per_pass = 3;
  std::vector<int> seen;
  ro.progress = [&](int done, int total) {
    EXPECT_EQ(total, 8);
    seen.push_back(done);
  };
  render(scene, ro);
  EXPECT_EQ(seen, (std::vector<int>{3, 6, 8}));
}

TEST(BadInput, ZeroSamplesAndUnknownNamesAreRefused) {
  const Scene scene = sphere_scene(lambert(0.5, 0.5, 0.5), small("uniform", 8));
  RenderOptions ro;
  ro.samples_per_pixel = 0;
  EXPECT_THROW(render(scene, ro), InputError);
  EXPECT_THROW(parse_sampling("random"), InputError);
  EXPECT_THROW(sphere_scene(lambert(0.5, 0.5, 0.5), small("candle", 8)), InputError);
  EXPECT_THROW(make_scene("teapot", lambert(0.5, 0.5, 0.5), small("uniform", 8)), InputError);
}

}  // namespace
}  // namespace photogonio::render
