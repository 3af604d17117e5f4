// `photogonio simulate`: a synthetic capture (16-bit TIFFs, dark frames, manifest.toml) of a
// known material on the virtual cylinder setup (docs/simulate.md).
#include <cmath>
#include <iostream>
#include <sstream>

#include "command.h"
#include "commands.h"
#include "parse_number.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/simulate/capture.h"
#include "photogonio/simulate/instrument.h"
#include "photogonio/simulate/material.h"
#include "photogonio/simulate/ruler_strip.h"

namespace {

using namespace photogonio;

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw InputError(option, 0, "", "'" + item + "' is not a number (expected a comma-separated list)");
    }
  }
  if (out.empty()) throw InputError(option, 0, "", "expected a comma-separated list of numbers");
  return out;
}

// --ruler-ticks: FIRST:STEP:LAST (degrees, inclusive), a comma-separated list, or a CSV file
// with a column theta_s_deg.
std::vector<double> parse_ruler_ticks(const std::string& text) {
  if (std::filesystem::is_regular_file(text)) return read_csv(text).numbers("theta_s_deg");
  const auto c1 = text.find(':');
  if (c1 == std::string::npos) return parse_list(text, "--ruler-ticks");
  const auto c2 = text.find(':', c1 + 1);
  if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos)
    throw InputError("--ruler-ticks", 0, "",
                     "expected FIRST:STEP:LAST, a list or a CSV file, got '" + text + "'");
  const double first = cli::parse_number(text.substr(0, c1), "--ruler-ticks");
  const double step = cli::parse_number(text.substr(c1 + 1, c2 - c1 - 1), "--ruler-ticks");
  const double last = cli::parse_number(text.substr(c2 + 1), "--ruler-ticks");
  if (!(step > 0.0) || last < first)
    throw InputError("--ruler-ticks", 0, "", "FIRST:STEP:LAST needs STEP > 0 and LAST >= FIRST");
  if ((last - first) / step > 1000.0) throw InputError("--ruler-ticks", 0, "", "more than 1000 ticks");
  std::vector<double> out;
  for (int k = 0; first + k * step <= last + 1e-9 * step; ++k) out.push_back(first + k * step);
  return out;
}

measure::RowBand parse_rows(const std::string& text, const std::string& option) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw InputError(option, 0, "", "expected R0:R1, got '" + text + "'");
  const double r0 = cli::parse_number(text.substr(0, colon), option);
  const double r1 = cli::parse_number(text.substr(colon + 1), option);
  if (r0 != std::floor(r0) || r1 != std::floor(r1) || r0 < 0 || r1 <= r0 || r1 > 1e6)
    throw InputError(option, 0, "", "need whole rows 0 <= R0 < R1, got '" + text + "'");
  return {static_cast<int>(r0), static_cast<int>(r1)};
}

std::string light_id(double theta) {
  std::ostringstream s;
  s << "L" << theta;
  return s.str();
}

struct SimulateArgs {
  cli::CommonOptions common;
  std::string material, setup, camera = "generic", lights, exposures = "0.01,0.04,0.16,0.5",
                               noise = "default";
  std::string light_spd = "A";
  int rows = 64;
  int bits = 14;
  int stride = 1;
  std::string reference_out;  // what a gonio-spectrophotometer would measure
  std::string instrument = "gcms-3b";
  bool ruler = false;
  std::string ruler_rows, ruler_ticks = "-80:10:80";
  double ruler_tick_width_mm = geometry::RulerSpec{}.tick_width_mm;
};

const photogonio::cli::CommandSpec simulate_command{
    "simulate", "write a synthetic capture (images + manifest) of a known material",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<SimulateArgs>();
      cmd.add_option(
             "--material", a->material,
             "a built-in material (munsell-white, cyan, magenta, red, gold, blue-green, pearl-stack), a "
             "MODEL.json (a thin-film model is seen through --camera under --spd) or a MERL .binary")
          .required();
      cli::add_out_option(cmd, a->common, "the capture directory to write");
      cmd.add_option("--setup", a->setup, "setup TOML (default: the built-in setup, like [Sole2019]'s)");
      cmd.add_option("--camera", a->camera, "generic | rgb | SSF.csv").capture_default_str();
      cmd.add_option(
          "--lights", a->lights,
          "light angles θ_L in degrees, comma-separated (default 0,-20,-30,-40, or the setup's lights)");
      cmd.add_option("--exposures", a->exposures, "exposure bracket in seconds, comma-separated")
          .capture_default_str();
      cmd.add_option("--noise", a->noise, "default | none").capture_default_str();
      cmd.add_option("--spd", a->light_spd, "the light's SPD: A, D50, D65, E or a spectrum CSV")
          .capture_default_str();
      cmd.add_option("--rows", a->rows,
                     "built-in setup only: sensor rows kept about the optical centre (a region of interest; "
                     "0 = the full 2592)")
          .capture_default_str()
          .at_least(0);
      cmd.add_option("--bits", a->bits, "ADC bits: 14 or 16").capture_default_str();
      cmd.add_option("--stride", a->stride, "column stride written to the manifest")
          .capture_default_str()
          .at_least(1);
      cli::add_seed_option(cmd, a->common);
      cmd.add_option("--reference-out", a->reference_out,
                     "also write REF.csv: what a gonio-spectrophotometer would measure of the same material");
      cmd.add_option("--instrument", a->instrument, "for --reference-out: gcms-3b | lambda-1050")
          .capture_default_str();
      cmd.add_flag("--ruler", a->ruler,
                   "also render an angular-ruler strip (for photogonio calibrate ruler) in its own rows");
      auto ruler_rows = cmd.add_option(
          "--ruler-rows", a->ruler_rows,
          "with --ruler: its image rows R0:R1 (default: up to 12 rows ending 4 above the sample strip)");
      auto ruler_ticks = cmd.add_option("--ruler-ticks", a->ruler_ticks,
                                        "with --ruler: printed ticks (theta_S, deg) as FIRST:STEP:LAST, a "
                                        "comma-separated list or a CSV with a column theta_s_deg")
                             .capture_default_str();
      auto ruler_width = cmd.add_option("--ruler-tick-width", a->ruler_tick_width_mm,
                                        "with --ruler: printed tick width in mm (along the surface)")
                             .capture_default_str();
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a, ruler_rows, ruler_ticks, ruler_width] {
        if (!a->ruler)
          for (const auto& o : {ruler_rows, ruler_ticks, ruler_width})
            if (o.count() > 0) throw InputError("option " + o.name() + " needs --ruler");
        const std::filesystem::path out(a->common.out);
        std::vector<std::filesystem::path> inputs;
        if (!a->setup.empty()) inputs.push_back(a->setup);
        if (std::filesystem::exists(a->material)) inputs.push_back(a->material);
        if (a->ruler && std::filesystem::is_regular_file(a->ruler_ticks)) inputs.push_back(a->ruler_ticks);
        auto guarded = inputs;  // and the camera's and light's spectra, when files
        for (const auto& f : {a->camera, a->light_spd})
          if (std::filesystem::is_regular_file(f)) guarded.emplace_back(f);
        check_output_path(out, {a->common.force, guarded});
        if (!a->reference_out.empty()) check_output_path(a->reference_out, {a->common.force, guarded});

        geometry::Setup setup;
        if (a->setup.empty()) {
          const auto thetas = a->lights.empty() ? std::vector<double>{0.0, -20.0, -30.0, -40.0}
                                                : parse_list(a->lights, "--lights");
          setup = geometry::default_setup(thetas);
          if (a->rows < 0)
            throw InputError("--rows", 0, "", "must be 0 (full sensor) or a positive number of rows");
          if (a->rows > 0 && a->rows < setup.camera.height_px) {
            // A band of rows about the optical centre: every kept pixel has its full-sensor geometry.
            const int first = static_cast<int>(std::floor(setup.camera.principal_y_px + 0.5)) - a->rows / 2;
            setup.camera.height_px = a->rows;
            setup.camera.principal_y_px -= first;
          }
        } else {
          setup = geometry::load_setup(a->setup);
          if (!a->lights.empty()) {
            const geometry::Light base = setup.lights.empty() ? geometry::Light{} : setup.lights.front();
            setup.lights.clear();
            for (double t : parse_list(a->lights, "--lights")) {
              geometry::Light l = base;
              l.id = light_id(t);
              l.theta_deg = t;
              setup.lights.push_back(l);
            }
          }
        }
        const auto material = simulate::make_material(a->material, a->camera, a->light_spd);
        simulate::CaptureSpec spec;
        spec.setup = setup;
        spec.material = material.get();
        spec.material_spec = a->material;
        spec.camera = simulate::camera_choice(a->camera);
        spec.light_spd_spec = a->light_spd;
        spec.exposures_s = parse_list(a->exposures, "--exposures");
        spec.sensor = simulate::SensorModel::from_name(a->noise);
        spec.sensor.bits = a->bits;
        if (a->bits == 16) spec.sensor.black_level_dn = 2048.0;
        spec.seed = a->common.seed;
        if (a->stride < 1) throw InputError("--stride", 0, "", "must be a positive integer");
        spec.column_stride = a->stride;
        if (a->ruler) {
          simulate::RulerStripSpec r;
          r.ruler.tick_theta_s_deg = parse_ruler_ticks(a->ruler_ticks);
          r.ruler.tick_width_mm = a->ruler_tick_width_mm;
          if (!a->ruler_rows.empty()) r.rows = parse_rows(a->ruler_rows, "--ruler-rows");
          simulate::validate_ruler(r.ruler);
          spec.ruler = r;
        }
        Provenance p;
        p.command = cli::invocation();
        p.inputs = inputs;
        p.options = {{"material", a->material}, {"camera", a->camera}, {"exposures", a->exposures},
                     {"noise", a->noise},       {"spd", a->light_spd}, {"rows", a->rows},
                     {"bits", a->bits}};
        if (a->ruler)
          p.options["ruler"] = {{"rows", a->ruler_rows.empty() ? "auto" : a->ruler_rows},
                                {"ticks", a->ruler_ticks},
                                {"tick_width_mm", a->ruler_tick_width_mm}};
        p.seed = a->common.seed;
        spec.provenance = provenance_json(p);

        StagedDirectory staged(out);
        const auto result = simulate::simulate_capture(spec, staged.path());
        if (!a->reference_out.empty()) {
          simulate::InstrumentOptions instrument;
          instrument.instrument = a->instrument;
          simulate::write_instrument_reference(*material, instrument, a->reference_out,
                                               {"provenance: " + spec.provenance.dump()});
        }
        staged.commit();
        if (!a->common.quiet)
          std::cout << "wrote " << result.images.size() << " images of '" << a->material << "' ("
                    << setup.lights.size() << " lights × " << spec.exposures_s.size() << " exposures, "
                    << setup.camera.width_px << "×" << setup.camera.height_px << " px, noise " << a->noise
                    << ", seed " << a->common.seed << ") and " << (out / "manifest.toml").string() << "\n";
        if (!a->common.quiet && result.ruler_rows)
          std::cout << "ruler strip: rows " << result.ruler_rows->begin << ":" << result.ruler_rows->end
                    << ", " << spec.ruler->ruler.tick_theta_s_deg.size() << " ticks in "
                    << (out / "ruler_ticks.csv").string() << " (photogonio calibrate ruler IMAGE --manifest "
                    << (out / "manifest.toml").string() << ")\n";
      });
    }};

}  // namespace

void photogonio::cli::register_simulate(Registry& r) { r.add(simulate_command); }
