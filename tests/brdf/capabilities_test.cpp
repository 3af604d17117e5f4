// Each registered model's capability flags and stand-in recipe against what docs/brdf.md says
// of it ("The model interface": which models mix lobe sampling with cosine sampling; the
// physical table: which are reciprocal), and the lobe-sampling flag against a second method:
// the sampling density at the mirror direction differs from cosine sampling's.
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "brdf/test_helpers.h"
#include "photogonio/brdf/merl.h"
#include "photogonio/brdf/registry.h"
#include "photogonio/brdf/sampling.h"

namespace photogonio::brdf::test {
namespace {

std::unique_ptr<Model> default_model(const std::string& name) {
  nlohmann::json d{{"model", name}};
  if (name == "phong-colour") d["body_colour"] = {0.5, 0.5, 0.5};
  return make_model(d, name);
}

// Whether sample() draws anything but the cosine hemisphere, measured: its density at the
// mirror direction of an oblique view.
bool pdf_differs_from_cosine(const Model& m) {
  const Eigen::Vector3d v = Eigen::Vector3d(0.5, 0.1, 0.86).normalized();
  const Eigen::Vector3d mirror(-v.x(), -v.y(), v.z());
  const double p = m.pdf(v, mirror);
  return std::abs(p - cosine_hemisphere_pdf(mirror)) > 1e-9 * (1.0 + p);
}

TEST(Capabilities, EveryRegisteredModelAsDocumented) {
  // docs/brdf.md: lobe sampling for ward, ggx, blinn-phong, cook-torrance, modified-phong, the
  // phong forms, abc and lafortune; cosine only for lambert and merl. Not reciprocal: phong and
  // the [PaperIV] forms. thin-film samples its microfacet lobe; it is defined per wavelength but
  // its channels are the camera's, so none has wavelengths as channels (spectral).
  const std::map<std::string, bool> samples_lobe{
      {"lambert", false},       {"phong", true},       {"phong-colour", true}, {"phong-mono", true},
      {"modified-phong", true}, {"blinn-phong", true}, {"ward", true},         {"lafortune", true},
      {"cook-torrance", true},  {"abc", true},         {"ggx", true},          {"thin-film", true}};
  const std::map<std::string, bool> reciprocal{
      {"phong", false}, {"phong-colour", false}, {"phong-mono", false}};
  std::size_t checked = 0;
  for (const auto& info : registered_models()) {
    if (info.name == "merl") continue;  // needs a table: below
    const auto m = default_model(info.name);
    const ModelCapabilities c = m->capabilities();
    ASSERT_TRUE(samples_lobe.count(info.name)) << info.name << " is not in docs/brdf.md's list";
    EXPECT_EQ(c.samples_lobe, samples_lobe.at(info.name)) << info.name;
    EXPECT_EQ(c.samples_lobe, pdf_differs_from_cosine(*m)) << info.name;
    EXPECT_EQ(c.reciprocal, !reciprocal.count(info.name)) << info.name;
    EXPECT_EQ(c.reciprocal, m->reciprocal_by_construction()) << info.name;
    EXPECT_TRUE(c.isotropic) << info.name;  // the default instances are all isotropic
    EXPECT_FALSE(c.spectral) << info.name;
    ++checked;
  }
  EXPECT_EQ(checked, samples_lobe.size());

  const auto lambert = default_model("lambert");
  const auto merl =
      make_merl_model(std::make_shared<const MerlTable>(MerlTable::tabulate(*lambert)), "l.binary", false);
  EXPECT_FALSE(merl->capabilities().samples_lobe);
  EXPECT_FALSE(pdf_differs_from_cosine(*merl));
  EXPECT_TRUE(merl->capabilities().isotropic);  // a MERL table is isotropic [Matusik2003]
  EXPECT_TRUE(merl->capabilities().reciprocal);
}

TEST(Capabilities, LobeSamplingFollowsTheInstance) {
  // A lobe of weight 0 is not drawn (lobe probability = specular share, docs/brdf.md).
  const auto m = model_from(R"({"model":"ward","params":{"kd":0.5,"ks":0.0,"alpha":0.2}})");
  EXPECT_FALSE(m->capabilities().samples_lobe);
  EXPECT_FALSE(pdf_differs_from_cosine(*m));
}

TEST(Capabilities, IsotropyFollowsTheRoughnessOrTheLobeCoefficients) {
  EXPECT_FALSE(
      model_from(R"({"model":"ward","params":{"alpha_x":0.1,"alpha_y":0.3}})")->capabilities().isotropic);
  EXPECT_TRUE(
      model_from(R"({"model":"ward","params":{"alpha_x":0.2,"alpha_y":0.2}})")->capabilities().isotropic);
  EXPECT_FALSE(
      model_from(R"({"model":"ggx","params":{"alpha_x":0.1,"alpha_y":0.3}})")->capabilities().isotropic);
  EXPECT_FALSE(model_from(R"({"model":"lafortune","params":{"lobes":[{"cx":-1.0,"cy":-0.5,"cz":1.0}]}})")
                   ->capabilities()
                   .isotropic);
  EXPECT_TRUE(model_from(R"({"model":"lafortune","params":{"lobes":[{"cx":-0.8,"cy":-0.8,"cz":1.0}]}})")
                  ->capabilities()
                  .isotropic);
  EXPECT_TRUE(
      model_from(R"({"model":"lafortune","normalised":true,"params":{"lobes":[{"cx":-0.8,"cz":1.0}]}})")
          ->capabilities()
          .isotropic);  // cy = cx by construction
}

TEST(StandInRecipe, FollowsEachModelsPhysics) {
  const auto lambert = default_model("lambert")->stand_in_recipe();
  EXPECT_TRUE(lambert.exact_diffuse);
  const auto ggx = model_from(R"({"model":"ggx","params":{"f0":[0.04,0.5,0.9]}})")->stand_in_recipe();
  EXPECT_EQ(ggx.distributions, std::vector<MicrofacetDistribution>{MicrofacetDistribution::ggx});
  EXPECT_EQ(ggx.fresnel_f0, (std::vector<double>{0.04, 0.5, 0.9}));
  EXPECT_TRUE(ggx.fresnel_schlick);  // Schlick's curve, not a dielectric's Fresnel
  const auto ct = model_from(R"({"model":"cook-torrance","params":{"eta":1.5}})")->stand_in_recipe();
  EXPECT_FALSE(ct.fresnel_schlick);  // the exact dielectric Fresnel of the model's η
  EXPECT_EQ(ct.distributions, std::vector<MicrofacetDistribution>{MicrofacetDistribution::beckmann});
  ASSERT_EQ(ct.fresnel_f0.size(), 3u);
  EXPECT_NEAR(ct.fresnel_f0[0], 0.04, 1e-15);  // ((1.5 − 1)/(1.5 + 1))²
  EXPECT_TRUE(
      model_from(R"({"model":"cook-torrance","params":{"eta":null}})")->stand_in_recipe().fresnel_f0.empty());
  const auto ward = default_model("ward")->stand_in_recipe();
  EXPECT_EQ(ward.distributions, std::vector<MicrofacetDistribution>{MicrofacetDistribution::beckmann});
  EXPECT_TRUE(ward.fresnel_f0.empty());
  for (const char* name : {"abc", "blinn-phong", "lafortune", "phong"}) {
    const auto r = default_model(name)->stand_in_recipe();
    EXPECT_FALSE(r.exact_diffuse) << name;
    EXPECT_EQ(r.distributions.size(), 2u) << name;
    EXPECT_TRUE(r.fresnel_f0.empty()) << name;
    EXPECT_EQ(r.mapping.rfind(std::string(name) + " -> ", 0), 0u) << name;
  }
}

}  // namespace
}  // namespace photogonio::brdf::test
