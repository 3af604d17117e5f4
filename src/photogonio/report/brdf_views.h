#pragma once
// BRDF views of each fitted model as a graphics user expects them (as BRDF Explorer draws them):
// the in-plane lobe in polar form at three incidence angles, and f_r over (θ_h, θ_d).
#include <string>

#include "photogonio/report/figure.h"
#include "photogonio/report/run_data.h"

namespace photogonio::report {

// The views of every fit whose model the page can evaluate (a subsection of `curves`).
std::string brdf_views(const RunData& run, PageCounters& page);

}  // namespace photogonio::report
