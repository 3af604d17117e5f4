#pragma once
// Physically based Monte Carlo rendering of a Scene: unidirectional path tracing with next-event
// estimation, and multiple importance sampling ([Veach1995], power heuristic β = 2)
// between the environment's importance sampling and the material's own sampling (the model's
// lobe sampling where it has one, the cosine-weighted hemisphere otherwise). A uniform
// environment is sampled cosine-weighted about the normal (exact importance sampling of
// L cos θ); a map by its luminance. Point and directional lights are sampled explicitly.
// The sample points are a scrambled Sobol sequence (render/sobol_sampler.h) unless independent
// numbers are asked for. Progressive: the image is refined pass by pass; every sample's numbers
// depend only on (seed, pixel, sample index), so the result is the same for a seed whatever the
// number of threads.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "photogonio/core/enum_names.h"
#include "photogonio/render/scene.h"

namespace photogonio::render {

enum class Sampling {
  mis,       // environment + material sampling, weighted by the power heuristic (default)
  material,  // material sampling only (cosine or lobe), environment reached by hitting it
  light,     // environment sampling only for direct light
};
// "material" is also spelled "cosine" and "bsdf".
inline constexpr EnumEntry<Sampling> kSamplingNames[] = {{Sampling::mis, "mis"},
                                                         {Sampling::material, "material"},
                                                         {Sampling::light, "light"},
                                                         {Sampling::material, "cosine"},
                                                         {Sampling::material, "bsdf"}};
constexpr EnumTable<Sampling> enum_table(Sampling) { return {"sampling", kSamplingNames}; }
// Where each sample's numbers come from.
enum class SampleSequence {
  sobol,        // shuffled, Owen-scrambled Sobol points per pair of dimensions (default)
  independent,  // a SplitMix64 stream per (seed, pixel, sample): plain Monte Carlo
};
inline constexpr EnumEntry<SampleSequence> kSampleSequenceNames[] = {
    {SampleSequence::sobol, "sobol"}, {SampleSequence::independent, "independent"}};
constexpr EnumTable<SampleSequence> enum_table(SampleSequence) { return {"sampler", kSampleSequenceNames}; }

Sampling parse_sampling(const std::string& name);  // "mis" | "material" | "light"; InputError otherwise
std::string sampling_name(Sampling s);

struct RenderOptions {
  int samples_per_pixel = 16;
  int max_bounces = 3;  // 1 = direct light only
  std::uint64_t seed = 1;
  Sampling sampling = Sampling::mis;
  SampleSequence sequence = SampleSequence::sobol;
  int threads = 0;                     // 0 = all cores (TBB default)
  int samples_per_pass = 0;            // 0 = about 16 passes
  bool environment_background = true;  // camera rays that miss show the environment (else 0)
  bool jitter = true;  // box-filter the pixel (random point in it); false: the pixel centre only
  // Called after every pass with (samples done, samples total); runs on the calling thread.
  std::function<void(int, int)> progress;
};

struct RenderImage {
  int width = 0, height = 0, channels = 0;
  std::vector<std::string> channel_names;
  std::vector<float> radiance;       // width × height × channels, row-major, interleaved
  std::vector<std::uint8_t> object;  // 1 where the camera ray hit a shape (for ΔE means)
  int samples_per_pixel = 0;
  double time_s = 0.0;
  float at(int x, int y, int c) const {
    return radiance[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
};

RenderImage render(const Scene& scene, const RenderOptions& options);

// A progress bar on stderr: "render [#####     ] 50% 32/64 spp 1.2 s".
std::function<void(int, int)> stderr_progress_bar(const std::string& label);

}  // namespace photogonio::render
