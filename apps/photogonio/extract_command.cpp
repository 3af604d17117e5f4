// `photogonio extract`: a capture manifest → a SampleTable (CSV + JSON sidecar), docs/measure.md.
#include <iostream>

#include "command.h"
#include "commands.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/measure/extract.h"
#include "photogonio/measure/manifest.h"
#include "photogonio/measure/sample_table.h"

namespace {

using namespace photogonio;

struct ExtractArgs {
  cli::CommonOptions common;
  std::string manifest;
  int stride = 0;
  int min_usable_samples = 0;
  bool brdf = false;
  double geometry_tolerance_deg = measure::GeometryCheckOptions{}.tolerance_deg;
};

const photogonio::cli::CommandSpec extract_command{
    "extract", "extract reflectance samples (SampleTable) from a capture manifest",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<ExtractArgs>();
      cmd.add_option("manifest", a->manifest, "the capture's manifest.toml").required();
      cli::add_out_option(cmd, a->common, "the SampleTable CSV to write (its sidecar is OUT.json)");
      cmd.add_option("--stride", a->stride, "column stride (default: the manifest's column_stride)")
          .at_least(0);
      cmd.add_option("--min-usable-samples", a->min_usable_samples,
                     "a light with fewer usable samples is an error (default: the manifest's "
                     "min_usable_samples, else 20)");
      cmd.add_flag("--brdf", a->brdf, "write f_r = β/π (1/sr) instead of the radiance factor β");
      cmd.add_option(
             "--geometry-tolerance-deg", a->geometry_tolerance_deg,
             "largest disagreement of the cylinder's edges in the pictures with the setup, in degrees "
             "of theta_S (0: no geometry check)")
          .capture_default_str()
          .at_least(0);
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cmd.callback([a] {
        const measure::Manifest m = measure::load_manifest(a->manifest);
        const std::filesystem::path out(a->common.out);
        const auto inputs = m.input_files();
        check_output_path(out, {a->common.force, inputs});
        check_output_path(out.string() + ".json", {a->common.force, inputs});
        if (a->stride < 0) throw InputError("--stride", 0, "", "must be a positive integer");
        measure::ExtractOptions opt;
        opt.column_stride = a->stride;
        if (a->min_usable_samples < 0)
          throw InputError("--min-usable-samples", 0, "", "must be a positive integer");
        opt.min_usable_samples = a->min_usable_samples;
        opt.quantity = a->brdf ? "brdf" : "radiance_factor";
        opt.geometry_check.tolerance_deg = a->geometry_tolerance_deg;
        measure::ExtractSummary s;
        measure::SampleTable t = measure::extract(m, opt, &s);
        Provenance p;
        p.command = cli::invocation();
        p.inputs = inputs;
        p.options = {{"stride", a->stride}, {"quantity", opt.quantity}};
        t.metadata["provenance"] = provenance_json(p);
        measure::write_sample_table(t, out);
        const nlohmann::json j{{"samples", s.samples},        {"usable", s.usable},
                               {"saturated", s.saturated},    {"underexposed", s.underexposed},
                               {"outside_usable", s.outside}, {"out", out.string()}};
        if (a->common.json) {
          std::cout << j.dump(2) << "\n";
        } else if (!a->common.quiet) {
          std::cout << "wrote " << s.samples << " samples (" << s.usable << " usable, " << s.saturated
                    << " saturated, " << s.underexposed << " under-exposed, " << s.outside
                    << " outside the usable region) to " << out.string() << "\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_extract(Registry& r) { r.add(extract_command); }
