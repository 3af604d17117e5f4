#pragma once
// The demo (`photogonio demo`, `make run`): built-in materials simulated on a setup like [Sole2019]'s
// and the whole chain run on each: DIR/<material>/colour (camera sensitivities → M̂ → the
// ColorChecker evaluation), DIR/<material>/capture (the simulated capture), the extraction, fits,
// summary and plots (fit/pipeline.h), DIR/<material>/study (the lighting-subset study),
// DIR/<material>/comparison (against the virtual gonio-spectrophotometer, demo_steps.h),
// DIR/<material>/renders (the truth beside every fit, truth_comparison.h),
// DIR/<material>/report.html, and DIR/README.md indexing them all.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "photogonio/fit/pipeline.h"

namespace photogonio::jobs {

// The demo's main job: every analytic model the thesis fits, GGX included.
inline fit::PipelineOptions demo_job() {
  fit::PipelineOptions o;
  o.models = {"abc", "ggx", "cook-torrance", "ward", "lafortune"};
  return o;
}
// The study's fits: BOBYQA from the model's start with a budget of 1500 evaluations.
inline fit::OptimizerOptions demo_study_optimizer() {
  fit::OptimizerOptions o;
  o.kind = fit::OptimizerKind::bobyqa;
  o.max_evaluations = 1500;
  return o;
}

struct DemoOptions {
  std::filesystem::path out;  // the output directory, written whole or not at all
  bool force = false;         // replace an existing `out`
  std::vector<std::string> materials{"gold", "blue-green", "red"};  // built-in simulator materials
  // Models, cost and optimizer of the main job; its quiet and provenance are set per material.
  fit::PipelineOptions job = demo_job();
  // Models fitted in addition on the goniochromatic materials (those whose truth has an
  // interference lobe: blue-green, pearl-stack), after the main job's.
  std::vector<std::string> goniochromatic_models{"thin-film"};
  // The lighting-subset study: every non-empty subset of the lights × these models × costs, each
  // fit by a local optimiser from the model's start (a global search per subset would cost
  // minutes); no study when `study` is false.
  bool study = true;
  std::vector<std::string> study_models{"abc", "ggx"};
  std::vector<fit::CostKind> study_costs{fit::CostKind::m2, fit::CostKind::chi2};
  fit::OptimizerOptions study_optimizer = demo_study_optimizer();
  bool compare = true;          // compare the samples with the virtual gonio-spectrophotometer
  int rows = 64;                // sensor rows simulated about the optical centre
  int stride = 8;               // column stride of the extraction
  int render_px = 160;          // size of the truth-beside-fits renders (0: none)
  int render_spp = 32;          // their samples per pixel
  unsigned long long seed = 1;  // of every random process
  bool quiet = false;           // no progress on standard error
  std::string command;          // the command line, recorded in the provenance
};

struct DemoMaterial {
  std::string name;
  fit::PipelineOutput job;       // paths relative to DIR/<name>
  std::filesystem::path report;  // DIR/<name>/report.html (in DIR as finally named)
  nlohmann::json checker;        // the ColorChecker evaluation's summary
  nlohmann::json instrument;     // the comparison's summary.json; null without it
  nlohmann::json comparison;     // render::write_comparison's summary; null without renders
};

struct DemoResult {
  std::vector<DemoMaterial> materials;
  std::vector<std::string> warnings;  // of every material's main job
};

// Throws InputError (naming the option) for an empty material list or a render size outside
// 0..4096 or fewer than 1 sample per pixel, before anything is written.
DemoResult run_demo(const DemoOptions& options);

}  // namespace photogonio::jobs
