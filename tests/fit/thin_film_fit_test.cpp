// Fitting the thin-film model (docs/fit.md, "Multimodal parameters"): the camera and light come
// from the samples' sidecar; the film thickness is recovered from a noiseless table of the
// model itself and from the simulator's goniochromatic blue-green capture, the model beats the
// models without interference on a two-film material it was not written from, and `auto`
// reaches the global optimum whatever the film.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "fit/fit_test_support.h"
#include "photogonio/brdf/registry.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/colour/illuminant.h"
#include "photogonio/core/error.h"
#include "photogonio/fit/fit.h"
#include "photogonio/fit/synthetic.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/measure/extract.h"
#include "photogonio/measure/manifest.h"
#include "photogonio/simulate/camera_view.h"
#include "photogonio/simulate/capture.h"
#include "photogonio/simulate/material.h"
#include "simulate/test_captures.h"

namespace photogonio::fit {
namespace {

nlohmann::json film_truth(double d_nm, double n_film, double n_substrate, double alpha) {
  return {{"model", "thin-film"},
          {"camera", "generic"},
          {"spd", "A"},
          {"params",
           {{"kd", {0.04, 0.12, 0.09}},
            {"alpha", alpha},
            {"d", d_nm},
            {"n_film", n_film},
            {"n_substrate", n_substrate}}}};
}

const nlohmann::json kSpectralStart{{"model", "thin-film"}, {"camera", "generic"}, {"spd", "A"}};

double param(const FitResult& r, const std::string& name) { return r.model->param(name); }

TEST(ThinFilmFit, CameraAndLightComeFromTheSidecar) {
  const auto truth = brdf::make_model(film_truth(350, 1.45, 2.4, 0.2));
  auto table = synthetic_samples(*truth, test::six_lights(), {.columns = 20});
  FitOptions o;
  o.model = "thin-film";
  // A synthetic table names no camera: the channels have no known sensitivities.
  EXPECT_THROW(start_model(table, o), InputError);
  table.metadata["capture"] = {{"camera", "rgb"}, {"light_spd", "A"}};
  EXPECT_THROW(start_model(table, o), InputError);
  table.metadata["capture"] = {{"camera", "generic"}};
  EXPECT_THROW(start_model(table, o), InputError);
  table.metadata["capture"] = {{"camera", "generic"}, {"light_spd", "D65"}};
  const auto m = start_model(table, o);
  EXPECT_EQ(m->to_json()["camera"], "generic");
  EXPECT_EQ(m->to_json()["spd"], "D65");
  // A description's own camera and light win over the sidecar's.
  o.model_description = kSpectralStart;
  EXPECT_EQ(start_model(table, o)->to_json()["spd"], "A");
}

TEST(ThinFilmFit, RecoversTheFilmFromANoiselessTableOfTheModel) {
  const auto truth = brdf::make_model(film_truth(620, 1.8, 1.5, 0.15));
  const auto table = synthetic_samples(*truth, test::six_lights(), {.columns = 60});
  FitOptions o;
  o.model_description = kSpectralStart;
  o.uncertainty = false;
  const FitResult r = fit_samples(table, o);
  EXPECT_NEAR(param(r, "d"), 620.0, 0.01 * 620.0);
  EXPECT_NEAR(param(r, "n_film"), 1.8, 0.01 * 1.8);
  EXPECT_NEAR(param(r, "alpha"), 0.15, 0.01 * 0.15);
}

// A noisy capture of a built-in simulator material (six lights, the small test sensor, the
// generic camera under illuminant A), extracted.
struct BuiltinCapture {
  std::unique_ptr<simulate::Material> material;
  simulate::CaptureSpec spec;
  measure::SampleTable table;
};

BuiltinCapture capture_builtin(
    const std::string& name, std::uint64_t seed,
    const geometry::Setup& setup = photogonio::test::small_setup({0.0, -10.0, -20.0, -30.0, -40.0, -50.0}),
    int column_stride = 1) {
  BuiltinCapture c;
  c.material = simulate::make_material(name);
  c.spec.setup = setup;
  c.spec.column_stride = column_stride;
  c.spec.material = c.material.get();
  c.spec.material_spec = name;
  c.spec.camera = simulate::camera_choice("generic");
  c.spec.sensor = simulate::SensorModel::from_name("default");
  c.spec.seed = seed;
  const auto dir = photogonio::test::temp_dir("thin-film-" + name);
  const auto capture = simulate::simulate_capture(c.spec, dir);
  c.table = measure::extract(measure::load_manifest(capture.manifest));
  std::filesystem::remove_all(dir);
  return c;
}

// The mean ΔE00 of a fitted model against the truth at every usable sample, as the fit's metrics
// compute it (the truth in place of the measurement); `usable` receives their number.
double mean_de00_against_truth(const BuiltinCapture& c, const brdf::Model& model, std::size_t* usable_count) {
  const auto& table = c.table;
  const simulate::CameraView view(*c.material, c.spec.camera, colour::illuminant_from_spec("A"));
  const auto rows = select_rows(table, {}, false);
  measure::SampleTable truth;
  truth.channels = table.channels;
  truth.quantity = table.quantity;
  truth.metadata = table.metadata;
  std::vector<char> usable(table.size(), 0);
  for (std::size_t i : rows) usable[i] = 1;
  for (std::size_t i = 0; i < table.size(); ++i) {
    measure::Sample sample = table.row(i);
    if (!usable[i]) {  // left as measured: only the usable samples are compared
      truth.append(sample);
      continue;
    }
    const Eigen::ArrayXd b = view.radiance_factor_one(Eigen::Vector3d(table.lx[i], table.ly[i], table.lz[i]),
                                                      Eigen::Vector3d(table.vx[i], table.vy[i], table.vz[i]));
    for (Eigen::Index k = 0; k < b.size(); ++k) sample.beta[static_cast<std::size_t>(k)] = b[k];
    truth.append(sample);
  }
  const auto matrix =
      colour::fit_matrix_from_sensitivities(colour::generic_camera(), colour::Observer::cie1931_2deg);
  const SampleSet s = make_sample_set(truth, rows, matrix);
  Eigen::ArrayXXd f(static_cast<Eigen::Index>(s.size()), static_cast<Eigen::Index>(model.channel_count()));
  model.eval(s.directions, f);
  const Metrics m = compute_metrics(s, f, table.channels, 0);
  if (usable_count) *usable_count = rows.size();
  return m.colour ? m.colour->de00_mean : std::numeric_limits<double>::infinity();
}

// The simulator's blue-green (n 1.45, 350 nm on n 2.4, GGX α 0.2, teal base), captured with
// noise, fitted with `auto`.
TEST(ThinFilmFit, SlowRecoversTheBlueGreenFilmFromANoisyCapture) {
  const auto c = capture_builtin("blue-green", 11);
  FitOptions o;
  o.model = "thin-film";
  o.uncertainty = false;
  const FitResult r = fit_samples(c.table, o);
  EXPECT_NEAR(param(r, "d"), 350.0, 0.02 * 350.0);
  std::size_t usable = 0;
  const double de00 = mean_de00_against_truth(c, *r.model, &usable);
  EXPECT_LE(de00, 1.0);
  EXPECT_GT(usable, 300u);
  // The figures for docs/fit.md, in the XML report (--gtest_output=xml).
  RecordProperty("d_nm", std::to_string(param(r, "d")));
  RecordProperty("de00_mean", std::to_string(de00));
}

// The same on the default setup ([Sole2019]'s, six lights) as the demo captures it: a band of 64
// rows about the optical centre, every 8th column.
TEST(ThinFilmFit, SlowRecoversTheBlueGreenFilmOnTheDefaultSetup) {
  geometry::Setup setup = geometry::default_setup({0.0, -10.0, -20.0, -30.0, -40.0, -50.0});
  const int rows = 64;
  const int first = static_cast<int>(std::floor(setup.camera.principal_y_px + 0.5)) - rows / 2;
  setup.camera.height_px = rows;
  setup.camera.principal_y_px -= first;
  const auto c = capture_builtin("blue-green", 1, setup, 8);
  FitOptions o;
  o.model = "thin-film";
  o.uncertainty = false;
  const FitResult r = fit_samples(c.table, o);
  EXPECT_NEAR(param(r, "d"), 350.0, 0.02 * 350.0);
  std::size_t usable = 0;
  const double de00 = mean_de00_against_truth(c, *r.model, &usable);
  EXPECT_LE(de00, 1.0);
  RecordProperty("usable", std::to_string(usable));
  RecordProperty("d_nm", std::to_string(param(r, "d")));
  RecordProperty("de00_mean", std::to_string(de00));
  RecordProperty("fit_s", std::to_string(r.time_s));
}

// A material the model was not written from: the simulator's pearl-stack (two stacked films,
// titania over silica on mica), which one film cannot reproduce exactly. Fitted with `auto` like
// the models without an interference term, thin-film's mean ΔE00 against the truth is at most a
// third of the best of theirs on the same samples.
TEST(ThinFilmFit, SlowBeatsTheOtherModelsThreefoldOnATwoFilmStack) {
  const auto c = capture_builtin("pearl-stack", 13);
  auto de00_of = [&](const std::string& model) {
    FitOptions o;
    o.model = model;
    o.uncertainty = false;
    const double de00 = mean_de00_against_truth(c, *fit_samples(c.table, o).model, nullptr);
    RecordProperty("de00_" + model, std::to_string(de00));  // docs/fit.md's figures (XML report)
    return de00;
  };
  const double film = de00_of("thin-film");
  double best_other = std::numeric_limits<double>::infinity();
  for (const char* m : {"abc", "ggx", "cook-torrance", "ward", "lafortune"})
    best_other = std::min(best_other, de00_of(m));
  EXPECT_LE(film, best_other / 3.0) << "thin-film " << film << ", best other " << best_other;
}

// `auto` against the global optimum on 20 films (thickness 260-1400 nm, two index pairs), each
// a noisy table (2 % Gaussian) fitted with the χ² cost; the reference is the fit polished from
// the truth. Global = χ² within 1 of the reference: Δχ² = 1 bounds the 68 % confidence interval
// of one parameter (Press et al., Numerical Recipes §15.6), so such points are statistically one
// minimum; another interference order costs orders of magnitude more.
TEST(ThinFilmFit, SlowAutoFindsTheGlobalOptimumForNineteenOfTwentySeeds) {
  int global = 0;
  std::string missed;
  for (int seed = 1; seed <= 20; ++seed) {
    const bool high_substrate = seed % 2 == 0;
    const auto truth_json = film_truth(200.0 + 60.0 * seed, high_substrate ? 1.45 : 2.0,
                                       high_substrate ? 2.4 : 1.5, 0.12 + 0.01 * (seed % 5));
    const auto truth = brdf::make_model(truth_json);
    const auto table =
        synthetic_samples(*truth, test::six_lights(),
                          {.columns = 30, .noise_relative = 0.02, .seed = static_cast<std::uint64_t>(seed)});
    FitOptions ref;
    ref.model_description = truth_json;
    ref.cost = CostKind::chi2;
    ref.optimizer.kind = OptimizerKind::bobyqa;
    ref.uncertainty = false;
    const double reference = fit_samples(table, ref).cost_value;
    FitOptions o;
    o.model_description = kSpectralStart;
    o.cost = CostKind::chi2;
    o.optimizer.seed = static_cast<std::uint64_t>(seed);
    o.uncertainty = false;
    const double found = fit_samples(table, o).cost_value;
    if (found <= reference + 1.0)
      ++global;
    else
      missed += " seed " + std::to_string(seed) + " (d " + std::to_string(200 + 60 * seed) + " nm)";
  }
  EXPECT_GE(global, 19) << "missed:" << missed;
}

}  // namespace
}  // namespace photogonio::fit
