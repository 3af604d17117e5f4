// Benchmarks of the fit module: an abc fit with `auto` on 6 lights × 500 columns; one abc + m2
// (m1, cbrt) cost evaluation on its samples (vector kernels, and the scalar loops), which
// scripts/bench-cost-numpy sets against NumPy; the recovery trials of docs/fit.md (ga, auto,
// nelder-mead from random starts); a ward fit with Nelder–Mead on the samples that
// scripts/bench-fit-scipy hands to SciPy's Nelder–Mead. Cost and fit times are process CPU
// time; figures are counters: cost, evaluations, recovered seeds.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "photogonio/brdf/registry.h"
#include "photogonio/fit/cost.h"
#include "photogonio/fit/fit.h"
#include "photogonio/fit/recovery.h"
#include "photogonio/fit/synthetic.h"
#include "photogonio/geometry/setup.h"

namespace {

using namespace photogonio;

// [Low2012] ABC fit of MERL red-plastic (tests/data/merl_fits_abc.csv).
const nlohmann::json kRedPlastic = {{"model", "abc"},
                                    {"channels", {"r", "g", "b"}},
                                    {"params",
                                     {{"kd", {0.268, 0.044432, 0.010675}},
                                      {"A", {1.081538, 1.045352, 1.037089}},
                                      {"B", 34.117554},
                                      {"C", 1.529797},
                                      {"eta", 1.66645}}}};
const nlohmann::json kWard = {
    {"model", "ward"},
    {"channels", {"r", "g", "b"}},
    {"params", {{"kd", {0.35, 0.2, 0.08}}, {"ks", {0.06, 0.05, 0.04}}, {"alpha", 0.12}}}};
const nlohmann::json kCookTorrance = {
    {"model", "cook-torrance"},
    {"channels", {"r", "g", "b"}},
    {"params", {{"kd", {0.05, 0.1, 0.3}}, {"ks", {0.3, 0.3, 0.35}}, {"m", 0.25}, {"eta", 1.6}}}};

geometry::Setup six_lights() { return geometry::default_setup({0.0, -10.0, -20.0, -30.0, -40.0, -50.0}); }

// 6 lights × 500 columns of the red-plastic abc with 1 % noise (3000 samples).
measure::SampleTable red_plastic_6x500(const brdf::Model& truth) {
  fit::SyntheticOptions so;
  so.columns = 500;
  so.noise_relative = 0.01;
  return fit::synthetic_samples(truth, six_lights(), so);
}

void BM_AbcAuto_6Lights500Columns(benchmark::State& state) {
  const auto truth = brdf::make_model(kRedPlastic);
  const auto table = red_plastic_6x500(*truth);
  fit::FitOptions o;
  o.model = "abc";
  fit::FitResult r;
  for (auto _ : state) r = fit::fit_samples(table, o);
  state.counters["samples"] = static_cast<double>(table.size());
  state.counters["cost"] = r.cost_value;
  state.counters["evaluations"] = static_cast<double>(r.optimization.evaluations);
  state.counters["chi2_per_dof"] = r.train.chi2_per_dof.value_or(0.0);
}
BENCHMARK(BM_AbcAuto_6Lights500Columns)->Unit(benchmark::kSecond)->Iterations(1);

// One evaluation of the abc model and a cost on 6 lights × 500 columns (3000 samples), with the
// vector kernels. For m2 this is the baseline of the fit above: the fit's time over (its
// evaluations × this) is the optimisers' own overhead. Writes the samples to
// $PHOTOGONIO_BENCH_COST_SAMPLES (default /tmp/photogonio_bench_cost_abc.csv), which
// scripts/bench-cost-numpy evaluates with NumPy.
void cost_evaluation(benchmark::State& state, fit::CostKind kind) {
  const auto truth = brdf::make_model(kRedPlastic);
  const auto table = red_plastic_6x500(*truth);
  const char* env = std::getenv("PHOTOGONIO_BENCH_COST_SAMPLES");
  measure::write_sample_table(table, env ? env : "/tmp/photogonio_bench_cost_abc.csv");
  std::vector<std::size_t> rows(table.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  const fit::SampleSet samples = fit::make_sample_set(table, rows);
  const fit::Cost cost(kind, samples);
  auto model = truth->clone();
  std::vector<double> p(truth->params().begin(), truth->params().end());
  Eigen::ArrayXXd f(static_cast<Eigen::Index>(samples.size()), 3);
  double value = 0.0;
  for (auto _ : state) {
    p[6] *= 1.0 + 1e-12;  // a new point each time, as an optimiser asks
    model->set_params(p);
    model->eval(samples.directions, f);
    benchmark::DoNotOptimize(value = cost.value(f));
  }
  state.counters["samples"] = static_cast<double>(samples.size());
  state.counters["cost"] = value;
}

// The same with the model's scalar reference loop (Model::eval_scalar) and the cost's sum in
// order with the transform g from libm: what one cost evaluation cost before the vector kernels.
template <class Transform>
void cost_evaluation_scalar(benchmark::State& state, Transform g) {
  const auto truth = brdf::make_model(kRedPlastic);
  const auto table = red_plastic_6x500(*truth);
  std::vector<std::size_t> rows(table.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  const fit::SampleSet s = fit::make_sample_set(table, rows);
  const Eigen::ArrayXXd g_measured = (s.f_measured.colwise() * s.cos_theta_i).unaryExpr(g);
  const double weight_sum = s.weight.sum();
  auto model = truth->clone();
  std::vector<double> p(truth->params().begin(), truth->params().end());
  Eigen::ArrayXXd f(static_cast<Eigen::Index>(s.size()), 3);
  double value = 0.0;
  for (auto _ : state) {
    p[6] *= 1.0 + 1e-12;
    model->set_params(p);
    model->eval_scalar(s.directions, f);
    double total = 0.0;
    for (Eigen::Index c = 0; c < f.cols(); ++c) {
      double acc = 0.0;
      for (Eigen::Index k = 0; k < f.rows(); ++k) {
        const double d = g_measured(k, c) - g(f(k, c) * s.cos_theta_i(k));
        acc += s.weight(k) * d * d;
      }
      total += std::sqrt(acc / weight_sum);
    }
    benchmark::DoNotOptimize(value = total);
  }
  state.counters["samples"] = static_cast<double>(s.size());
  state.counters["cost"] = value;
}

// The cost transforms g of cost_transformed.cpp: m2 [PaperVII, Eq 9], m1 [PaperVII, Eq 8],
// cbrt [Sun2018].
constexpr auto m2_transform = [](double x) { return std::log1p(std::max(x, -0.999999)); };
constexpr auto m1_transform = [](double x) { return x; };
constexpr auto cbrt_transform = [](double x) { return std::cbrt(x); };

void BM_AbcM2CostEvaluation_6Lights500Columns(benchmark::State& s) { cost_evaluation(s, fit::CostKind::m2); }
void BM_AbcM2CostEvaluation_6Lights500Columns_scalar(benchmark::State& s) {
  cost_evaluation_scalar(s, m2_transform);
}
void BM_AbcM1CostEvaluation_6Lights500Columns(benchmark::State& s) { cost_evaluation(s, fit::CostKind::m1); }
void BM_AbcM1CostEvaluation_6Lights500Columns_scalar(benchmark::State& s) {
  cost_evaluation_scalar(s, m1_transform);
}
void BM_AbcCbrtCostEvaluation_6Lights500Columns(benchmark::State& s) {
  cost_evaluation(s, fit::CostKind::cbrt);
}
void BM_AbcCbrtCostEvaluation_6Lights500Columns_scalar(benchmark::State& s) {
  cost_evaluation_scalar(s, cbrt_transform);
}
BENCHMARK(BM_AbcM2CostEvaluation_6Lights500Columns)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();
BENCHMARK(BM_AbcM2CostEvaluation_6Lights500Columns_scalar)
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_AbcM1CostEvaluation_6Lights500Columns)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();
BENCHMARK(BM_AbcM1CostEvaluation_6Lights500Columns_scalar)
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_AbcCbrtCostEvaluation_6Lights500Columns)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();
BENCHMARK(BM_AbcCbrtCostEvaluation_6Lights500Columns_scalar)
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime();

// 20-seed recovery of noiseless samples (6 lights × columns); range(0): 0 abc, 1 ward,
// 2 cook-torrance; range(1): 0 ga, 1 auto, 2 nelder-mead from random starts.
void BM_Recovery(benchmark::State& state) {
  const nlohmann::json* truths[] = {&kRedPlastic, &kWard, &kCookTorrance};
  const fit::OptimizerKind kinds[] = {fit::OptimizerKind::ga, fit::OptimizerKind::auto_,
                                      fit::OptimizerKind::nelder_mead};
  const auto truth = brdf::make_model(*truths[state.range(0)]);
  fit::RecoveryOptions ro;
  ro.optimizer.kind = kinds[state.range(1)];
  ro.optimizer.random_start = ro.optimizer.kind == fit::OptimizerKind::nelder_mead;
  ro.seeds = 20;
  ro.samples.columns = 50;
  fit::RecoveryOutcome out;
  for (auto _ : state) out = fit::recovery_trial(*truth, six_lights(), ro);
  state.SetLabel(truth->name() + " " + fit::optimizer_name(ro.optimizer.kind));
  state.counters["recovered_of_20"] = out.recovered;
  state.counters["worst_rel_error"] = out.worst_error;
  state.counters["median_rel_error"] = out.median_error;
  state.counters["evaluations_per_fit"] = static_cast<double>(out.evaluations) / std::max(1, out.runs);
}
BENCHMARK(BM_Recovery)->ArgsProduct({{0, 1, 2}, {0, 1, 2}})->Unit(benchmark::kSecond)->Iterations(1);

// Nelder–Mead (NLopt) on the ward samples scripts/bench-fit-scipy gives to SciPy; writes them to
// $PHOTOGONIO_BENCH_SAMPLES (default /tmp/photogonio_bench_fit_ward.csv).
void BM_NelderMeadWard(benchmark::State& state) {
  const auto truth = brdf::make_model(kWard);
  fit::SyntheticOptions so;
  so.columns = 100;
  so.noise_relative = 0.01;
  const auto table = fit::synthetic_samples(*truth, six_lights(), so);
  const char* env = std::getenv("PHOTOGONIO_BENCH_SAMPLES");
  measure::write_sample_table(table, env ? env : "/tmp/photogonio_bench_fit_ward.csv");
  fit::FitOptions o;
  o.model = "ward";
  o.cost = fit::CostKind::m2;
  o.optimizer.kind = fit::OptimizerKind::nelder_mead;
  o.optimizer.max_evaluations = 20000;
  o.uncertainty = false;
  fit::FitResult r;
  for (auto _ : state) r = fit::fit_samples(table, o);
  state.counters["cost"] = r.cost_value;
  state.counters["evaluations"] = static_cast<double>(r.optimization.evaluations);
  state.counters["time_s"] = r.time_s;
}
BENCHMARK(BM_NelderMeadWard)->Unit(benchmark::kMillisecond)->Iterations(5)->MeasureProcessCPUTime();

}  // namespace
