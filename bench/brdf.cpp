// Evaluations per CPU second of every model on batches of 10⁶ direction pairs: the vector
// kernels of Model::eval (BM_<model>, dispatched to this CPU's best instruction set, or to the
// one named by $PHOTOGONIO_SIMD_TARGET: AVX3, AVX2, SSE4, SSSE3, EMU128) and the scalar
// reference loop (BM_<model>_scalar) in the same run. Times are process CPU time;
// scripts/bench-brdf-numpy sets them against NumPy's vectorised evaluation of the same formulas
// (for thin-film with the channel weights that BM_thin_film writes to
// $PHOTOGONIO_BENCH_FILM_WEIGHTS, default /tmp/photogonio_bench_film_weights.csv).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>

#include "photogonio/brdf/registry.h"
#include "photogonio/brdf/simd/kernels.h"
#include "photogonio/brdf/thin_film.h"
#include "photogonio/core/units.h"

namespace {

using namespace photogonio;
constexpr std::size_t kBatch = 1000000;

// Both directions uniform over the upper hemisphere (cos θ uniform, as scripts/bench-brdf-numpy).
const brdf::DirectionBatch& batch() {
  static const brdf::DirectionBatch b = [] {
    brdf::DirectionBatch d;
    d.resize(kBatch);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto dir = [&] {
      const double z = u(rng), p = 2 * kPi * u(rng), s = std::sqrt(1 - z * z);
      return Eigen::Vector3d(s * std::cos(p), s * std::sin(p), z);
    };
    for (std::size_t i = 0; i < kBatch; ++i) d.set(i, dir(), dir());
    return d;
  }();
  return b;
}

// $PHOTOGONIO_SIMD_TARGET, when set, names the instruction set the kernels run.
const bool kTargetChosen = [] {
  const char* wanted = std::getenv("PHOTOGONIO_SIMD_TARGET");
  if (wanted == nullptr || *wanted == '\0') return false;
  for (const auto t : brdf::simd::available_targets())
    if (brdf::simd::target_name(t) == wanted) {
      brdf::simd::force_target(t);
      return true;
    }
  std::cerr << "PHOTOGONIO_SIMD_TARGET=" << wanted << " is not available here\n";
  std::exit(2);
}();

void run(benchmark::State& state, const char* json, bool scalar) {
  const auto model = brdf::make_model(nlohmann::json::parse(json), "bench");
  Eigen::ArrayXXd f(static_cast<Eigen::Index>(kBatch), static_cast<Eigen::Index>(model->channel_count()));
  const auto& b = batch();
  for (auto _ : state) {
    if (scalar)
      model->eval_scalar(b, f);
    else
      model->eval(b, f);
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBatch));
  state.counters["Mevals_per_s"] =
      benchmark::Counter(static_cast<double>(kBatch) / 1e6, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(scalar ? "scalar" : brdf::simd::active_target());
}

// The thin-film benchmark's channel weights W(i, c) on its wavenumber grid (camera "generic",
// light A), one row per wavenumber: nu_per_nm, then one column per channel.
void write_film_weights() {
  const char* env = std::getenv("PHOTOGONIO_BENCH_FILM_WEIGHTS");
  const brdf::SpectralChannels s("generic", "A");
  std::ofstream out(env ? env : "/tmp/photogonio_bench_film_weights.csv");
  out.precision(17);
  out << "nu_per_nm";
  for (const auto& c : s.channels) out << ',' << c;
  out << '\n';
  for (Eigen::Index i = 0; i < s.weights.rows(); ++i) {
    out << s.nu_first + s.nu_step * static_cast<double>(i);
    for (Eigen::Index c = 0; c < s.weights.cols(); ++c) out << ',' << s.weights(i, c);
    out << '\n';
  }
}

#define PHOTOGONIO_BRDF_BENCH(name, json)                                                     \
  void BM_##name(benchmark::State& s) { run(s, json, false); }                                \
  void BM_##name##_scalar(benchmark::State& s) { run(s, json, true); }                        \
  BENCHMARK(BM_##name)->Unit(benchmark::kMillisecond)->MinTime(0.5)->MeasureProcessCPUTime(); \
  BENCHMARK(BM_##name##_scalar)->Unit(benchmark::kMillisecond)->MinTime(0.5)->MeasureProcessCPUTime()

// Three channels, shared roughness unless the name says per-channel.
PHOTOGONIO_BRDF_BENCH(lambert, R"({"model":"lambert","params":{"kd":[0.1,0.2,0.3]}})");
PHOTOGONIO_BRDF_BENCH(phong, R"({"model":"phong","params":{"kd":[0.1,0.2,0.3],"ks":0.2,"n":30}})");
PHOTOGONIO_BRDF_BENCH(modified_phong,
                      R"({"model":"modified-phong","params":{"kd":[0.1,0.2,0.3],"ks":0.2,"n":30}})");
PHOTOGONIO_BRDF_BENCH(blinn_phong,
                      R"({"model":"blinn-phong","params":{"kd":[0.1,0.2,0.3],"ks":0.2,"n":30}})");
PHOTOGONIO_BRDF_BENCH(ward, R"({"model":"ward","params":{"kd":[0.1,0.2,0.3],"ks":0.05,"alpha":0.15}})");
PHOTOGONIO_BRDF_BENCH(ward_per_channel_alpha,
                      R"({"model":"ward","params":{"kd":[0.1,0.2,0.3],"ks":0.05,"alpha":[0.1,0.15,0.2]}})");
PHOTOGONIO_BRDF_BENCH(
    lafortune,
    R"({"model":"lafortune","params":{"kd":0.2,"lobes":[{"ks":1,"cx":-1,"cy":-1,"cz":1,"n":30}]}})");
PHOTOGONIO_BRDF_BENCH(
    cook_torrance, R"({"model":"cook-torrance","params":{"kd":[0.1,0.2,0.3],"ks":0.2,"m":0.2,"eta":1.5}})");
PHOTOGONIO_BRDF_BENCH(
    abc, R"({"model":"abc","params":{"kd":[0.02,0.02,0.02],"A":[51,37,27],"B":10482,"C":0.82,"eta":2.2}})");
PHOTOGONIO_BRDF_BENCH(ggx, R"({"model":"ggx","params":{"kd":[0.1,0.2,0.3],"f0":0.04,"alpha":0.2}})");

// The simulator's blue-green film (docs/brdf.md), GGX, camera "generic" under light A: 201
// wavenumbers per pair.
constexpr const char* kThinFilm =
    R"({"model":"thin-film","camera":"generic","spd":"A","params":{"kd":[0.03,0.12,0.09],"alpha":0.2,)"
    R"("d":350,"n_film":1.45,"n_substrate":2.4}})";
void BM_thin_film(benchmark::State& s) {
  write_film_weights();
  run(s, kThinFilm, false);
}
void BM_thin_film_scalar(benchmark::State& s) { run(s, kThinFilm, true); }
BENCHMARK(BM_thin_film)->Unit(benchmark::kMillisecond)->MinTime(0.5)->MeasureProcessCPUTime();
BENCHMARK(BM_thin_film_scalar)->Unit(benchmark::kMillisecond)->MinTime(0.5)->MeasureProcessCPUTime();

}  // namespace
