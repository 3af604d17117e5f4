#pragma once
// Every command file of the command line has one register function, called from commands.cpp.
#include "command.h"

namespace photogonio::cli {

void register_brdf(Registry& r);
void register_calibrate_colour(Registry& r);
void register_calibrate_geometry(Registry& r);
void register_calibrate_response(Registry& r);
void register_capture_init(Registry& r);
void register_capture_check(Registry& r);
void register_colour(Registry& r);
void register_compare(Registry& r);
void register_demo(Registry& r);
void register_export(Registry& r);
void register_extract(Registry& r);
void register_fit(Registry& r);
void register_geometry(Registry& r);
void register_merl(Registry& r);
void register_reference(Registry& r);
void register_render(Registry& r);
void register_report(Registry& r);
void register_run(Registry& r);
void register_simulate(Registry& r);
void register_study(Registry& r);
void register_uncertainty(Registry& r);
void register_version(Registry& r);
void register_commands(Registry& r);

// Every command, registered in one place.
Registry all_commands();

}  // namespace photogonio::cli
