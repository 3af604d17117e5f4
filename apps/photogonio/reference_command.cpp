// `photogonio reference to-samples | simulate`: a reference instrument's table as a SampleTable,
// and the virtual instrument's table of a material (docs/gonio.md).
#include <iostream>

#include "command.h"
#include "commands.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/gonio/compare_run.h"
#include "photogonio/gonio/to_samples.h"
#include "photogonio/measure/sample_table.h"
#include "photogonio/simulate/instrument.h"
#include "photogonio/simulate/material.h"

namespace {

using namespace photogonio;
namespace fs = std::filesystem;

struct ToSamplesArgs {
  cli::CommonOptions common;
  std::string reference, sensitivities, spd = "A", observer = "1931-2", convention;
  bool xyz = false;
  double reference_uncertainty = 0.0;
};

const photogonio::cli::CommandSpec reference_to_samples_command{
    "reference to-samples", "a reference instrument's table as a SampleTable (for fitting)",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<ToSamplesArgs>();
      cmd.add_option("reference", a->reference, "reference table CSV (docs/gonio.md)").required();
      cmd.add_option("--sensitivities", a->sensitivities,
                     "camera sensitivities (SSF CSV or 'generic'): camera channels");
      cmd.add_flag("--xyz", a->xyz, "CIE XYZ/100 channels (perfect diffuser Y = 1) instead");
      cmd.add_option("--spd", a->spd, "the light: A | D50 | D65 | E | SPD.csv").capture_default_str();
      cmd.add_option("--observer", a->observer, "1931-2 | 1964-10").capture_default_str();
      cmd.add_option("--angle-convention", a->convention,
                     "ours | specular-positive (overrides the file's comment)");
      cmd.add_option("--reference-uncertainty", a->reference_uncertainty,
                     "relative standard uncertainty → u_beta")
          .capture_default_str()
          .at_least(0);
      cli::add_out_option(cmd, a->common, "output SampleTable CSV (+ .json sidecar)");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        const fs::path out(a->common.out);
        std::vector<fs::path> inputs{a->reference};
        if (!a->sensitivities.empty() && a->sensitivities != "generic") inputs.emplace_back(a->sensitivities);
        check_output_path(out, {a->common.force, inputs});
        check_output_path(fs::path(out.string() + ".json"), {a->common.force, inputs});
        gonio::ReadOptions ro;
        if (!a->convention.empty()) {
          ro.convention = gonio::parse_convention(a->convention);
          if (!ro.convention)
            throw InputError("--angle-convention", 0, "", "expected ours | specular-positive");
        }
        if (!(a->reference_uncertainty >= 0.0))
          throw InputError("--reference-uncertainty", 0, "", "must be >= 0");
        const gonio::ReferenceTable table = gonio::read_reference_csv(a->reference, ro);
        gonio::ChannelChoice choice{a->sensitivities, a->spd, a->observer, a->xyz};
        const gonio::ChannelReference ref = gonio::reference_in_channels(table, choice);
        measure::SampleTable t = gonio::reference_to_samples(ref, a->reference_uncertainty);
        Provenance p;
        p.command = cli::invocation();
        p.inputs = inputs;
        p.options = {{"sensitivities", a->sensitivities},
                     {"xyz", a->xyz},
                     {"spd", a->spd},
                     {"observer", a->observer},
                     {"convention", a->convention},
                     {"reference_uncertainty", a->reference_uncertainty}};
        t.metadata["provenance"] = provenance_json(p);
        t.metadata["instrument"] = table.instrument;
        measure::write_sample_table(t, out);
        if (!a->common.quiet)
          std::cout << "wrote " << t.size() << " samples (" << t.light_ids().size()
                    << " incidence rows, channels " << ref.conversion << ") to " << out.string() << "\n";
      });
    }};

struct ReferenceSimulateArgs {
  cli::CommonOptions common;
  std::string material, instrument = "gcms-3b", convention = "specular-positive";
  double omega_sr = 1e-3, fine_halfwidth = 10.0;
};

const photogonio::cli::CommandSpec reference_simulate_command{
    "reference simulate", "what a virtual GCMS-3B or LAMBDA 1050 measures of a material",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<ReferenceSimulateArgs>();
      cmd.add_option("--material", a->material, "built-in name, MODEL.json or MERL .binary").required();
      cmd.add_option("--instrument", a->instrument, "gcms-3b | lambda-1050").capture_default_str();
      cmd.add_option("--angle-convention", a->convention, "of the written file: ours | specular-positive")
          .capture_default_str();
      cmd.add_option("--detector-solid-angle-sr", a->omega_sr, "ω_r (lambda-1050)")
          .capture_default_str()
          .positive();
      cmd.add_option("--fine-halfwidth-deg", a->fine_halfwidth,
                     "1° steps within this of the specular direction")
          .capture_default_str()
          .in_range(0, 180);
      cli::add_out_option(cmd, a->common, "output reference table CSV (long form)");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        const fs::path out(a->common.out);
        check_output_path(out, {a->common.force, {fs::path(a->material)}});
        simulate::InstrumentOptions o;
        o.instrument = a->instrument;
        o.detector_solid_angle_sr = a->omega_sr;
        o.fine_halfwidth_deg = a->fine_halfwidth;
        const auto conv = gonio::parse_convention(a->convention);
        if (!conv) throw InputError("--angle-convention", 0, "", "expected ours | specular-positive");
        o.convention = *conv;
        const auto material = simulate::make_material(a->material);
        Provenance p;
        p.command = cli::invocation();
        p.options = {{"material", a->material}, {"instrument", a->instrument}, {"convention", a->convention}};
        simulate::write_instrument_reference(*material, o, out, {"provenance: " + provenance_json(p).dump()});
        if (!a->common.quiet) std::cout << "wrote " << out.string() << "\n";
      });
    }};

}  // namespace

void photogonio::cli::register_reference(Registry& r) {
  r.add(reference_to_samples_command);
  r.add(reference_simulate_command);
}
