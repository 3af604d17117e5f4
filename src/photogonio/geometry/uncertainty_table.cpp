#include "photogonio/geometry/uncertainty_table.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <vector>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/statistics.h"
#include "photogonio/geometry/batch_geometry.h"
#include "photogonio/geometry/usable_region.h"

namespace photogonio::geometry {

UncertaintyTable uncertainty_table(const Setup& setup, const SetupSigmas& sigmas,
                                   const UncertaintyTableOptions& o) {
  const double row = o.row_px;
  const bool mc = o.monte_carlo;
  UncertaintyTable t;
  const RowGeometry g = row_geometry(setup, row, {0, -1, o.stride});
  const UsableRegion usable = usable_region(g);
  std::vector<int> columns;
  std::vector<std::uint8_t> in_usable;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g.hit[k]) {
      columns.push_back(g.column[k]);
      in_usable.push_back(usable.usable[k]);
    }
  if (columns.empty()) throw ComputeError("no pixel of row " + format_number(row) + " sees the cylinder");

  std::vector<std::string> header = {"light_id",      "column",          "theta_s_deg",   "u_theta_s_deg",
                                     "inplane_i_deg", "u_inplane_i_deg", "inplane_r_deg", "u_inplane_r_deg"};
  if (mc)
    for (const char* q : {"theta_s_deg", "inplane_i_deg", "inplane_r_deg"})
      for (const char* b : {"lo95_", "hi95_"}) header.push_back(std::string(b) + q);
  CsvWriter csv(header);
  csv.comment(mc ? "photogonio uncertainty: Monte Carlo (JCGM 101:2008), " + std::to_string(o.draws) +
                       " draws, seed " + std::to_string(o.seed) +
                       "; values are the draws' means, u the standard deviations, lo95/hi95 the "
                       "2.5 % and 97.5 % quantiles"
                 : std::string("photogonio uncertainty: first-order propagation (JCGM 100:2008 Eq 10), "
                               "central-difference sensitivities; values at the nominal inputs"));
  csv.comment("angles in degrees; inplane_* = atan2(d_x, d_z) in the local frame; row " + format_number(row));
  csv.comment("provenance: " + o.provenance);

  std::size_t& written = t.rows_written;
  std::size_t& left_out = t.left_out;
  std::ostringstream summary;
  summary << std::fixed << std::setprecision(2);
  for (std::size_t j = 0; j < setup.lights.size(); ++j) {
    const auto u =
        mc ? mc_angle_uncertainty(setup, sigmas, static_cast<int>(j), columns, row, {o.draws, o.seed, true})
           : gum_angle_uncertainty(setup, sigmas, static_cast<int>(j), columns, row);
    std::vector<double> us, ui, ur, ls, li, lr;
    for (std::size_t c = 0; c < u.size(); ++c) {
      const AngleUncertainty& e = u[c];
      if (!e.valid) {
        ++left_out;
        continue;
      }
      std::vector<std::string> f = {setup.lights[j].id,
                                    std::to_string(e.column),
                                    format_number(e.theta_s_deg),
                                    format_number(e.u_theta_s_deg),
                                    format_number(e.inplane_i_deg),
                                    format_number(e.u_inplane_i_deg),
                                    format_number(e.inplane_r_deg),
                                    format_number(e.u_inplane_r_deg)};
      if (mc)
        for (double v : {e.lo95_theta_s_deg, e.hi95_theta_s_deg, e.lo95_inplane_i_deg, e.hi95_inplane_i_deg,
                         e.lo95_inplane_r_deg, e.hi95_inplane_r_deg})
          f.push_back(format_number(v));
      csv.row(f);
      ++written;
      if (in_usable[c]) {
        us.push_back(e.u_theta_s_deg), ui.push_back(e.u_inplane_i_deg), ur.push_back(e.u_inplane_r_deg);
        ls.push_back(e.linear_theta_s_deg), li.push_back(e.linear_inplane_i_deg),
            lr.push_back(e.linear_inplane_r_deg);
      }
    }
    const auto mx = [](const std::vector<double>& v) {
      return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
    };
    summary << setup.lights[j].id << " (" << us.size() << " usable columns): u(theta_S) median "
            << upper_median(us) << " max " << mx(us) << "; u(inplane_i) median " << upper_median(ui)
            << " max " << mx(ui) << "; u(inplane_r) median " << upper_median(ur) << " max " << mx(ur)
            << " deg\n";
    if (!mc)
      summary << "  worst-case linear sum: theta_S median " << upper_median(ls) << " max " << mx(ls)
              << "; inplane_i median " << upper_median(li) << " max " << mx(li) << "; inplane_r median "
              << upper_median(lr) << " max " << mx(lr) << " deg\n";
  }
  if (left_out)
    csv.comment("columns left out: " + std::to_string(left_out) + " (a perturbation misses the cylinder)");
  t.csv = csv.str();
  t.summary = summary.str();
  return t;
}

}  // namespace photogonio::geometry
