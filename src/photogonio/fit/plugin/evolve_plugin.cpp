// The global-optimiser plugin libphotogonio_evolve.so (fit/evolve_table.h): pagmo2's simple
// genetic algorithm [PaperVII], CMA-ES and differential evolution.
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "photogonio/fit/evolve_table.h"

namespace {

using photogonio::fit::detail::EvolveAlgorithm;
using photogonio::fit::detail::EvolvedPopulation;
using photogonio::fit::detail::EvolveRequest;

struct Problem {
  std::function<double(const double*)> cost;
  std::vector<double> lower, upper;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {cost(x.data())}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lower, upper}; }
};

EvolvedPopulation evolve(const EvolveRequest& r) {
  const auto d = static_cast<int>(r.lower.size());
  const auto gens = static_cast<unsigned>(r.generations);
  pagmo::problem prob{Problem{r.cost, r.lower, r.upper}};
  pagmo::population pop{prob, static_cast<pagmo::population::size_type>(r.population), r.seed};
  // The start point takes one place in the population ([Sole2019]'s guess is not thrown away).
  if (!r.start.empty()) pop.set_x(0, r.start);
  switch (r.algorithm) {
    case EvolveAlgorithm::sga: {
      // Simulated binary crossover and polynomial mutation [Deb1995], tournament of 2.
      pagmo::sga algo(gens, 0.9, 10.0, 1.0 / std::max(1, d), 20.0, 2u, "sbx", "polynomial", "tournament",
                      r.seed);
      pop = algo.evolve(pop);
      break;
    }
    case EvolveAlgorithm::cmaes: {
      pagmo::cmaes algo(gens, -1, -1, -1, -1, 0.3, 1e-14, 1e-14, false, true, r.seed);
      pop = algo.evolve(pop);
      break;
    }
    case EvolveAlgorithm::de: {
      pagmo::de algo(gens, 0.7, 0.9, 2u, 1e-14, 1e-14, r.seed);
      pop = algo.evolve(pop);
      break;
    }
  }
  EvolvedPopulation out;
  out.x = pop.get_x();
  for (const auto& f : pop.get_f()) out.cost.push_back(f[0]);
  return out;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const photogonio::fit::detail::EvolveTable*
photogonio_evolve_table() {
  static const photogonio::fit::detail::EvolveTable table{photogonio::fit::detail::kEvolveTableVersion,
                                                          evolve};
  return &table;
}
