#pragma once
// A render scene: shapes with materials, a pinhole camera, point and directional lights and an
// optional environment. Scene builders for three scenes: a sphere, the setup's
// cylinder with its sample and reference strips, and a procedurally generated test object.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "photogonio/geometry/setup.h"
#include "photogonio/render/environment.h"
#include "photogonio/render/reflectance.h"
#include "photogonio/render/shapes.h"

namespace photogonio::render {

// Pinhole camera: pixel (column c, row r) has its centre at image coordinates (c, r), rows
// increasing downwards (the geometry module's convention).
struct PinholeCamera {
  Eigen::Vector3d position = Eigen::Vector3d(0, 0, 5);
  Eigen::Vector3d forward = Eigen::Vector3d(0, 0, -1);  // unit
  Eigen::Vector3d up = Eigen::Vector3d(0, 1, 0);        // unit, ⟂ forward
  int width_px = 256, height_px = 256;
  double focal_px = 600.0;
  double principal_x_px = 127.5, principal_y_px = 127.5;
  // The ray through image point (x, y) (pixel units).
  Ray ray(double x, double y) const;
};
// A camera at `position` looking at `target` with the given vertical field of view.
PinholeCamera look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target, int width_px,
                      int height_px, double vertical_fov_deg);

struct PointLight {
  Eigen::Vector3d position;
  std::vector<double> intensity;  // per channel, radiance units × scene length² (I: E = I cos θ / d²)
};
struct DirectionalLight {
  Eigen::Vector3d direction;       // unit, from the scene towards the light
  std::vector<double> irradiance;  // per channel, on a surface facing the light
};

struct Scene {
  std::string name;  // "sphere", "cylinder", "object"
  std::vector<std::shared_ptr<const Shape>> shapes;
  std::vector<std::shared_ptr<const Reflectance>> materials;
  std::vector<std::string> material_roles;  // "material", "reference white", "cylinder"
  PinholeCamera camera;
  std::vector<PointLight> point_lights;
  std::vector<DirectionalLight> directional_lights;
  std::shared_ptr<const Environment> environment;
  double scale = 1.0;  // typical size of the scene (ray offsets are relative to it)

  bool intersect(const Ray& ray, Hit& hit) const;
  bool occluded(const Ray& ray, double t_max) const;
  std::size_t channel_count() const;
  // The radiance of a perfect white diffuser facing the brightest direction of the lighting
  // (E_max / π over the scene's lights, unshadowed): the white of the tone mapping and of CIELAB.
  double white_radiance() const;
};

// The lighting of a scene, from the CLI's --light.
struct LightingSpec {
  // "studio" | "uniform" | "point" | "directional" | "setup" (cylinder: the setup's light) |
  // a path to an .exr/.hdr equirectangular map.
  std::string kind = "studio";
  double strength = 1.0;  // radiance (uniform, maps) or scale
  Eigen::Vector3d direction = Eigen::Vector3d(-0.5, 0.6, 0.62).normalized();  // point/directional
  std::string light_id;  // "setup": which light (default: first)
};

// A light direction given as three numbers x,y,z (the CLI's --light-dir), normalised. Anything
// but three finite numbers of a non-zero vector is an InputError naming `field`.
Eigen::Vector3d light_direction(const std::vector<double>& xyz, const std::string& field = "--light-dir");

struct SceneOptions {
  int width_px = 256, height_px = 256;
  LightingSpec lighting;
};

// A unit sphere at the origin, camera on +Z.
Scene sphere_scene(std::shared_ptr<const Reflectance> material, const SceneOptions& options);
// The procedural test object (test_object.h) with the camera slightly above.
Scene object_scene(std::shared_ptr<const Reflectance> material, const SceneOptions& options);

// The cylinder of `setup` (mm) with the sample strip (the material, heights y ∈ [0, 60) mm),
// the reference white strip below it (a Lambertian white of albedo 1: β = 1, y ∈ [−60, −10) mm)
// and the bare cylinder (grey, albedo 0.18) elsewhere, |y| ≤ 150 mm; the setup's camera scaled
// to width_px (aspect kept: height_px is ignored); with lighting "setup", the setup's light
// `light_id` as a point light of intensity π d_L² (so a white diffuser facing it at the axis
// distance has radiance 1, i.e. the rendered value is the radiance factor β).
Scene cylinder_scene(std::shared_ptr<const Reflectance> material, const geometry::Setup& setup,
                     const SceneOptions& options);

// "sphere" | "object" | "cylinder"; InputError otherwise.
Scene make_scene(const std::string& name, std::shared_ptr<const Reflectance> material,
                 const SceneOptions& options, const geometry::Setup* setup = nullptr);

}  // namespace photogonio::render
