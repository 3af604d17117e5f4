// Imaging benchmarks at full size: 6000×4000 RGB 16-bit TIFFs, a 4-exposure bracket.
// Baselines measured in the same run: reading the file's bytes, and decoding it to floats.
// The ratios of docs/imaging.md: HDR merge and strip extraction against the reading.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "photogonio/imaging/hdr.h"
#include "photogonio/imaging/image_io.h"
#include "photogonio/imaging/strip.h"

namespace {

namespace fs = std::filesystem;
using namespace photogonio::imaging;

constexpr int kWidth = 6000, kHeight = 4000;
const std::vector<double> kExposures = {0.002, 0.008, 0.032, 0.128};
constexpr int kStripBegin = 1950, kStripEnd = 2050;  // 100 rows, as [Sole2019] averaged

// A glossy highlight (a lobe along x) on a diffuse base, with deterministic pseudo-noise.
float radiance(int x, int y, int c) {
  const double dx = (x - 3000.0) / 400.0;
  const double base = 2000.0 * (1 + c) + 100.0 * std::sin(y * 0.01);
  return static_cast<float>(base + 2.0e6 * std::exp(-0.5 * dx * dx));
}

Image exposure_image(int w, int h, double t) {
  Image img(w, h, 3);
  std::uint32_t state = 12345u + static_cast<std::uint32_t>(t * 1e6);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        state = state * 1664525u + 1013904223u;
        const double noise = (static_cast<double>(state >> 8) / 16777216.0 - 0.5) * 6.0;
        img.at(x, y, c) = static_cast<float>(std::min(radiance(x, y, c) * t + noise, 16383.0 - 512.0));
      }
  img.meta.exposure_s = t;
  img.meta.black_level_dn = 512;
  img.meta.white_level_dn = 16383;
  img.meta.channel_names = {"r", "g", "b"};
  return img;
}

const std::vector<fs::path>& bracket_files() {
  static std::vector<fs::path> files = [] {
    const fs::path dir = fs::temp_directory_path() / "photogonio_bench_imaging";
    fs::create_directories(dir);
    std::vector<fs::path> out;
    for (std::size_t k = 0; k < kExposures.size(); ++k) {
      const fs::path p = dir / ("exposure" + std::to_string(k) + ".tif");
      if (!fs::exists(p) || fs::file_size(p) < std::uintmax_t(kWidth) * kHeight * 6)
        write_tiff16(p, exposure_image(kWidth, kHeight, kExposures[k]));
      out.push_back(p);
    }
    return out;
  }();
  return files;
}

std::vector<BracketFile> bracket() {
  std::vector<BracketFile> b;
  for (const auto& p : bracket_files()) {
    BracketFile f;
    f.path = p;
    f.exposure_s = std::nan("");
    b.push_back(f);
  }
  return b;
}

HdrOptions hdr_options() {
  HdrOptions o;
  o.noise.gain_e_per_dn = 2.0;
  o.noise.read_noise_dn = 3.0;
  return o;
}

// Baseline 1: the bytes of the 4 files into memory (page cache warm after the first pass).
void BM_ReadFileBytes_4x(benchmark::State& state) {
  std::vector<char> buf;
  for (auto _ : state)
    for (const auto& p : bracket_files()) {
      std::ifstream f(p, std::ios::binary);
      buf.resize(fs::file_size(p));
      f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
      benchmark::DoNotOptimize(buf.data());
    }
}
BENCHMARK(BM_ReadFileBytes_4x)->Unit(benchmark::kMillisecond)->Iterations(3);

// Baseline 2: read_image of the 4 full frames (decode to black-subtracted floats).
void BM_ReadImage_4x(benchmark::State& state) {
  for (auto _ : state)
    for (const auto& p : bracket_files()) {
      Image img = read_image(p);
      benchmark::DoNotOptimize(img.data.data());
    }
}
BENCHMARK(BM_ReadImage_4x)->Unit(benchmark::kMillisecond)->Iterations(3);

// For comparison: OpenCV (libtiff) decoding the same 4 files to 16-bit.
void BM_OpenCvImread_4x(benchmark::State& state) {
  for (auto _ : state)
    for (const auto& p : bracket_files()) {
      cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
      benchmark::DoNotOptimize(m.data);
    }
}
BENCHMARK(BM_OpenCvImread_4x)->Unit(benchmark::kMillisecond)->Iterations(3);

// Full-frame HDR of the 4 exposures, streamed from the files in 256-row bands.
void BM_HdrMergeFullFrameFromFiles_4x(benchmark::State& state) {
  const auto files = bracket();
  for (auto _ : state) {
    HdrResult r = merge_linear_files(files, hdr_options());
    benchmark::DoNotOptimize(r.radiance.data.data());
  }
}
BENCHMARK(BM_HdrMergeFullFrameFromFiles_4x)->Unit(benchmark::kMillisecond)->Iterations(3);

// What extraction needs per light: only the strip's rows of the 4 exposures, merged, then
// averaged per column (stride 1, sigma clipping).
void BM_HdrAndStripOfBand_4x(benchmark::State& state) {
  const auto files = bracket();
  ReadOptions band;
  band.row_begin = kStripBegin;
  band.row_end = kStripEnd;
  StripOptions so;
  so.row_begin = kStripBegin;
  so.row_end = kStripEnd;
  for (auto _ : state) {
    HdrResult r = merge_linear_files(files, hdr_options(), band);
    StripProfile p = extract_strip(r.radiance, so, &r.variance, &r.flags);
    benchmark::DoNotOptimize(p.value.data());
  }
}
BENCHMARK(BM_HdrAndStripOfBand_4x)->Unit(benchmark::kMillisecond)->Iterations(5);

// Strip statistics alone: 100 rows × 6000 columns × 3 channels from an in-memory merge.
void BM_StripOnly(benchmark::State& state) {
  ReadOptions band;
  band.row_begin = kStripBegin;
  band.row_end = kStripEnd;
  const HdrResult r = merge_linear_files(bracket(), hdr_options(), band);
  StripOptions so;
  so.row_begin = kStripBegin;
  so.row_end = kStripEnd;
  so.method = static_cast<RowAverage>(state.range(0));
  for (auto _ : state) {
    StripProfile p = extract_strip(r.radiance, so, &r.variance, &r.flags);
    benchmark::DoNotOptimize(p.value.data());
  }
}
BENCHMARK(BM_StripOnly)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Linear merge vs OpenCV MergeDebevec (with response recovery) on the same in-memory stack,
// 1500×1000 (8-bit tone-mapped copies for Debevec).
struct SmallStack {
  std::vector<Image> linear, ldr;
  SmallStack() {
    for (double t : kExposures) {
      Image im = exposure_image(1500, 1000, t);
      Image l(im.width, im.height, 3);
      l.meta = im.meta;
      for (std::size_t i = 0; i < im.data.size(); ++i)
        l.data[i] = std::round(255.0f * std::pow(std::clamp(im.data[i] / 15871.0f, 0.0f, 1.0f), 1 / 2.2f));
      linear.push_back(std::move(im));
      ldr.push_back(std::move(l));
    }
  }
};
const SmallStack& small_stack() {
  static SmallStack s;
  return s;
}

void BM_MergeLinear_1500x1000(benchmark::State& state) {
  const auto& s = small_stack();
  std::vector<BracketFrame> frames;
  for (const auto& im : s.linear) frames.push_back({&im, nullptr});
  for (auto _ : state) {
    HdrResult r = merge_linear(frames, hdr_options());
    benchmark::DoNotOptimize(r.radiance.data.data());
  }
}
BENCHMARK(BM_MergeLinear_1500x1000)->Unit(benchmark::kMillisecond);

void BM_MergeDebevec_1500x1000(benchmark::State& state) {
  const auto& s = small_stack();
  std::vector<const Image*> ptrs;
  for (const auto& im : s.ldr) ptrs.push_back(&im);
  for (auto _ : state) {
    DebevecResult r = merge_debevec(ptrs);
    benchmark::DoNotOptimize(r.radiance.data.data());
  }
}
BENCHMARK(BM_MergeDebevec_1500x1000)->Unit(benchmark::kMillisecond);

}  // namespace
