// `photogonio report DIR --out report.html`: the self-contained HTML report of a run directory.
#include <iostream>

#include <nlohmann/json.hpp>

#include "command.h"
#include "commands.h"
#include "photogonio/report/report.h"

namespace {

using namespace photogonio;

struct ReportArgs {
  cli::CommonOptions common;
  std::string dir;
  bool no_render = false;
  int render_size = 160;
  int render_spp = 16;
  std::string title;
};

const photogonio::cli::CommandSpec report_command{
    "report", "write the self-contained HTML report of a `photogonio run` directory",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<ReportArgs>();
      cmd.add_option("dir", a->dir,
                     "the run directory (samples.csv, FIT JSONs, summary, study CSV, renders/)")
          .required();
      cli::add_out_option(cmd, a->common, "the HTML file to write");
      cmd.add_flag("--no-render", a->no_render, "do not render the fitted models");
      cmd.add_option("--render-size", a->render_size, "size of each model's render (px)")
          .capture_default_str();
      cmd.add_option("--render-spp", a->render_spp, "samples per pixel of the renders").capture_default_str();
      cmd.add_option("--title", a->title, "page title");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cli::add_seed_option(cmd, a->common);
      cmd.callback([a] {
        report::ReportOptions o;
        o.render = !a->no_render;
        o.render_size_px = a->render_size;
        o.render_spp = a->render_spp;
        o.seed = a->common.seed;
        o.title = a->title;
        o.force = a->common.force;
        o.command = {cli::invocation()};
        const auto s = report::write_report(a->dir, a->common.out, o);
        if (a->common.json) {
          std::cout << nlohmann::json{{"html", s.html.string()}, {"samples", s.samples}, {"fits", s.fits},
                                      {"plots", s.plots},        {"renders", s.renders}, {"study", s.study},
                                      {"sections", s.sections},  {"notes", s.notes}}
                           .dump(2)
                    << "\n";
        } else if (!a->common.quiet) {
          std::cout << "wrote " << s.html.string() << " (" << s.fits << " fits, " << s.plots << " plots, "
                    << s.renders << " renders)\n";
          for (const auto& n : s.notes) std::cerr << "note: " << n << "\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_report(Registry& r) { r.add(report_command); }
