// `photogonio run MANIFEST.toml --out DIR`: extract → SampleTable → fit each model → samples,
// fits, summary and plots in DIR (docs/fit.md).
#include <filesystem>
#include <iostream>

#include "command.h"
#include "commands.h"
#include "fit_options.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/fit/pipeline.h"
#include "photogonio/measure/manifest.h"
#include "photogonio/report/report.h"

namespace {

using namespace photogonio;

struct RunArgs {
  cli::CommonOptions common;
  std::string manifest, train_lights;
  cli::MainJobArgs job;
  int stride = 0;
  cli::OptimizerArgs opt;
};

const photogonio::cli::CommandSpec run_command{
    "run", "the main job: extract a capture, fit models, write the summary and plots",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<RunArgs>();
      cmd.add_option("manifest", a->manifest, "capture manifest (photogonio simulate writes one)").required();
      a->job.add(cmd);
      cmd.add_option("--train-lights", a->train_lights, "fit on these light ids, test on the others");
      cmd.add_option("--stride", a->stride, "column stride (0: the manifest's)").at_least(0);
      a->opt.add(cmd);
      cli::add_seed_option(cmd, a->common);
      cli::add_out_option(cmd, a->common, "the output directory");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        check_output_path(a->common.out,
                          {a->common.force, measure::load_manifest(a->manifest).input_files()});
        fit::PipelineOptions o;
        o.models = a->job.model_list();
        o.cost = fit::parse_cost(a->job.cost);
        o.optimizer = a->opt.options(a->common.seed);
        o.train_lights = cli::split_list(a->train_lights);
        o.column_stride = a->stride;
        o.quiet = a->common.quiet;
        Provenance p;
        p.command = cli::invocation();
        p.inputs = {a->manifest};
        p.options = {{"models", o.models}, {"cost", a->job.cost}, {"optimizer", a->opt.optimizer}};
        p.seed = a->common.seed;
        o.provenance = provenance_json(p);
        StagedDirectory staged(a->common.out);
        const auto out = fit::run_pipeline(a->manifest, staged.path(), o);
        report::ReportOptions ro;
        ro.seed = a->common.seed;
        ro.command = {cli::invocation()};
        // Named after the output directory, not its staging name.
        ro.title = "photogonio report — " + std::filesystem::path(a->common.out).filename().string();
        report::write_report(staged.path(), staged.path() / "report.html", ro);
        staged.commit();
        for (const auto& w : out.warnings) std::cerr << "warning: " << w << "\n";
        if (!a->common.quiet) {
          std::cout << "wrote " << a->common.out << ": " << out.samples_csv.string() << ", "
                    << out.fits.size() << " fits, " << out.summary_csv.string() << ", "
                    << out.summary_md.string() << ", " << out.plots.size() << " plots\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_run(Registry& r) { r.add(run_command); }
