// The one list of the command files: adding a command file adds its line here.
#include "commands.h"

namespace photogonio::cli {

namespace {
// The one registry, alive until the program ends: `commands` and `export merl` refer to it.
Registry& the_registry() {
  static Registry registry;
  return registry;
}
}  // namespace

Registry all_commands() {
  Registry& r = the_registry();
  if (!r.commands().empty()) return r;
  register_brdf(r);
  register_calibrate_colour(r);
  register_calibrate_geometry(r);
  register_calibrate_response(r);
  register_capture_init(r);
  register_capture_check(r);
  register_colour(r);
  register_compare(r);
  register_demo(r);
  register_export(r);
  register_extract(r);
  register_fit(r);
  register_geometry(r);
  register_merl(r);
  register_reference(r);
  register_render(r);
  register_report(r);
  register_run(r);
  register_simulate(r);
  register_study(r);
  register_uncertainty(r);
  register_version(r);
  register_commands(r);
  return r;
}

}  // namespace photogonio::cli
