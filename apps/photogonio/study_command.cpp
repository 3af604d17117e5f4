// `photogonio study SAMPLES.csv --models … --costs … --optimizers … --seeds … --out DIR`: every
// non-empty subset of the lights × models × costs × optimisers × seeds (docs/fit.md).
#include <iostream>

#include "command.h"
#include "commands.h"
#include "fit_options.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/fit/study.h"
#include "photogonio/measure/sample_table.h"

namespace {

using namespace photogonio;

struct StudyArgs {
  cli::CommonOptions common;
  std::string samples, models = "abc", costs = "m2", optimizers = "auto", seeds = "1", lights, matrix, shard;
  int threads = 0;
  cli::OptimizerArgs opt;
};

const photogonio::cli::CommandSpec study_command{
    "study", "fit every subset of the lights (2^n - 1) x models x costs x optimizers x seeds",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<StudyArgs>();
      cmd.add_option("samples", a->samples, "SampleTable CSV").required();
      cmd.add_option("--models", a->models, "comma-separated model names").capture_default_str();
      cmd.add_option("--costs", a->costs, "comma-separated costs: " + fit::cost_names_list())
          .capture_default_str();
      cmd.add_option("--optimizers", a->optimizers, "comma-separated optimisers").capture_default_str();
      cmd.add_option("--seeds", a->seeds, "comma-separated seeds").capture_default_str();
      cmd.add_option("--lights", a->lights, "the lights to combine (default: all)");
      cmd.add_option("--matrix", a->matrix, "M.json (camera → XYZ) for ΔE_u'v' and ΔE00");
      cmd.add_option("--threads", a->threads, "worker threads (0: all cores)").at_least(0);
      cmd.add_option("--shard", a->shard,
                     "K/N: run every N-th job from the K-th into DIR/shard-K-of-N/ (the last shard to "
                     "finish merges DIR/results.csv); auto: K and N from mpirun or srun");
      a->opt.add(cmd, false);
      cli::add_out_option(cmd, a->common, "the study directory (resumed when it holds the same study)");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        const auto table = measure::read_sample_table(a->samples);
        fit::StudyOptions o;
        o.models = cli::split_list(a->models);
        o.costs.clear();
        for (const auto& c : cli::split_list(a->costs)) o.costs.push_back(fit::parse_cost(c));
        o.optimizers.clear();
        for (const auto& k : cli::split_list(a->optimizers)) o.optimizers.push_back(fit::parse_optimizer(k));
        o.seeds.clear();
        for (const auto& s : cli::split_list(a->seeds)) {
          std::size_t used = 0;
          try {
            if (s.find_first_not_of("0123456789") != std::string::npos) throw std::invalid_argument(s);
            o.seeds.push_back(std::stoull(s, &used));
          } catch (const std::exception&) {
            throw InputError("--seeds: '" + s + "' is not a non-negative integer");
          }
        }
        if (o.models.empty() || o.costs.empty() || o.optimizers.empty() || o.seeds.empty())
          throw InputError("study: --models, --costs, --optimizers and --seeds need at least one value each");
        o.lights = cli::split_list(a->lights);
        o.base.optimizer = a->opt.options(1);
        o.base.matrix =
            a->matrix.empty() ? fit::matrix_from_table(table) : colour::read_matrix_json(a->matrix);
        o.quiet = a->common.quiet;
        o.threads = a->threads;
        if (!a->shard.empty()) o.shard = fit::parse_shard(a->shard, "--shard");
        Provenance p;
        p.command = cli::invocation();
        p.inputs = {a->samples};
        if (!a->matrix.empty()) p.inputs.push_back(a->matrix);
        p.options = fit::study_config_json(o);
        check_output_against_inputs(a->common.out, {a->samples, a->samples + ".json", a->matrix});
        const auto r = fit::run_study(table, o, a->common.out, a->common.force, provenance_json(p));
        if (a->common.quiet) return;
        if (o.shard.count > 1) {
          std::cout << "shard " << o.shard.index << "/" << o.shard.count << ": " << r.shard_jobs << " of "
                    << r.jobs << " fits (" << r.done_before << " done before, " << r.run_now << " now); ";
          if (r.merged)
            std::cout << "every shard is done: merged " << r.results_csv.string() << " and "
                      << r.summary_csv.string() << "\n";
          else
            std::cout << "other shards are still running; the last to finish merges "
                      << r.results_csv.string() << "\n";
          return;
        }
        std::cout << r.jobs << " fits (" << r.done_before << " done before, " << r.run_now << " now); wrote "
                  << r.results_csv.string() << " and " << r.summary_csv.string() << "\n";
      });
    }};

}  // namespace

void photogonio::cli::register_study(Registry& r) { r.add(study_command); }
