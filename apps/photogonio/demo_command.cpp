// `photogonio demo --out DIR`: simulates the built-in materials gold, blue-green and red and runs
// the main job on each (DIR/<material>/capture and DIR/<material>/…); `make run` calls it.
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
  cli::MainJobArgs job;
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
        o.job.optimizer = a->opt.options(a->common.seed);
        o.rows = a->rows;
        o.stride = a->stride;
        o.render_px = a->render_px;
        o.render_spp = a->render_spp;
        o.seed = a->common.seed;
        o.quiet = a->common.quiet;
        o.command = cli::invocation();
        const auto result = jobs::run_demo(o);
        for (const auto& w : result.warnings) std::cerr << "warning: " << w << "\n";
        if (!a->common.quiet)
          std::cout << "wrote " << a->common.out << " (see " << a->common.out << "/README.md)\n";
      });
    }};

}  // namespace

void photogonio::cli::register_demo(Registry& r) { r.add(demo_command); }
