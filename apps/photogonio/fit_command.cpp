// `photogonio fit SAMPLES.csv --model NAME --out FIT.json`: one model fitted to a SampleTable, or
// to a chosen sampling of a MERL .binary table's bins (docs/fit.md).
#include <cmath>
#include <filesystem>
#include <iostream>

#include "command.h"
#include "commands.h"
#include "fit_options.h"
#include "photogonio/brdf/registry.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/fit/fit.h"
#include "photogonio/measure/merl_samples.h"
#include "photogonio/measure/sample_table.h"

namespace {

using namespace photogonio;

struct FitArgs {
  cli::CommonOptions common;
  std::string samples, model, cost = "m2", train_lights, matrix, fix, tie;
  bool include_flagged = false;
  cli::OptimizerArgs opt;
  std::vector<double> merl_step{3, 3, 6};
  double merl_max_theta = 80.0, merl_u = 0.01;
};

bool is_merl(const std::string& path) { return std::filesystem::path(path).extension() == ".binary"; }

measure::SampleTable read_table(const FitArgs& a) {
  if (!is_merl(a.samples)) return measure::read_sample_table(a.samples);
  if (a.merl_step.size() != 3)
    throw InputError("--merl-step", 0, "", "three steps theta_h,theta_d,phi_d expected");
  for (double step : a.merl_step)
    if (!(step >= 1.0 && step <= 180.0 && step == std::floor(step)))
      throw InputError("--merl-step", 0, "", "every step must be a whole number from 1 to 180");
  measure::MerlSampling s;
  s.theta_h_step = static_cast<int>(a.merl_step[0]);
  s.theta_d_step = static_cast<int>(a.merl_step[1]);
  s.phi_d_step = static_cast<int>(a.merl_step[2]);
  s.max_theta_deg = a.merl_max_theta;
  s.relative_u = a.merl_u;
  return measure::merl_sample_table(brdf::MerlTable::read(a.samples), s, a.samples);
}

const photogonio::cli::CommandSpec fit_command{
    "fit", "fit a reflectance model to a SampleTable", [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<FitArgs>();
      cmd.add_option("samples", a->samples, "SampleTable CSV (photogonio extract) or a MERL .binary table")
          .required();
      cmd.add_option("--model", a->model,
                     "model name (photogonio brdf list) or a MODEL.json giving start values and options")
          .required();
      cmd.add_option("--cost", a->cost, fit::cost_names_list()).capture_default_str();
      cmd.add_option("--train-lights", a->train_lights,
                     "fit on these light ids (comma-separated), test on the others");
      cmd.add_option("--matrix", a->matrix, "M.json (camera → XYZ) for de00/euclid-xyz and the ΔE figures");
      cmd.add_option("--fix", a->fix,
                     "parameters held fixed: NAME or NAME=VALUE, comma-separated (e.g. eta=1.5)");
      cmd.add_option("--tie", a->tie,
                     "parameters tied: SOURCE=FOLLOWER, comma-separated (e.g. lobes[0].cx=lobes[0].cy)");
      cmd.add_flag("--include-flagged", a->include_flagged, "also fit samples that carry flags");
      cmd.add_option("--merl-step", a->merl_step, "MERL: every n-th bin along theta_h,theta_d,phi_d")
          .delimiter(',')
          .capture_default_str();
      cmd.add_option("--merl-max-theta", a->merl_max_theta,
                     "MERL: leave out pairs with theta_i or theta_r above (deg)")
          .capture_default_str()
          .in_range(1e-9, 90);
      cmd.add_option("--merl-u", a->merl_u, "MERL: relative standard uncertainty given to every bin")
          .capture_default_str()
          .positive();
      a->opt.add(cmd);
      cli::add_seed_option(cmd, a->common);
      cli::add_out_option(cmd, a->common, "the FitResult JSON to write");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        std::vector<std::filesystem::path> inputs{a->samples};
        if (!a->matrix.empty()) inputs.push_back(a->matrix);
        const bool model_file = std::filesystem::exists(a->model) && !std::filesystem::is_directory(a->model);
        if (model_file) inputs.push_back(a->model);
        auto guarded = inputs;  // and the SampleTable's sidecar
        if (!is_merl(a->samples)) guarded.emplace_back(a->samples + ".json");
        check_output_path(a->common.out, {a->common.force, guarded});
        const auto table = read_table(*a);
        fit::FitOptions o;
        if (model_file) {
          auto d = read_json_file(a->model);
          if (d.contains("model") && d["model"].is_object()) d = d["model"];  // a FitResult as the start
          if (!d.is_object() || !d.contains("model") || !d["model"].is_string())
            throw InputError(a->model, 0, "model", "must name the model (a string such as \"ward\")");
          o.model_description = d;
          o.model = d["model"].get<std::string>();
          // The description checked here, so that a bad one is named by its file.
          if (d.contains("channels") && d["channels"] != nlohmann::json(table.channels))
            throw InputError(a->model, 0, "channels",
                             "the model's channels " + d["channels"].dump() +
                                 " are not the samples' channels " + nlohmann::json(table.channels).dump());
          const auto* info = brdf::find_model_info(o.model);
          if (!info || !info->per_wavelength) {  // (a per-wavelength model needs the table's camera)
            nlohmann::json check = d;
            check["channels"] = table.channels;
            (void)brdf::make_model(check, a->model);
          }
        } else {
          o.model = a->model;
        }
        o.cost = fit::parse_cost(a->cost);
        o.optimizer = a->opt.options(a->common.seed);
        o.train_lights = cli::split_list(a->train_lights);
        o.constraints = fit::parse_constraints(cli::split_list(a->fix), cli::split_list(a->tie));
        o.include_flagged = a->include_flagged;
        o.matrix = a->matrix.empty() ? fit::matrix_from_table(table) : colour::read_matrix_json(a->matrix);
        const auto r = fit::fit_samples(table, o);
        Provenance p;
        p.command = cli::invocation();
        p.inputs = inputs;
        p.options = fit::fit_options_json(o);
        p.seed = a->common.seed;
        nlohmann::json input{{"samples", a->samples},
                             {"samples_provenance", table.metadata.value("provenance", nlohmann::json())}};
        if (is_merl(a->samples)) input["merl_sampling"] = table.metadata.at("merl_sampling");
        write_json_atomic(a->common.out,
                          fit::fit_result_json(r, {{"input", input}, {"provenance", provenance_json(p)}}));
        if (!a->common.quiet) {
          std::cout << r.model->name() << ": " << fit::cost_name(o.cost) << " = " << r.cost_value << " after "
                    << r.optimization.evaluations << " evaluations (" << r.optimization.stages << ", "
                    << r.time_s << " s)\n";
          for (const auto& pe : r.parameters) {
            std::cout << "  " << pe.label << " = " << pe.value;
            if (pe.u) std::cout << " ± " << *pe.u;
            if (pe.status != fit::ParamStatus::free) std::cout << " (" << fit::status_name(pe.status) << ")";
            if (pe.at_bound) std::cout << " [at bound]";
            if (pe.ill_conditioned) std::cout << " [ill-conditioned]";
            std::cout << "\n";
          }
          std::cout << "  ΔErr_p mean " << r.train.delta_err_p_mean << " % (train)";
          if (r.test.samples) std::cout << ", " << r.test.delta_err_p_mean << " % (test)";
          if (r.train.chi2_per_dof) std::cout << ", χ²/dof " << *r.train.chi2_per_dof;
          std::cout << "\nwrote " << a->common.out << "\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_fit(Registry& r) { r.add(fit_command); }
