#include "photogonio/render/integrator.h"
#include "photogonio/core/terminal.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include "photogonio/brdf/sampling.h"
#include "photogonio/core/error.h"
#include "photogonio/render/sampler.h"
#include "photogonio/render/sobol_sampler.h"

namespace photogonio::render {

Sampling parse_sampling(const std::string& name) { return parse_enum<Sampling>(name, "--sampling"); }

std::string sampling_name(Sampling s) { return std::string(enum_name(s)); }

namespace {

constexpr int kMaxChannels = 16;
using Channels = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxChannels, 1>;

// Shading frame: x = normalize(Y × n) (the in-plane tangent of docs/90-design.md on the
// cylinder), y = n × x, z = n; falls back to X when n ∥ Y.
struct Frame {
  Eigen::Vector3d x, y, z;
  explicit Frame(const Eigen::Vector3d& n) : z(n) {
    x = Eigen::Vector3d::UnitY().cross(n);
    if (x.squaredNorm() < 1e-12) x = Eigen::Vector3d::UnitZ().cross(n);
    x.normalize();
    y = z.cross(x);
  }
  Eigen::Vector3d to_local(const Eigen::Vector3d& d) const { return {d.dot(x), d.dot(y), d.dot(z)}; }
  Eigen::Vector3d to_world(const Eigen::Vector3d& d) const { return d.x() * x + d.y() * y + d.z() * z; }
};

// Power heuristic with β = 2 [Veach1997, Eq 9.13].
double power_heuristic(double pdf_a, double pdf_b) {
  const double a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0.0 ? a / (a + b) : 0.0;
}

struct PathTracer {
  const Scene& scene;
  const RenderOptions& opt;
  int n;

  // Offsets a ray origin off the surface on the side of `dir`.
  Eigen::Vector3d offset(const Hit& h, const Eigen::Vector3d& dir) const {
    const double eps = 1e-6 * scene.scale + 1e-9 * h.point.norm();
    return h.point + (dir.dot(h.geometric_normal) >= 0.0 ? eps : -eps) * h.geometric_normal;
  }

  template <class Rng>
  Channels trace(Ray ray, Rng& rng, bool& hit_object) const {
    Channels radiance = Channels::Zero(n), throughput = Channels::Ones(n), f(n), le(n);
    const Environment* env = scene.environment.get();
    const bool sample_env = env && opt.sampling != Sampling::material;
    const bool hit_env = env && opt.sampling != Sampling::light;
    const bool env_cosine = env && env->constant();
    // The light strategy's density of a direction (l in the local frame, wl in the world).
    const auto env_pdf = [&](const Eigen::Vector3d& l, const Eigen::Vector3d& wl) {
      return env_cosine ? brdf::cosine_hemisphere_pdf(l) : env->pdf(wl);
    };
    double prev_pdf = 0.0;      // density of the material sample that produced `ray` (0 for camera rays)
    double prev_env_pdf = 0.0;  // the light strategy's density of that direction
    hit_object = false;
    for (int depth = 0;; ++depth) {
      Hit hit;
      if (!scene.intersect(ray, hit)) {
        if (env && (depth == 0 ? opt.environment_background : hit_env)) {
          env->radiance(ray.dir, le.data());
          const double w = (depth > 0 && sample_env) ? power_heuristic(prev_pdf, prev_env_pdf) : 1.0;
          radiance += throughput * le * w;
        }
        break;
      }
      if (depth == 0) hit_object = true;
      if (depth >= opt.max_bounces) break;
      const Frame frame(hit.shading_normal);
      const Eigen::Vector3d wo = frame.to_local(-ray.dir);
      if (!(wo.z() > 0.0)) break;
      const Reflectance& mat = *scene.materials[static_cast<std::size_t>(hit.material)];

      // Point lights: E = I cos θ / d².
      for (const auto& light : scene.point_lights) {
        const Eigen::Vector3d to = light.position - hit.point;
        const double d2 = to.squaredNorm(), d = std::sqrt(d2);
        const Eigen::Vector3d wl = to / d, l = frame.to_local(wl);
        if (l.z() <= 0.0 || wl.dot(hit.geometric_normal) <= 0.0) continue;
        const Ray shadow{offset(hit, wl), wl};
        if (scene.occluded(shadow, d * (1.0 - 1e-9))) continue;
        mat.eval(l, wo, f.data());
        for (int c = 0; c < n; ++c) radiance[c] += throughput[c] * f[c] * light.intensity[c] * l.z() / d2;
      }
      // Directional lights: E = E⊥ cos θ.
      for (const auto& light : scene.directional_lights) {
        const Eigen::Vector3d l = frame.to_local(light.direction);
        if (l.z() <= 0.0 || light.direction.dot(hit.geometric_normal) <= 0.0) continue;
        if (scene.occluded({offset(hit, light.direction), light.direction},
                           std::numeric_limits<double>::infinity()))
          continue;
        mat.eval(l, wo, f.data());
        for (int c = 0; c < n; ++c) radiance[c] += throughput[c] * f[c] * light.irradiance[c] * l.z();
      }
      // Environment sampling (next-event estimation), MIS-weighted against the material's density.
      double ue1 = 0.0, ue2 = 0.0;
      rng.next2d(ue1, ue2);
      if (sample_env) {
        Eigen::Vector3d wl, l;
        double pdf_l = 0.0;
        bool drawn = false;
        if (env_cosine) {
          l = brdf::sample_cosine_hemisphere(ue1, ue2);
          pdf_l = brdf::cosine_hemisphere_pdf(l);
          wl = frame.to_world(l);
          drawn = pdf_l > 0.0;
        } else if (env->sample(ue1, ue2, wl, pdf_l)) {
          l = frame.to_local(wl);
          drawn = true;
        }
        if (drawn) {
          if (l.z() > 0.0 && wl.dot(hit.geometric_normal) > 0.0 &&
              !scene.occluded({offset(hit, wl), wl}, std::numeric_limits<double>::infinity())) {
            mat.eval(l, wo, f.data());
            env->radiance(wl, le.data());
            const double w = opt.sampling == Sampling::mis ? power_heuristic(pdf_l, mat.pdf(wo, l)) : 1.0;
            radiance += throughput * f * le * (l.z() * w / pdf_l);
          }
        }
      }
      // Material sampling: continues the path.
      double um1 = 0.0, um2 = 0.0;
      rng.next2d(um1, um2);
      if (depth + 1 >= opt.max_bounces && !hit_env) break;
      Eigen::Vector3d l;
      double pdf_m = 0.0;
      if (!mat.sample(wo, um1, um2, l, pdf_m) || !(pdf_m > 0.0) || !(l.z() > 0.0)) break;
      mat.eval(l, wo, f.data());
      throughput *= f * (l.z() / pdf_m);
      if (!(throughput.maxCoeff() > 0.0) || !throughput.allFinite()) break;
      const Eigen::Vector3d wl = frame.to_world(l);
      if (wl.dot(hit.geometric_normal) <= 0.0) break;
      ray = {offset(hit, wl), wl};
      prev_pdf = pdf_m;
      prev_env_pdf = sample_env ? env_pdf(l, wl) : 0.0;
      // After the last bounce only the environment hit is counted (no further scattering).
      if (depth + 1 >= opt.max_bounces) {
        Hit h2;
        if (!scene.intersect(ray, h2) && hit_env) {
          env->radiance(ray.dir, le.data());
          radiance += throughput * le * (sample_env ? power_heuristic(prev_pdf, prev_env_pdf) : 1.0);
        }
        break;
      }
    }
    return radiance;
  }
};

}  // namespace

RenderImage render(const Scene& scene, const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(scene.channel_count());
  if (n <= 0 || n > kMaxChannels)
    throw InputError("render", 0, "channels", "1 to " + std::to_string(kMaxChannels) + " channels supported");
  for (const auto& m : scene.materials)
    if (static_cast<int>(m->channel_count()) != n)
      throw InputError("render", 0, "channels", "materials differ in channels");
  if (options.samples_per_pixel < 1) throw InputError("--spp", 0, "", "at least 1 sample per pixel");
  if (options.max_bounces < 1) throw InputError("--bounces", 0, "", "at least 1 bounce");
  const auto& cam = scene.camera;
  RenderImage img;
  img.width = cam.width_px;
  img.height = cam.height_px;
  img.channels = n;
  img.channel_names = scene.materials.front()->channels();
  const std::size_t pixels = static_cast<std::size_t>(img.width) * img.height;
  std::vector<double> sum(pixels * n, 0.0);
  img.object.assign(pixels, 0);

  std::unique_ptr<tbb::global_control> limit;
  if (options.threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(options.threads));
  const int total = options.samples_per_pixel;
  const int per_pass = options.samples_per_pass > 0 ? options.samples_per_pass : std::max(1, total / 16);
  const PathTracer tracer{scene, options, n};
  for (int done = 0; done < total;) {
    const int first = done, last = std::min(total, done + per_pass);
    tbb::parallel_for(0, img.height, [&](int y) {
      for (int x = 0; x < img.width; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * img.width + x;
        double* acc = &sum[p * n];
        const auto one_sample = [&](auto& rng) {
          double u_x = 0.0, u_y = 0.0;
          rng.next2d(u_x, u_y);
          const double jx = options.jitter ? u_x - 0.5 : 0.0, jy = options.jitter ? u_y - 0.5 : 0.0;
          bool hit = false;
          const Channels L = tracer.trace(cam.ray(x + jx, y + jy), rng, hit);
          if (hit) img.object[p] = 1;
          for (int c = 0; c < n; ++c)
            if (std::isfinite(L[c])) acc[c] += L[c];
        };
        for (int s = first; s < last; ++s) {
          if (options.sequence == SampleSequence::sobol) {
            SobolSampler rng(options.seed, p, static_cast<std::uint64_t>(s));
            one_sample(rng);
          } else {
            Sampler rng(options.seed, p, static_cast<std::uint64_t>(s));
            one_sample(rng);
          }
        }
      }
    });
    done = last;
    if (options.progress) options.progress(done, total);
  }
  img.radiance.resize(pixels * n);
  for (std::size_t k = 0; k < sum.size(); ++k) img.radiance[k] = static_cast<float>(sum[k] / total);
  img.samples_per_pixel = total;
  img.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return img;
}

std::function<void(int, int)> stderr_progress_bar(const std::string& label) {
  const auto start = std::chrono::steady_clock::now();
  const bool terminal = stderr_is_terminal();
  return [label, start, terminal](int done, int total) {
    if (!terminal && done < total) return;  // a log gets the finished line only
    const int width = 30, filled = total > 0 ? width * done / total : width;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << (terminal ? "\r" : "") << label << " [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), ' ') << "] "
              << (100 * done / std::max(1, total)) << "% " << done << "/" << total << " spp " << std::fixed;
    std::cerr.precision(1);
    std::cerr << t << " s" << (done >= total ? "\n" : "") << std::flush;
  };
}

}  // namespace photogonio::render
