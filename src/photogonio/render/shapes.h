#pragma once
// Ray-traced shapes of the render scenes: an analytic sphere, an analytic finite cylinder
// (the setup's sample carrier, with horizontal strips of different materials) and a triangle
// mesh with smooth normals and a bounding-volume hierarchy.
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace photogonio::render {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d dir;  // unit
};

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  Eigen::Vector3d point;
  Eigen::Vector3d geometric_normal;  // unit, outward
  Eigen::Vector3d shading_normal;    // unit, outward (interpolated on meshes)
  int material = -1;                 // index into Scene::materials
};

class Shape {
 public:
  virtual ~Shape() = default;
  // Nearest hit with t in (t_min, hit.t); updates hit and returns true when found.
  virtual bool intersect(const Ray& ray, double t_min, Hit& hit) const = 0;
  // Any hit with t in (t_min, t_max) (shadow rays).
  virtual bool occluded(const Ray& ray, double t_min, double t_max) const;
};

class Sphere final : public Shape {
 public:
  Sphere(Eigen::Vector3d centre, double radius, int material);
  bool intersect(const Ray& ray, double t_min, Hit& hit) const override;
  const Eigen::Vector3d& centre() const { return centre_; }
  double radius() const { return radius_; }
  int material() const { return material_; }

 private:
  Eigen::Vector3d centre_;
  double radius_;
  int material_;
};

// A band of the cylinder (height range along +Y, in scene units) carrying one material.
struct CylinderBand {
  double y_min = 0.0, y_max = 0.0;
  int material = -1;
};

// A finite open cylinder around the world Y axis (x² + z² = R², |y| ≤ half_height), seen from
// outside; each point takes the material of the band its height falls in, else `base_material`.
class Cylinder final : public Shape {
 public:
  Cylinder(double radius, double half_height, int base_material, std::vector<CylinderBand> bands);
  bool intersect(const Ray& ray, double t_min, Hit& hit) const override;
  double radius() const { return radius_; }
  double half_height() const { return half_height_; }
  int base_material() const { return base_material_; }
  const std::vector<CylinderBand>& bands() const { return bands_; }

 private:
  double radius_, half_height_;
  int base_material_;
  std::vector<CylinderBand> bands_;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;  // per vertex, unit
  std::vector<std::uint32_t> indices;    // three per triangle, counter-clockwise seen from outside
  std::size_t triangle_count() const { return indices.size() / 3; }
};
// Per-vertex normals as the area-weighted mean of the adjacent face normals.
void compute_vertex_normals(TriangleMesh& mesh);

class Mesh final : public Shape {
 public:
  Mesh(TriangleMesh mesh, int material);
  bool intersect(const Ray& ray, double t_min, Hit& hit) const override;
  bool occluded(const Ray& ray, double t_min, double t_max) const override;
  const TriangleMesh& mesh() const { return mesh_; }
  int material() const { return material_; }

 private:
  struct Node {
    Eigen::Vector3f lo, hi;
    std::uint32_t first = 0;  // leaf: first triangle in order_; inner: index of the right child
    std::uint32_t count = 0;  // leaf: number of triangles; 0 for inner nodes (left child = this + 1)
  };
  std::uint32_t build(std::uint32_t begin, std::uint32_t end, const std::vector<Eigen::Vector3d>& centroids);
  template <bool AnyHit>
  bool traverse(const Ray& ray, double t_min, double& t_max, std::uint32_t& tri, double& bu,
                double& bv) const;

  TriangleMesh mesh_;
  int material_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace photogonio::render
