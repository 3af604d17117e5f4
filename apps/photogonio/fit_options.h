#pragma once
// Options shared by `photogonio fit`, `study`, `run` and `demo` (docs/fit.md).
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "photogonio/core/error.h"
#include "photogonio/fit/fit.h"

namespace photogonio::cli {

inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

// Optimiser settings every fitting command accepts.
struct OptimizerArgs {
  std::string optimizer = "auto";
  int population = 0, generations = 0, max_evaluations = 0, restarts = 0;
  bool random_start = false;
  std::string polish = "bobyqa";

  void add(Command& cmd, bool with_name = true) {
    if (with_name)
      cmd.add_option("--optimizer", optimizer, "auto | nelder-mead | bobyqa | ga | cmaes | de")
          .capture_default_str();
    cmd.add_option("--population", population, "population of ga/cmaes/de (0: max(40, 10·dimension))")
        .at_least(0);
    cmd.add_option("--generations", generations, "generations of ga/cmaes/de (0: 150, cmaes 100)")
        .at_least(0);
    cmd.add_option("--max-evaluations", max_evaluations, "budget of each local run (0: 400·dimension + 2000)")
        .at_least(0);
    cmd.add_option("--restarts", restarts, "nelder-mead: further runs from the best point").at_least(0);
    cmd.add_flag("--random-start", random_start,
                 "nelder-mead: start from a random point in the bounds (seeded)");
    cmd.add_option("--polish", polish, "local polish after a global method: bobyqa | nelder-mead | none")
        .capture_default_str();
  }
  fit::OptimizerOptions options(unsigned long long seed) const {
    fit::OptimizerOptions o;
    o.kind = fit::parse_optimizer(optimizer);
    o.seed = seed;
    o.population = population;
    o.generations = generations;
    o.max_evaluations = max_evaluations;
    o.restarts = restarts;
    o.random_start = random_start;
    if (polish != "bobyqa" && polish != "nelder-mead" && polish != "none")
      throw InputError("--polish: '" + polish + "' is not bobyqa, nelder-mead or none");
    o.polish = polish;
    return o;
  }
};

// The main job's models and cost (`run`, `demo`).
struct MainJobArgs {
  std::string models = "abc,cook-torrance,ward,lafortune", cost = "m2";

  void add(Command& cmd) {
    cmd.add_option("--models", models, "comma-separated model names").capture_default_str();
    cmd.add_option("--cost", cost, "cost function: " + fit::cost_names_list()).capture_default_str();
  }
  std::vector<std::string> model_list() const {
    auto m = split_list(models);
    if (m.empty()) throw InputError("--models: give at least one model");
    return m;
  }
};

}  // namespace photogonio::cli
