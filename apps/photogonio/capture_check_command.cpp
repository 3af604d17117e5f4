// `photogonio capture check`: the geometry check of a capture (the cylinder's silhouette and
// terminators in the pictures against the setup) and, with --refine-setup, the setup refined
// from the pictures; docs/measure.md.
#include <iostream>

#include "command.h"
#include "commands.h"
#include "photogonio/measure/capture_check.h"

namespace {

using namespace photogonio;

struct CaptureCheckArgs {
  cli::CommonOptions common;
  std::string manifest;
  bool refine = false;
  double tolerance_deg = measure::GeometryCheckOptions{}.tolerance_deg;
};

const photogonio::cli::CommandSpec capture_check_command{
    "capture check",
    "check the setup against the cylinder's edges in the pictures; --refine-setup refines it from them",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<CaptureCheckArgs>();
      cmd.add_option("MANIFEST", a->manifest, "the capture's manifest.toml").required();
      cmd.add_flag(
          "--refine-setup", a->refine,
          "refine the camera distance, focal length, principal point x, yaw and each light's theta_L "
          "from the pictures; write SETUP.refined.toml beside the manifest and point the manifest's "
          "setup at it");
      cmd.add_option("--geometry-tolerance-deg", a->tolerance_deg,
                     "largest disagreement of an edge, in degrees of theta_S (0: no check)")
          .capture_default_str()
          .at_least(0);
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cmd.callback([a] {
        measure::CaptureCheckOptions o;
        o.geometry.tolerance_deg = a->tolerance_deg;
        o.refine_setup = a->refine;
        o.force = a->common.force;
        o.command = cli::invocation();
        const measure::CaptureCheckResult r = measure::capture_check(a->manifest, o);
        if (a->common.json)
          std::cout << r.json.dump(2) << "\n";
        else if (!a->common.quiet)
          std::cout << r.text;
        if (!a->refine) measure::require_geometry(measure::load_manifest(a->manifest), r.check);
      });
    }};

}  // namespace

void photogonio::cli::register_capture_check(Registry& r) { r.add(capture_check_command); }
