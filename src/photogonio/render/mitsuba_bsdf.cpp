#include "photogonio/render/mitsuba_bsdf.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/render/sampler.h"

namespace photogonio::render {

std::string distribution_name(MicrofacetDistribution d) { return std::string(enum_name(d)); }

double fresnel_conductor(double cos_theta_i, double eta, double k) {
  const double c = std::clamp(cos_theta_i, 0.0, 1.0);
  const double s2 = 1.0 - c * c;
  const std::complex<double> n(eta, k);
  // n cosθ_t = √(n² − sin²θ_i) (Snell's law with a complex index; principal root: Im ≥ 0).
  const std::complex<double> n_cos_t = std::sqrt(n * n - s2);
  const std::complex<double> r_s = (c - n_cos_t) / (c + n_cos_t);
  // r_p = (n² cosθ_i − n cosθ_t) / (n² cosθ_i + n cosθ_t) ([Born1999, §1.5.2, Eq 21], multiplied
  // by n).
  const std::complex<double> r_p = (n * n * c - n_cos_t) / (n * n * c + n_cos_t);
  if (!(std::abs(c + n_cos_t) > 0.0) || !(std::abs(n * n * c + n_cos_t) > 0.0)) return 1.0;
  return 0.5 * (std::norm(r_s) + std::norm(r_p));
}

ConductorIndex conductor_nearest_schlick(double f0) {
  const double r = std::clamp(f0, 0.0, 0.999), sr = std::sqrt(r);
  auto index = [&](double g) {
    ConductorIndex c;
    c.eta = g * (1.0 - r) / (1.0 + r) + (1.0 - g) * (1.0 + sr) / (1.0 - sr);
    c.k = std::sqrt(
        std::max(0.0, (r * (c.eta + 1.0) * (c.eta + 1.0) - (c.eta - 1.0) * (c.eta - 1.0)) / (1.0 - r)));
    return c;
  };
  auto cost = [&](double g) {
    const ConductorIndex c = index(g);
    double sum = 0.0;
    const int n = 256;
    for (int i = 0; i < n; ++i) {
      const double cos_t = (i + 0.5) / n;
      const double d = fresnel_conductor(cos_t, c.eta, c.k) - (r + (1.0 - r) * std::pow(1.0 - cos_t, 5));
      sum += d * d * cos_t;
    }
    return sum;
  };
  const int grid = 100;
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= grid; ++i)
    if (const double c = cost(static_cast<double>(i) / grid); c < best_cost) {
      best_cost = c;
      best = i;
    }
  // Golden-section search between the neighbours of the best grid point [Press2007, §10.2].
  double a = std::max(0, best - 1) / static_cast<double>(grid),
         b = std::min(grid, best + 1) / static_cast<double>(grid);
  const double q = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 40; ++it) {
    const double x1 = b - q * (b - a), x2 = a + q * (b - a);
    if (cost(x1) < cost(x2))
      b = x2;
    else
      a = x1;
  }
  const double g = 0.5 * (a + b);
  return cost(g) <= best_cost ? index(g) : index(static_cast<double>(best) / grid);
}

double microfacet_d(MicrofacetDistribution d, double alpha, const Eigen::Vector3d& h) {
  const double c2 = h.z() * h.z();
  if (!(h.z() > 0.0)) return 0.0;
  const double a2 = alpha * alpha;
  const double s2 = h.x() * h.x() + h.y() * h.y();
  if (d == MicrofacetDistribution::beckmann)  // [Walter2007, Eq 25]
    return std::exp(-s2 / (c2 * a2)) / (kPi * a2 * c2 * c2);
  const double t = s2 / a2 + c2;  // [Walter2007, Eq 33] (Trowbridge–Reitz form)
  return 1.0 / (kPi * a2 * t * t);
}

double microfacet_g1(MicrofacetDistribution d, double alpha, const Eigen::Vector3d& w,
                     const Eigen::Vector3d& h) {
  if (w.dot(h) * w.z() <= 0.0) return 0.0;  // the back of a facet is never seen
  const double xy2 = alpha * alpha * (w.x() * w.x() + w.y() * w.y());
  if (xy2 == 0.0) return 1.0;
  const double tan2_alpha2 = xy2 / (w.z() * w.z());
  if (d == MicrofacetDistribution::beckmann) {
    // [Walter2007, Eq 27]: rational approximation of the Beckmann Smith G₁, a = 1/(α tanθ).
    const double a = 1.0 / std::sqrt(tan2_alpha2);
    if (a >= 1.6) return 1.0;
    return (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a);
  }
  return 2.0 / (1.0 + std::sqrt(1.0 + tan2_alpha2));  // [Walter2007, Eq 34]
}

double MitsubaStandIn::lobe(const Eigen::Vector3d& l, const Eigen::Vector3d& v, std::size_t c) const {
  if (!(l.z() > 0.0 && v.z() > 0.0)) return 0.0;
  const Eigen::Vector3d h = (l + v).normalized();
  const double dg = microfacet_d(distribution, alpha, h) * microfacet_g1(distribution, alpha, l, h) *
                    microfacet_g1(distribution, alpha, v, h) / (4.0 * l.z() * v.z());
  if (unit_fresnel) return dg;
  return dg * fresnel_conductor(v.dot(h), eta[c], k[c]);
}

double MitsubaStandIn::eval(const Eigen::Vector3d& l, const Eigen::Vector3d& v, std::size_t c) const {
  if (!(l.z() > 0.0 && v.z() > 0.0)) return 0.0;
  double f = diffuse[c] / kPi;
  if (specular[c] != 0.0) f += specular[c] * lobe(l, v, c);
  return f;
}

ComparisonPairs comparison_pairs(std::size_t count, std::uint64_t seed) {
  // Stratified, jittered points in [Rusinkiewicz1998]'s half/difference angles: θ_h = (π/2) u³
  // (dense near the specular peak), θ_d = (π/2) u, φ_d = 2π u on an n_h × n × n grid (n_h = 2n),
  // φ_h = 2π u random. dω_l dω_v = 4 cosθ_d dω_h dω_d ([Rusinkiewicz1998, §3]; [Walter2007],
  // Eq 14 for the Jacobian of the half vector).
  const auto n = static_cast<std::size_t>(std::max(2.0, std::cbrt(static_cast<double>(count) / 2.0)));
  const std::size_t nh = 2 * n, total = nh * n * n;
  ComparisonPairs p;
  p.dirs.resize(total);
  p.weight = Eigen::ArrayXd::Zero(static_cast<Eigen::Index>(total));
  std::size_t i = 0;
  for (std::size_t a = 0; a < nh; ++a)
    for (std::size_t b = 0; b < n; ++b)
      for (std::size_t c = 0; c < n; ++c, ++i) {
        Sampler rng(seed, 0x6d697473ULL, i);
        const double u1 = (static_cast<double>(a) + rng.next()) / static_cast<double>(nh);
        const double u2 = (static_cast<double>(b) + rng.next()) / static_cast<double>(n);
        const double u3 = (static_cast<double>(c) + rng.next()) / static_cast<double>(n);
        const double phi_h = 2.0 * kPi * rng.next();
        const double th = 0.5 * kPi * u1 * u1 * u1, td = 0.5 * kPi * u2, pd = 2.0 * kPi * u3;
        const Eigen::Vector3d d(std::sin(td) * std::cos(pd), std::sin(td) * std::sin(pd), std::cos(td));
        // Frame of h: rotate by θ_h about y, then by φ_h about z.
        auto to_world = [&](const Eigen::Vector3d& w) {
          const double x1 = w.x() * std::cos(th) + w.z() * std::sin(th),
                       z1 = -w.x() * std::sin(th) + w.z() * std::cos(th);
          return Eigen::Vector3d(x1 * std::cos(phi_h) - w.y() * std::sin(phi_h),
                                 x1 * std::sin(phi_h) + w.y() * std::cos(phi_h), z1);
        };
        const Eigen::Vector3d v = to_world(d).normalized();
        const Eigen::Vector3d l = to_world(Eigen::Vector3d(-d.x(), -d.y(), d.z())).normalized();
        p.dirs.set(i, l, v);
        if (!(l.z() > 1e-9 && v.z() > 1e-9)) continue;
        const double jacobian = 1.5 * kPi * u1 * u1 * std::sin(th) * std::sin(td) * 4.0 * std::cos(td);
        p.weight[static_cast<Eigen::Index>(i)] = jacobian * l.z() * l.z() * v.z() * v.z();
      }
  return p;
}

double relative_error(const MitsubaStandIn& s, const ComparisonPairs& pairs, const Eigen::ArrayXXd& target) {
  double num = 0.0, den = 0.0;
  for (Eigen::Index i = 0; i < target.rows(); ++i) {
    const double w = pairs.weight[i];
    if (w == 0.0) continue;
    const Eigen::Vector3d l(pairs.dirs.lx[i], pairs.dirs.ly[i], pairs.dirs.lz[i]);
    const Eigen::Vector3d v(pairs.dirs.vx[i], pairs.dirs.vy[i], pairs.dirs.vz[i]);
    for (Eigen::Index c = 0; c < target.cols(); ++c) {
      const double t = target(i, c);
      const double d = s.eval(l, v, static_cast<std::size_t>(c)) - t;
      num += w * d * d;
      den += w * t * t;
    }
  }
  return den > 0.0 ? std::sqrt(num / den) : 0.0;
}

namespace {

// Per-channel non-negative weighted least squares of t ≈ a/π + b g; returns the summed cost.
// With no_diffuse, D_c = 0 (a model without a diffuse term stays a pure conductor).
double solve_weights(const ComparisonPairs& pairs, const Eigen::ArrayXXd& target, const Eigen::ArrayXXd& lobe,
                     bool no_diffuse, MitsubaStandIn& s) {
  const auto& w = pairs.weight;
  double cost = 0.0;
  for (Eigen::Index c = 0; c < target.cols(); ++c) {
    const Eigen::ArrayXd t = target.col(c), g = lobe.col(c);
    const double s11 = w.sum() / (kPi * kPi), s12 = (w * g).sum() / kPi, s22 = (w * g * g).sum();
    const double r1 = (w * t).sum() / kPi, r2 = (w * g * t).sum();
    double a = 0.0, b = 0.0;
    const double det = s11 * s22 - s12 * s12;
    if (det > 1e-14 * s11 * s22) {
      a = (r1 * s22 - r2 * s12) / det;
      b = (s11 * r2 - s12 * r1) / det;
    }
    if (no_diffuse || !(det > 1e-14 * s11 * s22) || a < 0.0 || b < 0.0) {
      // The best of the two one-term solutions (each clamped at 0).
      const double a_only = std::max(0.0, r1 / s11);
      const double b_only = s22 > 0.0 ? std::max(0.0, r2 / s22) : 0.0;
      const double cost_a = -2.0 * a_only * r1 + a_only * a_only * s11;
      const double cost_b = -2.0 * b_only * r2 + b_only * b_only * s22;
      if (cost_a <= cost_b && !no_diffuse) {
        a = a_only;
        b = 0.0;
      } else {
        a = 0.0;
        b = b_only;
      }
    }
    s.diffuse[static_cast<std::size_t>(c)] = a;
    s.specular[static_cast<std::size_t>(c)] = b;
    const Eigen::ArrayXd d = a / kPi + b * g - t;
    cost += (w * d * d).sum();
  }
  return cost;
}

Eigen::ArrayXXd lobe_values(const MitsubaStandIn& s, const ComparisonPairs& pairs, Eigen::Index channels) {
  const auto n = static_cast<Eigen::Index>(pairs.dirs.size());
  Eigen::ArrayXXd g(n, channels);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d l(pairs.dirs.lx[i], pairs.dirs.ly[i], pairs.dirs.lz[i]);
    const Eigen::Vector3d v(pairs.dirs.vx[i], pairs.dirs.vy[i], pairs.dirs.vz[i]);
    if (pairs.weight[i] == 0.0) {
      g.row(i).setZero();
      continue;
    }
    if (s.unit_fresnel) {
      g.row(i).setConstant(s.lobe(l, v, 0));
    } else {
      for (Eigen::Index c = 0; c < channels; ++c) g(i, c) = s.lobe(l, v, static_cast<std::size_t>(c));
    }
  }
  return g;
}

// Fits α (and D_c, S_c) for a fixed distribution and Fresnel; returns the cost.
double fit_alpha(MitsubaStandIn& s, const ComparisonPairs& pairs, const Eigen::ArrayXXd& target,
                 bool no_diffuse, double alpha_max = 1.5) {
  auto cost_at = [&](double log_alpha) {
    s.alpha = std::exp(log_alpha);
    return solve_weights(pairs, target, lobe_values(s, pairs, target.cols()), no_diffuse, s);
  };
  const double lo = std::log(0.002), hi = std::log(alpha_max);
  const int grid = 36;
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= grid; ++k) {
    const double c = cost_at(lo + (hi - lo) * k / grid);
    if (c < best_cost) {
      best_cost = c;
      best = k;
    }
  }
  // Golden-section search between the neighbours of the best grid point
  // [Press2007, §10.2].
  double a = lo + (hi - lo) * std::max(0, best - 1) / grid,
         b = lo + (hi - lo) * std::min(grid, best + 1) / grid;
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - r * (b - a), x2 = a + r * (b - a);
  double f1 = cost_at(x1), f2 = cost_at(x2);
  for (int it = 0; it < 40; ++it) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - r * (b - a);
      f1 = cost_at(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + r * (b - a);
      f2 = cost_at(x2);
    }
  }
  const double x = f1 < f2 ? x1 : x2;
  const double final_cost = cost_at(x);
  if (final_cost <= best_cost) return final_cost;
  return cost_at(lo + (hi - lo) * best / grid);
}

bool has_param(const brdf::Model& m, const std::string& name) {
  for (const auto& s : m.param_specs())
    if (s.name == name) return true;
  return false;
}

// The model's f0 per channel in output channels: to_output · f0 clamped to a usable range.
std::vector<double> output_f0(const Eigen::VectorXd& f0_model, const Eigen::MatrixXd& to_output) {
  const Eigen::VectorXd f0 = to_output * f0_model;
  std::vector<double> out(static_cast<std::size_t>(f0.size()));
  for (Eigen::Index c = 0; c < f0.size(); ++c)
    out[static_cast<std::size_t>(c)] = std::clamp(f0[c], 1e-6, 0.98);
  return out;
}

std::string join(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(4);
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return s.str();
}

}  // namespace

namespace {

// The model's f in output channels on the comparison pairs.
Eigen::ArrayXXd output_target(const brdf::Model& model, const Eigen::MatrixXd& to_output,
                              const ComparisonPairs& pairs) {
  const auto nc = static_cast<Eigen::Index>(model.channel_count());
  if (to_output.cols() != nc)
    throw InputError("--colour", 0, "", "the colour transform does not match the model's channels");
  Eigen::ArrayXXd f(static_cast<Eigen::Index>(pairs.dirs.size()), nc);
  model.eval(pairs.dirs, f);
  const Eigen::ArrayXXd target = (f.matrix() * to_output.transpose()).array();
  if (!target.allFinite()) throw ComputeError("the model's BRDF is not finite on the comparison directions");
  return target;
}

bool without_diffuse(const brdf::Model& model) {
  bool no_diffuse = has_param(model, "kd");
  for (std::size_t c = 0; no_diffuse && c < model.channel_count(); ++c)
    no_diffuse = model.param("kd", c) == 0.0;
  return no_diffuse;
}

}  // namespace

StandInFit fit_unit_fresnel_standin(const brdf::Model& model, const Eigen::MatrixXd& to_output,
                                    std::size_t n_pairs, std::uint64_t seed,
                                    MicrofacetDistribution distribution, double alpha_max) {
  const ComparisonPairs pairs = comparison_pairs(n_pairs, seed);
  const Eigen::ArrayXXd target = output_target(model, to_output, pairs);
  StandInFit fit;
  auto& s = fit.standin;
  const auto out_c = static_cast<std::size_t>(to_output.rows());
  s.diffuse.assign(out_c, 0.0);
  s.specular.assign(out_c, 0.0);
  s.distribution = distribution;
  s.unit_fresnel = true;
  const brdf::StandInRecipe recipe = model.stand_in_recipe();
  if (recipe.exact_diffuse) {
    Eigen::VectorXd kd(static_cast<Eigen::Index>(model.channel_count()));
    for (Eigen::Index c = 0; c < kd.size(); ++c) kd[c] = model.param("kd", static_cast<std::size_t>(c));
    const Eigen::VectorXd d = to_output * kd;
    for (std::size_t c = 0; c < out_c; ++c) s.diffuse[c] = d[static_cast<Eigen::Index>(c)];
    fit.exact = true;
    fit.mapping = recipe.mapping;
  } else {
    fit_alpha(s, pairs, target, without_diffuse(model), alpha_max);
    fit.mapping = "diffuse + " + distribution_name(distribution) +
                  " microfacet lobe without Fresnel factor, weights and alpha fitted by least squares";
  }
  fit.relative_error = relative_error(s, pairs, target);
  return fit;
}

StandInFit fit_mitsuba_standin(const brdf::Model& model, const Eigen::MatrixXd& to_output,
                               std::size_t n_pairs, std::uint64_t seed) {
  const auto nc = static_cast<Eigen::Index>(model.channel_count());
  const Eigen::Index out_c = to_output.rows();
  StandInFit fit;
  auto& s = fit.standin;
  s.diffuse.assign(static_cast<std::size_t>(out_c), 0.0);
  s.specular.assign(static_cast<std::size_t>(out_c), 0.0);

  const ComparisonPairs pairs = comparison_pairs(n_pairs, seed);
  const Eigen::ArrayXXd target = output_target(model, to_output, pairs);

  const brdf::StandInRecipe recipe = model.stand_in_recipe();
  if (recipe.exact_diffuse) {
    Eigen::VectorXd kd(nc);
    for (Eigen::Index c = 0; c < nc; ++c) kd[c] = model.param("kd", static_cast<std::size_t>(c));
    const Eigen::VectorXd d = to_output * kd;
    for (Eigen::Index c = 0; c < out_c; ++c) s.diffuse[static_cast<std::size_t>(c)] = d[c];
    fit.exact = true;
    fit.mapping = recipe.mapping;
    fit.relative_error = relative_error(s, pairs, target);
    return fit;
  }

  if (!recipe.fresnel_f0.empty()) {
    if (recipe.fresnel_f0.size() != static_cast<std::size_t>(nc))
      throw std::logic_error("stand_in_recipe: one F0 per model channel expected");
    const Eigen::VectorXd f0 = Eigen::Map<const Eigen::VectorXd>(recipe.fresnel_f0.data(), nc);
    s.unit_fresnel = false;
    for (double x : output_f0(f0, to_output)) {
      if (recipe.fresnel_schlick) {
        const ConductorIndex c = conductor_nearest_schlick(x);
        s.eta.push_back(c.eta);
        s.k.push_back(c.k);
      } else {
        s.eta.push_back((1.0 + std::sqrt(x)) / (1.0 - std::sqrt(x)));  // inverse of f0 = ((η−1)/(η+1))²
        s.k.push_back(0.0);
      }
    }
  }
  const std::vector<MicrofacetDistribution>& candidates = recipe.distributions;
  if (candidates.empty()) throw std::logic_error("stand_in_recipe: no microfacet distribution to try");
  fit.mapping = recipe.mapping;
  if (const auto at = fit.mapping.find("{eta}"); at != std::string::npos)
    fit.mapping.replace(at, 5, join(s.eta));
  if (const auto at = fit.mapping.find("{k}"); at != std::string::npos) fit.mapping.replace(at, 3, join(s.k));

  // A model whose diffuse part is zero (a metal) stays a pure roughconductor.
  const bool no_diffuse = without_diffuse(model);
  double best_cost = std::numeric_limits<double>::infinity();
  MitsubaStandIn best;
  for (auto d : candidates) {
    MitsubaStandIn trial = s;
    trial.distribution = d;
    const double cost = fit_alpha(trial, pairs, target, no_diffuse);
    if (cost < best_cost) {
      best_cost = cost;
      best = trial;
    }
  }
  s = best;
  fit.relative_error = relative_error(s, pairs, target);
  return fit;
}

}  // namespace photogonio::render
