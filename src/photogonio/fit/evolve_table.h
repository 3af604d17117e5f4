#pragma once
// The interface of the global-optimiser plugin (libphotogonio_evolve.so, core/plugin.h):
// pagmo2's population-based algorithms behind one function, so that only a fit that runs a
// global stage loads pagmo2. The plugin and the library are built together;
// kEvolveTableVersion guards against a plugin from another build.
#include <functional>
#include <vector>

namespace photogonio::fit::detail {

inline constexpr int kEvolveTableVersion = 1;
inline constexpr const char* kEvolveTableSymbol = "photogonio_evolve_table";

enum class EvolveAlgorithm { sga, cmaes, de };

struct EvolveRequest {
  EvolveAlgorithm algorithm = EvolveAlgorithm::sga;
  std::vector<double> lower, upper;  // the box
  std::vector<double> start;         // one member of the first population (empty: none)
  int population = 0;
  int generations = 0;
  unsigned seed = 0;
  std::function<double(const double*)> cost;
};

struct EvolvedPopulation {
  std::vector<std::vector<double>> x;  // members
  std::vector<double> cost;            // their costs
};

struct EvolveTable {
  int version;
  EvolvedPopulation (*evolve)(const EvolveRequest& request);
};

}  // namespace photogonio::fit::detail
