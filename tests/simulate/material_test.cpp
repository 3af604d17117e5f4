#include <cmath>

#include <gtest/gtest.h>

#include "photogonio/colour/illuminant.h"
#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/simulate/camera_view.h"
#include "photogonio/simulate/material.h"
#include "photogonio/simulate/spectral_material.h"

namespace photogonio::simulate {
namespace {

Eigen::Vector3d dir_deg(double inplane_deg) {
  const double a = deg_to_rad(inplane_deg);
  return {std::sin(a), 0.0, std::cos(a)};
}

double beta_at(const Material& m, double wl, const Eigen::Vector3d& l, const Eigen::Vector3d& v) {
  brdf::DirectionBatch b;
  b.resize(1);
  b.set(0, l, v);
  Eigen::ArrayXXd out;
  m.radiance_factor_spectral(b, {wl}, out);
  return out(0, 0);
}

TEST(ThinFilm, NormalIncidenceMatchesTheClosedFormOfTwoInterfaces) {
  // At normal incidence, R = ((r01 + r12 e^{iδ}) / (1 + r01 r12 e^{iδ}))²; at the half-wave
  // condition 2 n d = m λ (δ = 2π m) the film is "absent": R = ((1 − n2)/(1 + n2))².
  const double n1 = 1.45, n2 = 2.4, d = 350.0;
  const double lambda = 2.0 * n1 * d / 2.0;  // m = 2
  EXPECT_NEAR(thin_film_reflectance(lambda, 1.0, n1, d, n2), std::pow((1.0 - n2) / (1.0 + n2), 2), 1e-12);
  // Quarter-wave (δ = π(2m+1)): R = ((n1² − n2)/(n1² + n2))².
  const double lq = 4.0 * n1 * d / 3.0;
  EXPECT_NEAR(thin_film_reflectance(lq, 1.0, n1, d, n2), std::pow((n1 * n1 - n2) / (n1 * n1 + n2), 2), 1e-12);
  // Zero thickness: the bare substrate's Fresnel reflectance at any angle (s and p mean).
  const double c0 = std::cos(deg_to_rad(50.0)), s0 = std::sin(deg_to_rad(50.0));
  const double c2 = std::sqrt(1.0 - s0 * s0 / (n2 * n2));
  const double rs = (c0 - n2 * c2) / (c0 + n2 * c2), rp = (n2 * c0 - c2) / (n2 * c0 + c2);
  EXPECT_NEAR(thin_film_reflectance(500.0, c0, n1, 0.0, n2), 0.5 * (rs * rs + rp * rp), 1e-12);
}

TEST(TwoFilms, ReduceToOneFilmAndMatchTheQuarterWaveStack) {
  const double n1 = 2.45, n2 = 1.45, n3 = 1.58;
  for (double cos0 : {1.0, std::cos(deg_to_rad(40.0)), std::cos(deg_to_rad(75.0))})
    for (double wl : {420.0, 550.0, 700.0}) {
      // An inner film of zero thickness: the outer film alone on the substrate.
      EXPECT_NEAR(two_film_reflectance(wl, cos0, n1, 110.0, n2, 0.0, n3),
                  thin_film_reflectance(wl, cos0, n1, 110.0, n3), 1e-12);
      // An outer film of zero thickness: the inner film alone.
      EXPECT_NEAR(two_film_reflectance(wl, cos0, n1, 0.0, n2, 260.0, n3),
                  thin_film_reflectance(wl, cos0, n2, 260.0, n3), 1e-12);
      // Two films of one index: one film of their summed thickness.
      EXPECT_NEAR(two_film_reflectance(wl, cos0, n2, 100.0, n2, 160.0, n3),
                  thin_film_reflectance(wl, cos0, n2, 260.0, n3), 1e-12);
    }
  // Two quarter-wave films at normal incidence: each turns the admittance Y below it into n²/Y,
  // so Y = n1² n3 / n2² and R = ((1 − Y)/(1 + Y))² ([Born1999, §1.6.4]).
  const double wl = 560.0;
  const double y = n1 * n1 * n3 / (n2 * n2);
  EXPECT_NEAR(two_film_reflectance(wl, 1.0, n1, wl / (4.0 * n1), n2, wl / (4.0 * n2), n3),
              std::pow((1.0 - y) / (1.0 + y), 2), 1e-12);
}

TEST(BuiltinMaterials, PearlStackTurnsItsHueWithAngleUnlikeOneFilm) {
  // The lobe's reflectance at normal incidence peaks in the red and blue (magenta) and its
  // spectrum shifts to shorter wavelengths as θ_d grows: more red-to-blue weight at 0° than at 60°.
  const auto m = make_material("pearl-stack");
  ASSERT_TRUE(builtin_material_goniochromatic("pearl-stack"));
  ASSERT_TRUE(builtin_material_goniochromatic("blue-green"));
  ASSERT_FALSE(builtin_material_goniochromatic("gold"));
  ASSERT_FALSE(builtin_material_goniochromatic("no-such-material"));
  const auto& sm = dynamic_cast<const SpectralMaterial&>(*m);
  const double c60 = std::cos(deg_to_rad(60.0));
  EXPECT_GT(sm.fresnel(450.0, 1.0), sm.fresnel(550.0, 1.0));
  EXPECT_GT(sm.fresnel(550.0, c60), sm.fresnel(450.0, c60));
  EXPECT_GT(sm.fresnel(450.0, 1.0) / sm.fresnel(650.0, 1.0), sm.fresnel(450.0, c60) / sm.fresnel(650.0, c60));
}

TEST(BuiltinMaterials, MunsellWhiteIsNearLambertianAtNinetyPercent) {
  const auto m = make_material("munsell-white");
  ASSERT_TRUE(m->spectral());
  for (double wl : {450.0, 550.0, 650.0})
    for (double th : {-60.0, -30.0, 0.0, 20.0, 50.0}) {
      const double b = beta_at(*m, wl, dir_deg(-35.0), dir_deg(th));
      EXPECT_GT(b, 0.85) << wl << " " << th;
      EXPECT_LT(b, 0.95) << wl << " " << th;
    }
}

TEST(BuiltinMaterials, GoldHasAStrongYellowSpecularLobeOnADarkBase) {
  const auto m = make_material("gold");
  const double spec_red = beta_at(*m, 650.0, dir_deg(-20.0), dir_deg(20.0));
  const double spec_blue = beta_at(*m, 450.0, dir_deg(-20.0), dir_deg(20.0));
  const double off_red = beta_at(*m, 650.0, dir_deg(-20.0), dir_deg(-60.0));
  EXPECT_GT(spec_red, 10.0);
  EXPECT_GT(spec_red, 2.0 * spec_blue);  // coloured lobe
  EXPECT_LT(off_red, 0.01 * spec_red);   // dark base (and GGX's tail) far from the lobe
  // GGX at the specular peak: β = π D(0) G F / (4 cos²θ) with D(0) = 1/(π α²).
  const double a = 0.12, c = std::cos(deg_to_rad(20.0));
  auto g1 = [a](double x) { return 2.0 * x / (x + std::sqrt(a * a + (1.0 - a * a) * x * x)); };
  const double f0 = 0.25 + 0.70 / (1.0 + std::exp(-(650.0 - 510.0) / 25.0));
  const double f = f0 + (1.0 - f0) * std::pow(1.0 - c, 5.0);
  const double diffuse = 0.02 + 0.04 / (1.0 + std::exp(-(650.0 - 520.0) / 20.0));
  EXPECT_NEAR(spec_red, diffuse + kPi * (1.0 / (kPi * a * a)) * g1(c) * g1(c) * f / (4.0 * c * c), 1e-9);
}

TEST(BuiltinMaterials, BlueGreenSpecularHueShiftsWithAngle) {
  // The lobe's reflectance peaks at a shorter wavelength at larger θ_d (thin film).
  const auto p = builtin_material_params("blue-green");
  SpectralMaterial m(p);
  auto peak = [&](double cos_d) {
    double best = 0, best_wl = 0;
    for (double wl = 400; wl <= 700; wl += 1) {
      const double f = m.fresnel(wl, cos_d);
      if (f > best) best = f, best_wl = wl;
    }
    return best_wl;
  };
  EXPECT_GT(peak(1.0) - peak(std::cos(deg_to_rad(60.0))), 40.0);
  EXPECT_NEAR(peak(1.0), 1.45 * 350.0, 5.0);  // 2 n d / 2
}

TEST(BuiltinMaterials, UnknownNamesAreInputErrors) {
  EXPECT_THROW(make_material("silver"), InputError);
  EXPECT_THROW(make_material("/no/such/model.json"), InputError);
  EXPECT_EQ(builtin_material_names().size(), 7u);
  for (const auto& n : builtin_material_names()) {
    const auto m = make_material(n);
    EXPECT_EQ(make_material_from_json(m->to_json(), "test")->name(), n);
  }
}

TEST(CameraView, WhiteDiffuserGivesOneAndChannelsFollowThePaperVIWeights) {
  // A spectrally flat Lambertian radiance factor 1 must give β_k = 1 in every channel.
  SpectralMaterialParams p;
  p.name = "flat";
  p.diffuse = [](double) { return 1.0; };
  p.f0 = [](double) { return 0.0; };
  p.specular_weight = 0.0;
  SpectralMaterial m(p);
  CameraView view(m, camera_choice("generic"), colour::standard_illuminant(colour::StandardIlluminant::A));
  const auto b = view.radiance_factor_one(dir_deg(-30), dir_deg(10));
  ASSERT_EQ(b.size(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(b[k], 1.0, 1e-12);
  // The red material's base through the generic camera (its gloss switched off) against the
  // colour module's Σ Q I β / Σ Q I on the camera's own 1 nm grid: the 5 nm render grid agrees.
  auto params = builtin_material_params("red");
  params.specular_weight = 0.0;
  SpectralMaterial red(params);
  CameraView rv(red, camera_choice("generic"), colour::standard_illuminant(colour::StandardIlluminant::A));
  colour::Spectrum diffuse;
  for (double wl = 380; wl <= 780; wl += 1) {
    diffuse.wavelength_nm.push_back(wl);
    diffuse.value.push_back(0.05 + 0.80 / (1.0 + std::exp(-(wl - 600.0) / 12.0)));
  }
  const auto expect = colour::camera_radiance_factor(
      colour::generic_camera(), diffuse, colour::standard_illuminant(colour::StandardIlluminant::A), 1.0);
  const auto got = rv.radiance_factor_one(dir_deg(-40), dir_deg(-60));
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(got[k], expect[static_cast<std::size_t>(k)], 2e-3 * expect[static_cast<std::size_t>(k)]) << k;
  EXPECT_GT(got[0], 4.0 * got[2]);  // red
}

}  // namespace
}  // namespace photogonio::simulate
