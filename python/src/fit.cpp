// photogonio.fit, photogonio.FitResult and photogonio.synthetic_samples: the library's fit of a
// model to a SampleTable (docs/fit.md), as `photogonio fit` runs it.
#include <memory>
#include <optional>

#include <pybind11/stl.h>

#include "bindings.h"
#include "photogonio/brdf/model.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/core/provenance.h"
#include "photogonio/fit/fit.h"
#include "photogonio/fit/synthetic.h"
#include "photogonio/geometry/setup.h"

namespace photogonio::python {
namespace {

// A finished fit: the library's result, its fitted model shared with Python and its JSON.
struct PyFitResult {
  std::shared_ptr<fit::FitResult> result;
  std::shared_ptr<brdf::Model> model;
  nlohmann::json json;
};

// fix/tie arguments: a list of "NAME" / "NAME=VALUE" (or "SOURCE=FOLLOWER") strings, or a dict.
std::vector<std::string> constraint_list(const py::object& value) {
  std::vector<std::string> out;
  if (value.is_none()) return out;
  if (py::isinstance<py::str>(value)) return {value.cast<std::string>()};
  if (py::isinstance<py::dict>(value)) {
    for (const auto& [key, item] : value.cast<py::dict>()) {
      const auto name = py::str(key).cast<std::string>();
      out.push_back(item.is_none() ? name : name + "=" + py::str(item).cast<std::string>());
    }
    return out;
  }
  return value.cast<std::vector<std::string>>();
}

// The model argument: a registered name, a description dict (or a FitResult's), a Model, or a
// MODEL.json path.
void set_model(fit::FitOptions& o, const py::object& model) {
  nlohmann::json description;
  if (py::isinstance<brdf::Model>(model)) {
    description = model.cast<const brdf::Model&>().to_json();
  } else if (py::isinstance<py::dict>(model)) {
    description = to_json(model);
  } else {
    const std::string text = path_argument(model);
    if (!std::filesystem::is_regular_file(text)) {
      o.model = text;
      return;
    }
    description = read_json_file(text);
  }
  if (description.contains("model") && description["model"].is_object()) description = description["model"];
  o.model_description = description;
  o.model = description.value("model", "");
}

std::optional<colour::ColourMatrix> matrix_argument(const py::object& matrix, const measure::SampleTable& t) {
  if (matrix.is_none()) return fit::matrix_from_table(t);
  if (py::isinstance<colour::ColourMatrix>(matrix)) return matrix.cast<colour::ColourMatrix>();
  if (py::isinstance<py::dict>(matrix)) return colour::matrix_from_json(to_json(matrix), "matrix");
  return colour::read_matrix_json(path_argument(matrix));
}

}  // namespace

void bind_fit(py::module_& m) {
  py::class_<PyFitResult>(m, "FitResult", R"(The result of photogonio.fit (docs/fit.md).

model: the fitted Model; parameters: per parameter value, standard
uncertainty, bounds and status; uncertainties: {label: u}; metrics: the error
metrics on the training, test and all samples; json: the FitResult JSON (what
`photogonio fit --out FIT.json` writes) as a dict.)")
      .def_property_readonly(
          "model", [](const PyFitResult& r) { return r.model; }, "The fitted model (a photogonio.Model).")
      .def_property_readonly(
          "cost", [](const PyFitResult& r) { return r.result->cost_value; }, "The cost at the optimum.")
      .def_property_readonly(
          "cost_name", [](const PyFitResult& r) { return fit::cost_name(r.result->options.cost); },
          "The cost function's name ('m2', 'chi2', 'de00', ...).")
      .def_property_readonly(
          "evaluations", [](const PyFitResult& r) { return r.result->optimization.evaluations; },
          "The cost evaluations the optimiser made.")
      .def_property_readonly(
          "stages", [](const PyFitResult& r) { return r.result->optimization.stages; },
          "The optimiser's stages ('ga+bobyqa', ...).")
      .def_property_readonly(
          "parameters", [](const PyFitResult& r) { return to_python(r.json["parameters"]); },
          "Per parameter: {label, name, channel, value, u, lower, upper, scale, status, at_bound, "
          "ill_conditioned, ...}: the FitResult JSON's 'parameters'.")
      .def_property_readonly(
          "uncertainties",
          [](const PyFitResult& r) {
            py::dict out;
            for (const auto& p : r.result->parameters)
              out[py::str(p.label)] = p.u ? py::cast(*p.u) : py::none();
            return out;
          },
          "{label: standard uncertainty}, None for a fixed or tied parameter (labels as 'kd[r]', 'alpha').")
      .def_property_readonly(
          "metrics",
          [](const PyFitResult& r) {
            py::dict out;
            for (const char* k : {"train", "test", "all"})
              out[k] = r.json[k].is_object() ? to_python(r.json[k]["metrics"]) : py::none();
            return out;
          },
          "{'train', 'test', 'all': the error metrics of those samples (None without test lights)}.")
      .def_property_readonly(
          "json", [](const PyFitResult& r) { return to_python(r.json); }, "The FitResult JSON as a dict.")
      .def("__repr__", [](const PyFitResult& r) {
        return "<photogonio.FitResult " + r.model->name() + ": " + fit::cost_name(r.result->options.cost) +
               " = " + std::to_string(r.result->cost_value) + ">";
      });

  m.def(
      "fit",
      [](std::shared_ptr<measure::SampleTable> table, const py::object& model, const std::string& cost,
         const std::string& optimizer, std::uint64_t seed, const std::vector<std::string>& train_lights,
         const py::object& matrix, const py::object& fix, const py::object& tie, bool include_flagged,
         int population, int generations, int max_evaluations, int restarts, bool random_start,
         const std::string& polish, bool uncertainty) {
        fit::FitOptions o;
        set_model(o, model);
        o.cost = fit::parse_cost(cost, "cost");
        o.optimizer.kind = fit::parse_optimizer(optimizer, "optimizer");
        o.optimizer.seed = seed;
        o.optimizer.population = population;
        o.optimizer.generations = generations;
        o.optimizer.max_evaluations = max_evaluations;
        o.optimizer.restarts = restarts;
        o.optimizer.random_start = random_start;
        o.optimizer.polish = polish;
        o.train_lights = train_lights;
        o.constraints = fit::parse_constraints(constraint_list(fix), constraint_list(tie));
        o.include_flagged = include_flagged;
        o.uncertainty = uncertainty;
        o.matrix = matrix_argument(matrix, *table);
        PyFitResult out;
        {
          py::gil_scoped_release release;
          out.result = std::make_shared<fit::FitResult>(fit::fit_samples(*table, o));
          Provenance p;
          p.command = "python: photogonio.fit";
          p.options = fit::fit_options_json(o);
          p.seed = seed;
          const nlohmann::json input{
              {"samples_provenance", table->metadata.value("provenance", nlohmann::json())}};
          out.json =
              fit::fit_result_json(*out.result, {{"input", input}, {"provenance", provenance_json(p)}});
          out.model = std::shared_ptr<brdf::Model>(out.result->model->clone());
        }
        return out;
      },
      py::arg("table"), py::arg("model"), py::arg("cost") = "m2", py::arg("optimizer") = "auto",
      py::arg("seed") = 1, py::arg("train_lights") = std::vector<std::string>{},
      py::arg("matrix") = py::none(), py::arg("fix") = py::none(), py::arg("tie") = py::none(),
      py::arg("include_flagged") = false, py::arg("population") = 0, py::arg("generations") = 0,
      py::arg("max_evaluations") = 0, py::arg("restarts") = 0, py::arg("random_start") = false,
      py::arg("polish") = "bobyqa", py::arg("uncertainty") = true,
      R"(Fit a reflectance model to a SampleTable, as `photogonio fit` does (docs/fit.md).

table: a SampleTable. model: a registered name ('ward', 'ggx', ...; see
photogonio.models()), a Model or a description dict giving start values and
options, or the path of a MODEL.json / FIT.json.
cost: 'm2' (default), 'chi2', 'rms', 'de00', 'euclid', 'euclid-xyz', ...
optimizer: 'auto' (default), 'nelder-mead', 'bobyqa', 'ga', 'cmaes', 'de'.
seed: the seed of every random choice (the same seed, the same fit).
train_lights: fit on these light ids, test on the others (default: all).
matrix: camera -> XYZ (a ColourMatrix, an M.json path or dict) for de00,
euclid-xyz and the colour-difference metrics; default: the table's own.
fix: parameters held fixed, ['eta=1.5', 'kd'] or {'eta': 1.5, 'kd': None}.
tie: parameters tied, ['lobes[0].cx=lobes[0].cy'] or {source: follower}.
include_flagged: also fit samples that carry flags.
population, generations, max_evaluations, restarts, random_start, polish:
the optimiser's settings (0: chosen from the dimension), as the CLI's options.
uncertainty: compute the parameters' standard uncertainties.

Returns a FitResult. The GIL is released while the library fits. Raises
InputError for a bad option or model description.)");

  m.def(
      "synthetic_samples",
      [](const brdf::Model& model, const geometry::Setup& setup, int columns, double min_cos,
         double noise_relative, double noise_absolute, double nominal_relative, std::uint64_t seed) {
        fit::SyntheticOptions o;
        o.columns = columns;
        o.min_cos = min_cos;
        o.noise_relative = noise_relative;
        o.noise_absolute = noise_absolute;
        o.nominal_relative = nominal_relative;
        o.seed = seed;
        py::gil_scoped_release release;
        return std::make_shared<measure::SampleTable>(fit::synthetic_samples(model, setup, o));
      },
      py::arg("model"), py::arg("setup"), py::arg("columns") = 200, py::arg("min_cos") = 0.1,
      py::arg("noise_relative") = 0.0, py::arg("noise_absolute") = 0.0, py::arg("nominal_relative") = 0.01,
      py::arg("seed") = 1,
      R"(A SampleTable of a known model without rendering images (docs/fit.md): one sample
per light and column of the setup's central row (COLUMNS per light over the lit
and seen part, cos theta_i and cos theta_r above MIN_COS), the model's radiance
factor there, with Gaussian noise of standard uncertainty
noise_relative * beta + noise_absolute (seeded). photogonio.simulate renders a
full virtual capture instead.)");
}

}  // namespace photogonio::python
