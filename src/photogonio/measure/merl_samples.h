#pragma once
// A MERL table [Matusik2003] as a SampleTable, for fitting a model to a measured table: a chosen
// sampling of its bins (every n-th bin along θ_h, θ_d and φ_d, as ALTA and the MERL-fit
// literature subsample the 1.46 million bins [Ngan2005, §4]), pairs beyond a grazing limit left
// out, β = π f_r per channel r, g, b, and a stated relative uncertainty (a MERL file carries
// none).
#include <string>

#include "photogonio/brdf/merl.h"
#include "photogonio/measure/sample_table.h"

namespace photogonio::measure {

struct MerlSampling {
  // Take bins 0, step, 2·step, ... along θ_h (90 bins), θ_d (90) and φ_d (180).
  int theta_h_step = 3, theta_d_step = 3, phi_d_step = 6;
  // Pairs with θ_i or θ_r above this (degrees) are left out: grazing bins are the least reliable
  // of a MERL measurement [Ngan2005, §4].
  double max_theta_deg = 80.0;
  // u_β = relative_u · β (the cost chi2 and the χ² figures need an uncertainty).
  double relative_u = 0.01;
};

// One sample per chosen bin with data (negative MERL entries are "no data" and skipped): the pair
// (l, v) of the bin's half/difference angles (θ_h = (i/90)² π/2, θ_d = j/90 · π/2,
// φ_d = k/180 · π, φ_h = 0 — the positions MerlTable::tabulate samples), light_id "merl",
// column = the bin's index in the table. InputError when a step is below 1, the grazing limit is
// outside (0, 90] or no bin is left.
SampleTable merl_sample_table(const brdf::MerlTable& table, const MerlSampling& sampling,
                              const std::string& source);

}  // namespace photogonio::measure
