// Whole jobs, as the command line runs them: extract (a capture manifest → a SampleTable,
// `photogonio extract`) and simulate (a synthetic capture of a known material,
// `photogonio simulate`).
#include <filesystem>
#include <memory>

#include <pybind11/stl.h>

#include "bindings.h"
#include "photogonio/brdf/model.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/geometry/central_rows.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/measure/extract.h"
#include "photogonio/measure/manifest.h"
#include "photogonio/simulate/capture.h"
#include "photogonio/simulate/material.h"

namespace photogonio::python {

void bind_jobs(py::module_& m) {
  m.def(
      "extract",
      [](const py::object& manifest_path, int stride, bool brdf) {
        const std::string path = path_argument(manifest_path);
        if (stride < 0) throw InputError("stride", 0, "", "must be a positive integer");
        py::gil_scoped_release release;
        const measure::Manifest manifest = measure::load_manifest(path);
        measure::ExtractOptions o;
        o.column_stride = stride;
        o.quantity = brdf ? "brdf" : "radiance_factor";
        auto table = std::make_shared<measure::SampleTable>(measure::extract(manifest, o));
        Provenance p;
        p.command = "python: photogonio.extract";
        p.inputs = manifest.input_files();
        p.options = {{"stride", stride}, {"quantity", o.quantity}};
        table->metadata["provenance"] = provenance_json(p);
        return table;
      },
      py::arg("manifest"), py::arg("stride") = 0, py::arg("brdf") = false,
      R"(Extract the reflectance samples of a capture, as `photogonio extract` does
(docs/measure.md): per light, HDR-merge the bracket (dark frames subtracted),
average the sample and reference strips' rows per column and form the radiance
factor against the reference white ([PaperVI, Eq 2-3]).

manifest: the capture's manifest.toml. stride: the column stride (0: the
manifest's). brdf: f_r = beta/pi (1/sr) instead of the radiance factor.
Returns a SampleTable (write it with .write). The GIL is released while the
library works. Raises InputError for a bad manifest or capture.)");

  m.def(
      "simulate",
      [](const py::object& material_arg, const py::object& out_arg, const py::object& setup_arg,
         const std::string& camera, const std::vector<double>& exposures, const std::string& noise,
         const std::string& spd, int bits, int stride, std::uint64_t seed, bool force) {
        const std::filesystem::path out = path_argument(out_arg);
        std::vector<std::filesystem::path> inputs;
        geometry::Setup setup;
        if (setup_arg.is_none()) {
          setup = geometry::central_rows(geometry::default_setup(), 64);
        } else if (py::isinstance<geometry::Setup>(setup_arg)) {
          setup = setup_arg.cast<geometry::Setup>();
        } else {
          inputs.emplace_back(path_argument(setup_arg));
          setup = geometry::load_setup(inputs.back());
        }
        std::unique_ptr<simulate::Material> material;
        std::string material_spec;
        if (py::isinstance<brdf::Model>(material_arg)) {
          const auto& model = material_arg.cast<const brdf::Model&>();
          material_spec = model.to_json().dump();
          material = simulate::make_model_material(model.clone(), material_spec);
        } else {
          material_spec = path_argument(material_arg);
          if (std::filesystem::exists(material_spec)) inputs.emplace_back(material_spec);
          material = simulate::make_material(material_spec);
        }
        auto guarded = inputs;
        for (const auto& f : {camera, spd})
          if (std::filesystem::is_regular_file(f)) guarded.emplace_back(f);
        check_output_path(out, {force, guarded});
        if (stride < 1) throw InputError("stride", 0, "", "must be a positive integer");

        simulate::CaptureSpec spec;
        spec.setup = setup;
        spec.material = material.get();
        spec.material_spec = material_spec;
        spec.camera = simulate::camera_choice(camera);
        spec.light_spd_spec = spd;
        spec.exposures_s = exposures;
        spec.sensor = simulate::SensorModel::from_name(noise);
        spec.sensor.bits = bits;
        if (bits == 16) spec.sensor.black_level_dn = 2048.0;
        spec.seed = seed;
        spec.column_stride = stride;
        Provenance p;
        p.command = "python: photogonio.simulate";
        p.inputs = inputs;
        p.options = {{"material", material_spec},
                     {"camera", camera},
                     {"exposures", exposures},
                     {"noise", noise},
                     {"spd", spd},
                     {"bits", bits}};
        p.seed = seed;
        spec.provenance = provenance_json(p);
        std::string manifest;
        {
          py::gil_scoped_release release;
          StagedDirectory staged(out);
          const auto result = simulate::simulate_capture(spec, staged.path());
          staged.commit();
          manifest = (out / result.manifest.filename()).string();
        }
        return manifest;
      },
      py::arg("material"), py::arg("out"), py::arg("setup") = py::none(), py::arg("camera") = "generic",
      py::arg("exposures") = std::vector<double>{0.01, 0.04, 0.16, 0.5}, py::arg("noise") = "default",
      py::arg("spd") = "A", py::arg("bits") = 14, py::arg("stride") = 1, py::arg("seed") = 1,
      py::arg("force") = false,
      R"(Write a synthetic capture of a known material, as `photogonio simulate` does
(docs/simulate.md): 16-bit TIFFs per light and exposure, dark frames,
setup.toml, manifest.toml and simulation.json in the new directory OUT.

material: a built-in name ('munsell-white', 'cyan', 'magenta', 'red', 'gold',
'blue-green'), a Model, a MODEL.json or a MERL .binary. setup: a Setup, a setup
TOML path, or None for the built-in setup with lights 0, -20, -30, -40 degrees
and 64 rows about the optical centre (Setup.default(lights, rows) for others).
camera: 'generic', 'rgb' or an SSF CSV. exposures: the bracket in seconds.
noise: 'default' or 'none'. spd: the light's SPD ('A', 'D50', 'D65', 'E' or a
CSV). bits: 14 or 16. stride: the column stride written to the manifest.
force: replace an existing OUT. Returns the manifest's path; nothing is left
half-written on failure. The GIL is released while the library renders.)");
}

}  // namespace photogonio::python
