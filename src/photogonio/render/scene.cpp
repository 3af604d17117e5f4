#include "photogonio/render/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/render/test_object.h"

namespace photogonio::render {

Ray PinholeCamera::ray(double x, double y) const {
  const Eigen::Vector3d right = forward.cross(up);
  const Eigen::Vector3d d =
      forward + ((x - principal_x_px) / focal_px) * right - ((y - principal_y_px) / focal_px) * up;
  return {position, d.normalized()};
}

PinholeCamera look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target, int width_px,
                      int height_px, double vertical_fov_deg) {
  PinholeCamera cam;
  cam.position = position;
  cam.forward = (target - position).normalized();
  Eigen::Vector3d right = cam.forward.cross(Eigen::Vector3d::UnitY());
  if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitX();
  right.normalize();
  cam.up = right.cross(cam.forward).normalized();
  cam.width_px = width_px;
  cam.height_px = height_px;
  cam.focal_px = 0.5 * height_px / std::tan(0.5 * deg_to_rad(vertical_fov_deg));
  cam.principal_x_px = 0.5 * (width_px - 1);
  cam.principal_y_px = 0.5 * (height_px - 1);
  return cam;
}

bool Scene::intersect(const Ray& ray, Hit& hit) const {
  bool found = false;
  const double t_min = 1e-7 * scale;
  for (const auto& s : shapes) found = s->intersect(ray, t_min, hit) || found;
  return found;
}

bool Scene::occluded(const Ray& ray, double t_max) const {
  const double t_min = 1e-7 * scale;
  for (const auto& s : shapes)
    if (s->occluded(ray, t_min, t_max)) return true;
  return false;
}

std::size_t Scene::channel_count() const {
  return materials.empty() ? 0 : materials.front()->channel_count();
}

double Scene::white_radiance() const {
  // Candidate normals: the lights' directions and a Fibonacci sphere.
  std::vector<Eigen::Vector3d> normals;
  for (const auto& l : directional_lights) normals.push_back(l.direction);
  for (const auto& l : point_lights) normals.push_back(l.position.normalized());
  const int n_fib = environment ? 48 : 0;
  for (int k = 0; k < n_fib; ++k) {
    const double y = 1.0 - 2.0 * (k + 0.5) / n_fib, r = std::sqrt(std::max(0.0, 1.0 - y * y));
    const double phi = k * kPi * (3.0 - std::sqrt(5.0));
    normals.emplace_back(r * std::cos(phi), y, r * std::sin(phi));
  }
  double best = 0.0;
  for (const auto& n : normals) {
    double e = 0.0;
    for (const auto& l : directional_lights) e += std::max(0.0, n.dot(l.direction)) * l.irradiance[0];
    for (const auto& l : point_lights) {
      const Eigen::Vector3d d = l.position;  // towards the light from the origin
      e += std::max(0.0, n.dot(d.normalized())) * l.intensity[0] / d.squaredNorm();
    }
    if (environment) {
      const auto env_e = environment->irradiance(n);
      double mean = 0.0;
      for (double v : env_e) mean += v;
      e += mean / static_cast<double>(env_e.size());
    }
    best = std::max(best, e);
  }
  return best > 0.0 ? best / kPi : 1.0;
}

Eigen::Vector3d light_direction(const std::vector<double>& xyz, const std::string& field) {
  if (xyz.size() != 3) throw InputError(field, 0, "", "three numbers x,y,z expected");
  const Eigen::Vector3d d(xyz[0], xyz[1], xyz[2]);
  if (!d.allFinite() || !(d.norm() > 0.0))
    throw InputError(field, 0, "", "the light's direction must be a finite non-zero vector x,y,z");
  return d.normalized();
}

namespace {

// The light's strength must be a finite number >= 0 and a point or directional light's direction
// a finite non-zero vector: otherwise the image would be black or NaN without a word.
void validate_lighting(const LightingSpec& spec) {
  if (!std::isfinite(spec.strength) || spec.strength < 0.0)
    throw InputError(
        "--strength", 0, "",
        "the lighting's strength must be a finite number >= 0, not " + std::to_string(spec.strength));
  if ((spec.kind == "point" || spec.kind == "directional") &&
      (!spec.direction.allFinite() || !(spec.direction.norm() > 0.0)))
    throw InputError("--light-dir", 0, "", "the light's direction must be a finite non-zero vector x,y,z");
}

void add_lighting(Scene& scene, const LightingSpec& spec, std::size_t channels, double light_distance) {
  validate_lighting(spec);
  const auto n = static_cast<int>(channels);
  const std::vector<double> white(channels, 1.0);
  auto times = [](std::vector<double> v, double f) {
    for (auto& x : v) x *= f;
    return v;
  };
  if (spec.kind == "studio") {
    auto env = studio_environment(n);
    if (spec.strength != 1.0) env.scale(spec.strength);
    scene.environment = std::make_shared<const Environment>(std::move(env));
  } else if (spec.kind == "uniform") {
    scene.environment = std::make_shared<const Environment>(uniform_environment(n, spec.strength));
  } else if (spec.kind == "point") {
    // Intensity π d² · strength: a white diffuser facing the light at the origin has radiance = strength.
    const Eigen::Vector3d pos = spec.direction.normalized() * light_distance;
    scene.point_lights.push_back({pos, times(white, kPi * pos.squaredNorm() * spec.strength)});
  } else if (spec.kind == "directional") {
    scene.directional_lights.push_back({spec.direction.normalized(), times(white, kPi * spec.strength)});
  } else if (std::filesystem::path(spec.kind).has_extension()) {
    auto env = load_environment(spec.kind, n);
    if (spec.strength != 1.0) env.scale(spec.strength);
    scene.environment = std::make_shared<const Environment>(std::move(env));
  } else {
    throw InputError("--light", 0, "",
                     "unknown lighting '" + spec.kind +
                         "' (studio, uniform, point, directional, setup, or an .exr/.hdr map)");
  }
}

}  // namespace

Scene sphere_scene(std::shared_ptr<const Reflectance> material, const SceneOptions& options) {
  Scene s;
  s.name = "sphere";
  s.materials = {std::move(material)};
  s.material_roles = {"material"};
  s.shapes.push_back(std::make_shared<Sphere>(Eigen::Vector3d::Zero(), 1.0, 0));
  s.camera = look_at({0, 0, 5}, {0, 0, 0}, options.width_px, options.height_px, 26.0);
  s.scale = 1.0;
  add_lighting(s, options.lighting, s.channel_count(), 10.0);
  return s;
}

Scene object_scene(std::shared_ptr<const Reflectance> material, const SceneOptions& options) {
  Scene s;
  s.name = "object";
  s.materials = {std::move(material)};
  s.material_roles = {"material"};
  s.shapes.push_back(std::make_shared<Mesh>(make_test_object(), 0));
  const double elevation = deg_to_rad(28.0), distance = 5.0;
  s.camera = look_at({0, distance * std::sin(elevation), distance * std::cos(elevation)}, {0, -0.05, 0},
                     options.width_px, options.height_px, 27.0);
  s.scale = 1.0;
  add_lighting(s, options.lighting, s.channel_count(), 10.0);
  return s;
}

Scene cylinder_scene(std::shared_ptr<const Reflectance> material, const geometry::Setup& setup,
                     const SceneOptions& options) {
  Scene s;
  s.name = "cylinder";
  const auto channels = material->channels();
  s.materials = {std::move(material),
                 std::make_shared<LambertReflectance>(channels, std::vector<double>{1.0}),
                 std::make_shared<LambertReflectance>(channels, std::vector<double>{0.18})};
  s.material_roles = {"material", "reference white", "cylinder"};
  const double r = setup.cylinder.radius_mm;
  s.shapes.push_back(
      std::make_shared<Cylinder>(r, 150.0, 2, std::vector<CylinderBand>{{0.0, 60.0, 0}, {-60.0, -10.0, 1}}));
  const auto& cam = setup.camera;
  const double k = static_cast<double>(options.width_px) / cam.width_px;
  s.camera.position = Eigen::Vector3d(0, 0, cam.distance_mm);
  s.camera.forward = -Eigen::Vector3d::UnitZ();
  s.camera.up = Eigen::Vector3d::UnitY();
  s.camera.width_px = options.width_px;
  s.camera.height_px = std::max(1, static_cast<int>(std::lround(cam.height_px * k)));
  s.camera.focal_px = cam.focal_px * k;
  // Pixel centres scale about the image's corner: centre (c) of the source maps to (c + ½)k − ½.
  s.camera.principal_x_px = (cam.principal_x_px + 0.5) * k - 0.5;
  s.camera.principal_y_px = (cam.principal_y_px + 0.5) * k - 0.5;
  s.scale = r;
  if (options.lighting.kind == "setup") {
    validate_lighting(options.lighting);
    if (setup.lights.empty()) throw InputError("setup", 0, "light", "the setup has no light");
    const auto& light =
        options.lighting.light_id.empty() ? setup.lights.front() : setup.light(options.lighting.light_id);
    const double th = deg_to_rad(light.theta_deg), el = deg_to_rad(light.elevation_deg);
    // Light position d_L (sin θ_L cos e, sin e, cos θ_L cos e) (the world frame of
    // docs/90-design.md).
    const Eigen::Vector3d pos = light.distance_mm * Eigen::Vector3d(std::sin(th) * std::cos(el), std::sin(el),
                                                                    std::cos(th) * std::cos(el));
    s.point_lights.push_back(
        {pos, std::vector<double>(channels.size(),
                                  kPi * light.distance_mm * light.distance_mm * options.lighting.strength)});
  } else {
    add_lighting(s, options.lighting, channels.size(), 1922.0);
  }
  return s;
}

Scene make_scene(const std::string& name, std::shared_ptr<const Reflectance> material,
                 const SceneOptions& options, const geometry::Setup* setup) {
  if (name == "sphere") return sphere_scene(std::move(material), options);
  if (name == "object") return object_scene(std::move(material), options);
  if (name == "cylinder") {
    const geometry::Setup fallback = geometry::default_setup();
    return cylinder_scene(std::move(material), setup ? *setup : fallback, options);
  }
  throw InputError("--scene", 0, "", "unknown scene '" + name + "' (sphere, object, cylinder)");
}

}  // namespace photogonio::render
