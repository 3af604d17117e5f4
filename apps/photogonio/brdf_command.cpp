// `photogonio brdf list | eval | check`: the reflectance models, their values on a
// list of directions, and their physical checks.
#include <iostream>
#include <memory>

#include "command.h"
#include "commands.h"
#include "photogonio/brdf/checks.h"
#include "photogonio/brdf/directions_csv.h"
#include "photogonio/brdf/model_list.h"
#include "photogonio/brdf/registry.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"

namespace {

namespace fs = std::filesystem;
using namespace photogonio;
namespace cli = photogonio::cli;

const photogonio::cli::CommandSpec brdf_list_command{
    "brdf list", "the reflectance models with their parameters and bounds",
    [](photogonio::cli::Command& cmd) {
      auto o = std::make_shared<cli::CommonOptions>();
      cli::add_json_option(cmd, *o);
      cmd.callback([o] {
        const auto list = brdf::model_list_json();
        if (o->json) {
          std::cout << list.dump(2) << "\n";
          return;
        }
        for (const auto& m : list) {
          std::cout << m["name"].get<std::string>() << ": " << m["summary"].get<std::string>() << "\n";
          for (const auto& p : m["params"])
            std::cout << "  " << p["name"].get<std::string>() << " [" << p["lower"].get<double>() << ", "
                      << p["upper"].get<double>() << "] default " << p["default"].get<double>() << " ("
                      << p["scale"].get<std::string>() << ", unit " << p["unit"].get<std::string>()
                      << (p["per_channel_by_default"].get<bool>() ? ", per channel" : ", shared")
                      << "): " << p["meaning"].get<std::string>() << "\n";
        }
      });
    }};

struct EvalArgs {
  cli::CommonOptions common;
  std::string model, directions, camera, spd;
};

const photogonio::cli::CommandSpec brdf_eval_command{
    "brdf eval", "f_r of a model (1/sr) on a list of directions", [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<EvalArgs>();
      cmd.add_option("model", a->model, "MODEL.json: {\"model\", \"channels\", \"params\"} or a fit result")
          .required();
      cmd.add_option("--directions", a->directions, "DIRS.csv: theta_i_deg,phi_i_deg,theta_r_deg,phi_r_deg")
          .required();
      cmd.add_option("--camera", a->camera, "a model defined per wavelength: its camera, SSF.csv or generic");
      cmd.add_option("--spd", a->spd, "a model defined per wavelength: its light, A|D50|D65|E or SPD.csv");
      cli::add_out_option(cmd, a->common, "VALUES.csv: the four angles and f_<channel> in 1/sr");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        const fs::path out(a->common.out);
        check_output_path(out, {a->common.force, {a->model, a->directions}});
        const auto model = brdf::load_model(a->model, a->camera, a->spd);
        const auto dirs = brdf::read_directions_csv(a->directions);
        Eigen::ArrayXXd f(static_cast<Eigen::Index>(dirs.batch.size()),
                          static_cast<Eigen::Index>(model->channel_count()));
        model->eval(dirs.batch, f);
        Provenance p;
        p.command = cli::invocation();
        p.inputs = {a->model, a->directions};
        write_text_atomic(
            out, brdf::format_values_csv(dirs, f, model->channels(),
                                         {"provenance: " + provenance_json(p).dump(),
                                          "model: " + model->to_json().dump(), "f_<channel>: BRDF in 1/sr"}));
        if (!a->common.quiet)
          std::cout << "wrote " << dirs.batch.size() << " values to " << out.string() << "\n";
      });
    }};

struct CheckArgs {
  cli::CommonOptions common;
  std::string model;
  std::size_t pairs = 100000;
};

const photogonio::cli::CommandSpec brdf_check_command{
    "brdf check", "non-negativity, reciprocity, albedo table and energy verdict of a model",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<CheckArgs>();
      cmd.add_option("model", a->model, "MODEL.json").required();
      cmd.add_option("--pairs", a->pairs, "random direction pairs for reciprocity")
          .capture_default_str()
          .at_least(1);
      cli::add_seed_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cli::add_out_option(cmd, a->common, "also write the report as JSON here", false);
      cli::add_force_option(cmd, a->common);
      cmd.callback([a] {
        if (!a->common.out.empty()) check_output_path(a->common.out, {a->common.force, {a->model}});
        const auto model = brdf::load_model(a->model);
        brdf::CheckOptions opt;
        opt.reciprocity_pairs = a->pairs;
        opt.seed = a->common.seed;
        const auto check = brdf::check_physics(*model, opt);
        auto j = brdf::check_to_json(check);
        if (a->common.json)
          std::cout << j.dump(2) << "\n";
        else
          std::cout << brdf::format_check(check);
        if (!a->common.out.empty()) {
          Provenance p;
          p.command = cli::invocation();
          p.inputs = {a->model};
          p.seed = a->common.seed;
          p.options = {{"pairs", a->pairs}};
          j["provenance"] = provenance_json(p);
          j["description"] = model->to_json();
          write_json_atomic(a->common.out, j);
        }
      });
    }};

}  // namespace

void photogonio::cli::register_brdf(Registry& r) {
  r.add(brdf_list_command);
  r.add(brdf_eval_command);
  r.add(brdf_check_command);
}
