// Per-pixel geometry of a 6000×4000 image: the batch API streamed row by row,
// single-threaded vs TBB, and the convenient per-pixel API as a baseline. Report the ratio of
// the single-thread and TBB times from the same run; items/s is pixels/s. Wall and process CPU
// time are both reported (per CPU: CPU time per pixel).
#include <atomic>

#include <benchmark/benchmark.h>

#include "photogonio/geometry/batch_geometry.h"
#include "photogonio/geometry/pixel_geometry.h"
#include "photogonio/geometry/setup.h"

namespace {

using namespace photogonio::geometry;

// The default setup scaled to a 6000×4000 sensor (same field of view).
Setup big_setup() {
  Setup s = default_setup({0.0, -20.0, -30.0, -40.0});
  s.camera.focal_px *= 6000.0 / s.camera.width_px;
  s.camera.width_px = 6000;
  s.camera.height_px = 4000;
  s.camera.principal_x_px = 2999.5;
  s.camera.principal_y_px = 1999.5;
  s.camera.k1 = -0.05;  // with distortion: the undistortion's Newton steps are part of the cost
  return s;
}

void run_rows(benchmark::State& state, bool parallel) {
  const Setup s = big_setup();
  const std::int64_t pixels = static_cast<std::int64_t>(s.camera.width_px) * s.camera.height_px;
  for (auto _ : state) {
    std::atomic<std::int64_t> hits{0};
    for_each_row(
        s, {},
        [&](const RowGeometry& row) {
          std::int64_t h = 0;
          for (auto v : row.hit) h += v;
          hits += h;
        },
        parallel);
    benchmark::DoNotOptimize(hits.load());
  }
  state.SetItemsProcessed(state.iterations() * pixels);
  state.counters["lights"] = static_cast<double>(s.lights.size());
}

void BM_Image6000x4000_SingleThread(benchmark::State& state) { run_rows(state, false); }
void BM_Image6000x4000_Tbb(benchmark::State& state) { run_rows(state, true); }

// The per-pixel API (surface_point + light_geometry per light) on every 10th row.
void BM_PerPixelApi_6000x400(benchmark::State& state) {
  const Setup s = big_setup();
  std::int64_t n = 0;
  for (auto _ : state) {
    double acc = 0;
    for (int r = 0; r < s.camera.height_px; r += 10)
      for (int c = 0; c < s.camera.width_px; ++c) {
        const auto sp = surface_point(s, c, r);
        if (!sp) continue;
        for (const Light& l : s.lights) acc += light_geometry(*sp, l).irradiance_rel;
      }
    benchmark::DoNotOptimize(acc);
    n += static_cast<std::int64_t>(s.camera.width_px) * (s.camera.height_px / 10);
  }
  state.SetItemsProcessed(n);
}

BENCHMARK(BM_Image6000x4000_SingleThread)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Image6000x4000_Tbb)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_PerPixelApi_6000x400)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace

namespace {
// One row through the batch API versus the per-pixel API (same pixels, 4 lights).
void BM_RowGeometry_Row(benchmark::State& state) {
  const Setup s = big_setup();
  for (auto _ : state) benchmark::DoNotOptimize(row_geometry(s, 1000.0).hit.data());
  state.SetItemsProcessed(state.iterations() * s.camera.width_px);
}
void BM_PerPixelApi_Row(benchmark::State& state) {
  const Setup s = big_setup();
  for (auto _ : state) {
    double acc = 0;
    for (int c = 0; c < s.camera.width_px; ++c) {
      const auto sp = surface_point(s, c, 1000.0);
      if (!sp) continue;
      for (const Light& l : s.lights) acc += light_geometry(*sp, l).irradiance_rel;
    }
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * s.camera.width_px);
}
BENCHMARK(BM_RowGeometry_Row);
BENCHMARK(BM_PerPixelApi_Row);
}  // namespace
