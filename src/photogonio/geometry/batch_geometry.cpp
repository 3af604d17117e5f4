#include "photogonio/geometry/batch_geometry.h"

#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "photogonio/core/error.h"
#include "photogonio/geometry/camera_model.h"
#include "photogonio/geometry/pixel_geometry.h"
#include "photogonio/geometry/surface_kernel.h"
#include "photogonio/core/units.h"

namespace photogonio::geometry {

namespace {


PixelRegion resolve(const Setup& setup, PixelRegion r) {
  if (r.col_end < 0) r.col_end = setup.camera.width_px;
  if (r.row_end < 0) r.row_end = setup.camera.height_px;
  if (r.stride < 1) throw InputError("geometry: region stride must be >= 1");
  if (r.col_begin < 0 || r.row_begin < 0 || r.col_begin > r.col_end || r.row_begin > r.row_end)
    throw InputError("geometry: region [" + std::to_string(r.col_begin) + ", " + std::to_string(r.col_end) +
                     ") × [" + std::to_string(r.row_begin) + ", " + std::to_string(r.row_end) +
                     ") is empty or negative");
  return r;
}

int count(int begin, int end, int stride) { return end > begin ? (end - begin + stride - 1) / stride : 0; }

// What one pixel needs: the shared kernel plus the lights.
struct PixelResult {
  bool hit = false;
  detail::SurfaceHit s;
};

inline void pixel(const CameraModel& cam, double radius_mm, double c, double r, PixelResult& out) {
  const Eigen::Vector2d u = cam.undistort(c, r);
  out.hit = detail::surface_hit(cam, radius_mm, u.x(), u.y(), out.s);
}

struct LightResult {
  Eigen::Vector3d l;
  double dist, irradiance;
  bool lit;
};

inline LightResult light_at(const detail::SurfaceHit& s, const Eigen::Vector3d& light_pos) {
  const Eigen::Vector3d to_light = light_pos - s.point;
  LightResult r;
  r.dist = to_light.norm();
  r.l = detail::to_local(to_light / r.dist, s.normal);
  r.lit = r.l.z() > 0.0;
  r.irradiance = r.lit ? r.l.z() / (r.dist * r.dist) : 0.0;
  return r;
}

}  // namespace

RowGeometryBuilder::RowGeometryBuilder(const Setup& setup)
    : camera_(setup.camera), radius_mm_(setup.cylinder.radius_mm), width_px_(setup.camera.width_px) {
  for (const Light& l : setup.lights) light_pos_mm_.push_back(light_position_mm(l));
}

const RowGeometry& RowGeometryBuilder::row(double row_px, const ColumnRange& columns) {
  const int end = columns.end < 0 ? width_px_ : columns.end;
  if (columns.stride < 1) throw InputError("geometry: column stride must be >= 1");
  if (columns.begin < 0 || columns.begin > end) throw InputError("geometry: empty or negative column range");
  const int n = count(columns.begin, end, columns.stride);
  RowGeometry& g = row_;
  // assign() keeps each vector's capacity: after the first row nothing is allocated.
  g.row_px = row_px;
  g.column.resize(n);
  g.hit.assign(n, 0);
  for (auto* v : {&g.theta_s_rad, &g.px_mm, &g.py_mm, &g.pz_mm, &g.vx, &g.vy, &g.vz, &g.dist_camera_mm,
                  &g.footprint_mm2})
    v->assign(n, kNaN);
  g.light.resize(light_pos_mm_.size());
  for (auto& pl : g.light) {
    for (auto* v : {&pl.lx, &pl.ly, &pl.lz, &pl.dist_light_mm}) v->assign(n, kNaN);
    pl.irradiance_rel.assign(n, 0.0);
    pl.lit.assign(n, 0);
  }
  PixelResult p;
  for (int k = 0; k < n; ++k) {
    const int c = columns.begin + k * columns.stride;
    g.column[k] = c;
    pixel(camera_, radius_mm_, c, row_px, p);
    if (!p.hit) continue;
    g.hit[k] = 1;
    g.theta_s_rad[k] = p.s.theta_s_rad;
    g.px_mm[k] = p.s.point.x();
    g.py_mm[k] = p.s.point.y();
    g.pz_mm[k] = p.s.point.z();
    g.vx[k] = p.s.v_local.x();
    g.vy[k] = p.s.v_local.y();
    g.vz[k] = p.s.v_local.z();
    g.dist_camera_mm[k] = p.s.dist_camera_mm;
    g.footprint_mm2[k] = p.s.footprint_mm2;
    for (std::size_t j = 0; j < light_pos_mm_.size(); ++j) {
      const LightResult lr = light_at(p.s, light_pos_mm_[j]);
      auto& pl = g.light[j];
      pl.lx[k] = lr.l.x();
      pl.ly[k] = lr.l.y();
      pl.lz[k] = lr.l.z();
      pl.dist_light_mm[k] = lr.dist;
      pl.irradiance_rel[k] = lr.irradiance;
      pl.lit[k] = lr.lit ? 1 : 0;
    }
  }
  return g;
}

RowGeometry row_geometry(const Setup& setup, double row_px, const ColumnRange& columns) {
  RowGeometryBuilder builder(setup);
  return builder.row(row_px, columns);
}

void for_each_row(const Setup& setup, const PixelRegion& region_in,
                  const std::function<void(const RowGeometry&)>& fn, bool parallel) {
  const PixelRegion region = resolve(setup, region_in);
  const int rows = count(region.row_begin, region.row_end, region.stride);
  const ColumnRange cols{region.col_begin, region.col_end, region.stride};
  // One builder (and so one set of row buffers) per worker thread, reused for all its rows.
  tbb::enumerable_thread_specific<RowGeometryBuilder> builders([&] { return RowGeometryBuilder(setup); });
  const auto one = [&](int i) { fn(builders.local().row(region.row_begin + i * region.stride, cols)); };
  if (parallel) {
    tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& br) {
      for (int i = br.begin(); i != br.end(); ++i) one(i);
    });
  } else {
    for (int i = 0; i < rows; ++i) one(i);
  }
}

ImageGeometry image_geometry(const Setup& setup, const PixelRegion& region_in,
                             const ImageGeometryOptions& options) {
  ImageGeometry g;
  g.region = resolve(setup, region_in);
  const PixelRegion& reg = g.region;
  g.cols = count(reg.col_begin, reg.col_end, reg.stride);
  g.rows = count(reg.row_begin, reg.row_end, reg.stride);
  const std::size_t n = static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows);
  std::vector<int> lights = options.lights;
  if (lights.empty())
    for (std::size_t j = 0; j < setup.lights.size(); ++j) lights.push_back(static_cast<int>(j));
  std::vector<Eigen::Vector3d> light_pos;
  for (int j : lights) {
    if (j < 0 || j >= static_cast<int>(setup.lights.size()))
      throw InputError("geometry: light index " + std::to_string(j) + " out of range");
    light_pos.push_back(light_position_mm(setup.lights[j]));
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  g.hit.assign(n, 0);
  for (auto* v : {&g.theta_s_rad, &g.vx, &g.vy, &g.vz, &g.dist_camera_mm, &g.footprint_mm2})
    v->assign(n, nan);
  g.light.resize(lights.size());
  for (std::size_t j = 0; j < lights.size(); ++j) {
    auto& pl = g.light[j];
    pl.light_index = lights[j];
    for (auto* v : {&pl.lx, &pl.ly, &pl.lz, &pl.dist_light_mm}) v->assign(n, nan);
    pl.irradiance_rel.assign(n, 0.0f);
    pl.lit.assign(n, 0);
  }
  const CameraModel cam(setup.camera);
  const double radius = setup.cylinder.radius_mm;
  const auto do_rows = [&](int r0, int r1) {
    PixelResult p;
    for (int ir = r0; ir < r1; ++ir) {
      const double r = reg.row_begin + ir * reg.stride;
      for (int ic = 0; ic < g.cols; ++ic) {
        const std::size_t k = static_cast<std::size_t>(ir) * g.cols + ic;
        pixel(cam, radius, reg.col_begin + ic * reg.stride, r, p);
        if (!p.hit) continue;
        g.hit[k] = 1;
        g.theta_s_rad[k] = static_cast<float>(p.s.theta_s_rad);
        g.vx[k] = static_cast<float>(p.s.v_local.x());
        g.vy[k] = static_cast<float>(p.s.v_local.y());
        g.vz[k] = static_cast<float>(p.s.v_local.z());
        g.dist_camera_mm[k] = static_cast<float>(p.s.dist_camera_mm);
        g.footprint_mm2[k] = static_cast<float>(p.s.footprint_mm2);
        for (std::size_t j = 0; j < light_pos.size(); ++j) {
          const LightResult lr = light_at(p.s, light_pos[j]);
          auto& pl = g.light[j];
          pl.lx[k] = static_cast<float>(lr.l.x());
          pl.ly[k] = static_cast<float>(lr.l.y());
          pl.lz[k] = static_cast<float>(lr.l.z());
          pl.dist_light_mm[k] = static_cast<float>(lr.dist);
          pl.irradiance_rel[k] = static_cast<float>(lr.irradiance);
          pl.lit[k] = lr.lit ? 1 : 0;
        }
      }
    }
  };
  if (options.parallel) {
    tbb::parallel_for(tbb::blocked_range<int>(0, g.rows),
                      [&](const tbb::blocked_range<int>& br) { do_rows(br.begin(), br.end()); });
  } else {
    do_rows(0, g.rows);
  }
  return g;
}

}  // namespace photogonio::geometry
