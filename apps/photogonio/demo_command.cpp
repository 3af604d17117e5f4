// `photogonio demo --out DIR`: simulates the built-in materials gold, blue-green and red and runs
// the whole chain on each (colour calibration, capture, extraction, fits, the lighting-subset
// study, the comparison with the virtual gonio-spectrophotometer, renders, the report:
// DIR/<material>/…); `make run` calls it.
#include <iostream>

#include "command.h"
#include "commands.h"
#include "fit_options.h"
#include "photogonio/jobs/demo.h"

namespace {

using namespace photogonio;

struct DemoArgs {
  cli::CommonOptions common;
  std::string materials = "gold,blue-green,red";
  cli::MainJobArgs job{"abc,ggx,cook-torrance,ward,lafortune", "m2"};
  std::string goniochromatic_models = "thin-film";
  std::string study_models = "abc,ggx", study_costs = "m2,chi2";
  int study_max_evaluations = 1500;
  bool no_study = false, no_compare = false;
  int rows = 64, stride = 8;
  int render_px = 160, render_spp = 32;
  cli::OptimizerArgs opt;
};

const photogonio::cli::CommandSpec demo_command{
    "demo", "simulate gold, blue-green and red and run the main job on each",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<DemoArgs>();
      cmd.add_option("--materials", a->materials, "comma-separated built-in materials").capture_default_str();
      a->job.add(cmd);
      cmd.add_option("--goniochromatic-models", a->goniochromatic_models,
                     "models fitted in addition on the goniochromatic materials (blue-green, pearl-stack); "
                     "'' for none")
          .capture_default_str();
      cmd.add_option("--rows", a->rows, "sensor rows simulated about the optical centre")
          .capture_default_str()
          .at_least(1);
      cmd.add_option("--stride", a->stride, "column stride of the extraction")
          .capture_default_str()
          .at_least(1);
      cmd.add_option("--render-px", a->render_px,
                     "size of the side-by-side renders of truth and fits (0: no renders)")
          .capture_default_str()
          .at_least(0);
      cmd.add_option("--render-spp", a->render_spp, "samples per pixel of those renders")
          .capture_default_str()
          .at_least(1);
      cmd.add_option("--study-models", a->study_models, "models of the lighting-subset study")
          .capture_default_str();
      cmd.add_option("--study-costs", a->study_costs, "costs of the study: " + fit::cost_names_list())
          .capture_default_str();
      cmd.add_option("--study-max-evaluations", a->study_max_evaluations,
                     "evaluation budget of each study fit (local BOBYQA from the model's start)")
          .capture_default_str()
          .at_least(1);
      cmd.add_flag("--no-study", a->no_study, "leave out the lighting-subset study");
      cmd.add_flag("--no-compare", a->no_compare,
                   "leave out the comparison with the virtual gonio-spectrophotometer");
      a->opt.add(cmd);
      cli::add_seed_option(cmd, a->common);
      cli::add_out_option(cmd, a->common, "the output directory");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        jobs::DemoOptions o;
        o.out = a->common.out;
        o.force = a->common.force;
        o.materials = cli::split_list(a->materials);
        o.job.models = a->job.model_list();
        o.job.cost = fit::parse_cost(a->job.cost);
        o.goniochromatic_models = cli::split_list(a->goniochromatic_models);
        o.job.optimizer = a->opt.options(a->common.seed);
        o.study = !a->no_study;
        o.study_models = cli::split_list(a->study_models);
        o.study_costs.clear();
        for (const auto& c : cli::split_list(a->study_costs)) o.study_costs.push_back(fit::parse_cost(c));
        o.study_optimizer.max_evaluations = a->study_max_evaluations;
        o.study_optimizer.seed = a->common.seed;
        o.compare = !a->no_compare;
        o.rows = a->rows;
        o.stride = a->stride;
        o.render_px = a->render_px;
        o.render_spp = a->render_spp;
        o.seed = a->common.seed;
        o.quiet = a->common.quiet;
        o.command = cli::invocation();
        const auto result = jobs::run_demo(o);
        for (const auto& w : result.warnings) std::cerr << "warning: " << w << "\n";
        if (!a->common.quiet) {
          std::cout << "wrote " << a->common.out << " (see " << a->common.out << "/README.md)\n";
          for (const auto& m : result.materials)
            std::cout << "report of " << m.name << ": " << m.report.string() << "\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_demo(Registry& r) { r.add(demo_command); }
