#include "photogonio/simulate/spectral_material.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "photogonio/core/error.h"
#include "photogonio/core/units.h"

namespace photogonio::simulate {
namespace {

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }
double gauss(double x, double mu, double sigma) {
  return std::exp(-0.5 * (x - mu) * (x - mu) / (sigma * sigma));
}

// Smith G1 for GGX [Walter2007, Eq 34], cos θ of the direction with the normal.
double smith_g1_ggx(double cos_theta, double alpha) {
  const double a2 = alpha * alpha;
  return 2.0 * cos_theta / (cos_theta + std::sqrt(a2 + (1.0 - a2) * cos_theta * cos_theta));
}

}  // namespace

double thin_film_reflectance(double wavelength_nm, double cos_theta0, double n1, double thickness_nm,
                             double n2) {
  using C = std::complex<double>;
  const double cos0 = std::clamp(cos_theta0, 0.0, 1.0);
  const double sin0 = std::sqrt(1.0 - cos0 * cos0);
  const double sin1 = sin0 / n1, sin2 = sin0 / n2;
  const double cos1 = std::sqrt(1.0 - sin1 * sin1), cos2 = std::sqrt(1.0 - sin2 * sin2);
  // Fresnel amplitude coefficients at the two interfaces [Born1999, §1.5.2, Eq 21].
  const double r01s = (cos0 - n1 * cos1) / (cos0 + n1 * cos1);
  const double r12s = (n1 * cos1 - n2 * cos2) / (n1 * cos1 + n2 * cos2);
  const double r01p = (n1 * cos0 - cos1) / (n1 * cos0 + cos1);
  const double r12p = (n2 * cos1 - n1 * cos2) / (n2 * cos1 + n1 * cos2);
  // Phase difference of one round trip in the film [Born1999, §7.6.1, Eq 58].
  const double delta = 4.0 * kPi * n1 * thickness_nm * cos1 / wavelength_nm;
  const C e = std::polar(1.0, delta);
  const C rs = (r01s + r12s * e) / (1.0 + r01s * r12s * e);
  const C rp = (r01p + r12p * e) / (1.0 + r01p * r12p * e);
  return 0.5 * (std::norm(rs) + std::norm(rp));
}

double two_film_reflectance(double wavelength_nm, double cos_theta0, double n1, double d1_nm, double n2,
                            double d2_nm, double n3) {
  using C = std::complex<double>;
  const double cos0 = std::clamp(cos_theta0, 0.0, 1.0);
  const double sin0 = std::sqrt(1.0 - cos0 * cos0);
  // Snell in each medium (n ≥ 1: no total reflection).
  auto cos_in = [&](double n) { return std::sqrt(1.0 - (sin0 / n) * (sin0 / n)); };
  const double c1 = cos_in(n1), c2 = cos_in(n2), c3 = cos_in(n3);
  // Amplitude coefficients of an interface a → b [Born1999, §1.5.2, Eq 21].
  auto rs = [](double na, double ca, double nb, double cb) {
    return (na * ca - nb * cb) / (na * ca + nb * cb);
  };
  auto rp = [](double na, double ca, double nb, double cb) {
    return (nb * ca - na * cb) / (nb * ca + na * cb);
  };
  // Round-trip phases in the two films [Born1999, §7.6.1, Eq 58].
  const C e1 = std::polar(1.0, 4.0 * kPi * n1 * d1_nm * c1 / wavelength_nm);
  const C e2 = std::polar(1.0, 4.0 * kPi * n2 * d2_nm * c2 / wavelength_nm);
  // The inner film on the substrate seen from the outer film, then the outer film on that.
  auto stack = [&](double r01, double r12, double r23) {
    const C r_inner = (r12 + r23 * e2) / (1.0 + r12 * r23 * e2);
    return std::norm((r01 + r_inner * e1) / (1.0 + r01 * r_inner * e1));
  };
  const double s = stack(rs(1.0, cos0, n1, c1), rs(n1, c1, n2, c2), rs(n2, c2, n3, c3));
  const double p = stack(rp(1.0, cos0, n1, c1), rp(n1, c1, n2, c2), rp(n2, c2, n3, c3));
  return 0.5 * (s + p);
}

double SpectralMaterial::fresnel(double wavelength_nm, double cos_theta_d) const {
  if (p_.fresnel == FresnelKind::kTwoFilms)
    return two_film_reflectance(wavelength_nm, cos_theta_d, p_.film_index, p_.film_thickness_nm,
                                p_.inner_film_index, p_.inner_film_thickness_nm, p_.substrate_index);
  if (p_.fresnel == FresnelKind::kThinFilm)
    return thin_film_reflectance(wavelength_nm, cos_theta_d, p_.film_index, p_.film_thickness_nm,
                                 p_.substrate_index);
  const double f0 = p_.f0(wavelength_nm);
  // [Schlick1994, Eq 15].
  return f0 + (1.0 - f0) * std::pow(1.0 - std::clamp(cos_theta_d, 0.0, 1.0), 5.0);
}

void SpectralMaterial::radiance_factor_spectral(const brdf::DirectionBatch& dirs,
                                                const std::vector<double>& grid_nm,
                                                Eigen::ArrayXXd& out) const {
  const auto n = static_cast<Eigen::Index>(dirs.size());
  const auto m = static_cast<Eigen::Index>(grid_nm.size());
  out.setZero(n, m);
  std::vector<double> diffuse(grid_nm.size());
  for (std::size_t k = 0; k < grid_nm.size(); ++k) diffuse[k] = p_.diffuse(grid_nm[k]);
  const double a2 = p_.alpha * p_.alpha;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d l(dirs.lx[i], dirs.ly[i], dirs.lz[i]);
    const Eigen::Vector3d v(dirs.vx[i], dirs.vy[i], dirs.vz[i]);
    if (l.z() <= 0.0 || v.z() <= 0.0) continue;
    const Eigen::Vector3d h = (l + v).normalized();
    const double cos_h = h.z();
    const double cos_d = std::clamp(l.dot(h), 0.0, 1.0);
    // GGX distribution [Walter2007, Eq 33] and separable Smith masking [Walter2007, Eq 34].
    const double t = cos_h * cos_h * (a2 - 1.0) + 1.0;
    const double d = a2 / (kPi * t * t);
    const double g = smith_g1_ggx(l.z(), p_.alpha) * smith_g1_ggx(v.z(), p_.alpha);
    // β = π f_r, f_r = D G F / (4 cos θ_i cos θ_r) [Walter2007, Eq 20].
    const double lobe = p_.specular_weight * kPi * d * g / (4.0 * l.z() * v.z());
    for (Eigen::Index k = 0; k < m; ++k)
      out(i, k) =
          diffuse[static_cast<std::size_t>(k)] + lobe * fresnel(grid_nm[static_cast<std::size_t>(k)], cos_d);
  }
}

nlohmann::json SpectralMaterial::to_json() const { return {{"material", p_.name}}; }

const std::vector<std::string>& builtin_material_names() {
  static const std::vector<std::string> names{"munsell-white", "cyan",       "magenta",    "red",
                                              "gold",          "blue-green", "pearl-stack"};
  return names;
}

bool builtin_material_goniochromatic(const std::string& name) {
  const auto& names = builtin_material_names();
  return std::find(names.begin(), names.end(), name) != names.end() &&
         builtin_material_params(name).fresnel != FresnelKind::kSchlick;
}

SpectralMaterialParams builtin_material_params(const std::string& name) {
  SpectralMaterialParams p;
  p.name = name;
  // A clear dielectric coat (n ≈ 1.5): F0 = ((n − 1)/(n + 1))² = 0.04, neutral.
  auto coat = [](double) { return 0.04; };
  if (name == "munsell-white") {
    p.diffuse = [](double l) { return 0.86 + 0.04 * sigmoid((l - 450.0) / 30.0); };
    p.f0 = coat;
    p.specular_weight = 0.25;
    p.alpha = 0.5;
    p.description =
        "near-Lambertian white (Munsell N9/-like), albedo 0.86 (blue) to 0.90 (red), a very faint broad "
        "gloss";
  } else if (name == "cyan") {
    p.diffuse = [](double l) {
      return 0.05 + 0.75 * sigmoid((575.0 - l) / 15.0) * sigmoid((l - 405.0) / 10.0);
    };
    p.f0 = coat;
    p.alpha = 0.3;
    p.description =
        "matt process cyan: reflects 420-560 nm, absorbs red; faint neutral gloss (F0 0.04, GGX alpha 0.3)";
  } else if (name == "magenta") {
    p.diffuse = [](double l) { return 0.06 + 0.78 * (1.0 - gauss(l, 545.0, 38.0)); };
    p.f0 = coat;
    p.alpha = 0.3;
    p.description =
        "matt process magenta: absorbs green around 545 nm; faint neutral gloss (F0 0.04, GGX alpha 0.3)";
  } else if (name == "red") {
    p.diffuse = [](double l) { return 0.05 + 0.80 * sigmoid((l - 600.0) / 12.0); };
    p.f0 = coat;
    p.alpha = 0.3;
    p.description = "matt process red: reflects above 600 nm; faint neutral gloss (F0 0.04, GGX alpha 0.3)";
  } else if (name == "gold") {
    p.diffuse = [](double l) { return 0.02 + 0.04 * sigmoid((l - 520.0) / 20.0); };
    p.f0 = [](double l) { return 0.25 + 0.70 * sigmoid((l - 510.0) / 25.0); };
    p.alpha = 0.12;
    p.description =
        "metallic gold: dark yellowish base (0.02-0.06) and a strong yellow specular lobe (Schlick F0 0.25 "
        "blue to 0.95 red, GGX alpha 0.12)";
  } else if (name == "blue-green") {
    p.diffuse = [](double l) { return 0.03 + 0.22 * gauss(l, 505.0, 35.0); };
    p.fresnel = FresnelKind::kThinFilm;
    p.film_index = 1.45;
    p.film_thickness_nm = 350.0;
    p.substrate_index = 2.4;
    p.alpha = 0.2;
    p.description =
        "goniochromatic: teal diffuse base and a thin-film interference lobe (n 1.45, 350 nm on n 2.4; GGX "
        "alpha 0.2) whose "
        "peak moves from ~510 nm near normal incidence to violet at grazing";
  } else if (name == "pearl-stack") {
    // A multilayer interference flake: titania over silica on mica, which no single film
    // reproduces (its spectrum has the fringes of two optical paths).
    p.diffuse = [](double l) { return 0.04 + 0.08 * sigmoid((l - 560.0) / 30.0); };
    p.fresnel = FresnelKind::kTwoFilms;
    p.film_index = 2.45;
    p.film_thickness_nm = 110.0;
    p.inner_film_index = 1.45;
    p.inner_film_thickness_nm = 260.0;
    p.substrate_index = 1.58;
    p.alpha = 0.25;
    p.description =
        "goniochromatic, two stacked films: a dark warm base and an interference lobe of titania (n 2.45, "
        "110 nm) over silica (n 1.45, 260 nm) on mica (n 1.58; GGX alpha 0.25) whose hue turns from "
        "magenta near normal incidence through red to gold at grazing";
  } else {
    std::string known;
    for (const auto& n : builtin_material_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("--material", 0, "", "unknown built-in material '" + name + "'; built-ins: " + known);
  }
  return p;
}

}  // namespace photogonio::simulate
