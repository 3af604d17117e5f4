#include "photogonio/measure/geometry_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/geometry/batch_geometry.h"
#include "photogonio/geometry/cylinder_edges.h"
#include "photogonio/measure/cylinder_edges.h"

namespace photogonio::measure {
namespace {

constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

int light_index_of(const geometry::Setup& setup, const std::string& id) {
  for (std::size_t i = 0; i < setup.lights.size(); ++i)
    if (setup.lights[i].id == id) return static_cast<int>(i);
  throw InputError("geometry check: light '" + id + "' is not in the setup");
}

double centre_row(const RowBand& rows) { return 0.5 * (rows.begin + rows.end - 1); }

std::string deg(double x) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << x;
  return s.str();
}

}  // namespace

GeometryCheck check_geometry(const Manifest& m, const std::vector<LightStripRows>& rows,
                             const GeometryCheckOptions& o) {
  GeometryCheck g;
  g.tolerance_deg = o.tolerance_deg;
  g.min_error_px = o.min_error_px;
  g.row_px = centre_row(m.reference_rows);
  if (m.reference.kind != ReferenceKind::kWhiteOnCylinder) return g;  // no white on the cylinder
  for (const LightStripRows& r : rows) {
    const int li = light_index_of(m.setup, r.light_id);
    const geometry::PredictedEdges p = geometry::predict_edges(m.setup, li, g.row_px);
    for (const auto& s : p.silhouettes) {
      if (!s.lit) continue;
      EdgeCheck e;
      e.light_id = r.light_id;
      e.edge = s.side == geometry::EdgeSide::kLeft ? "silhouette left" : "silhouette right";
      e.predicted_column_px = s.column_px;
      const auto c = measure_silhouette(r.reference, s.side);
      e.measured = c.has_value();
      e.measured_column_px = c.value_or(kNotMeasured);
      if (c) {
        e.error_px = *c - s.column_px;
        e.error_deg = e.error_px * p.dtheta_s_dcolumn_deg;  // θ_S grows with the column
      } else {
        e.note = "no step from a dark background to the lit reference strip";
      }
      g.edges.push_back(e);
    }
    for (const auto& t : p.terminators) {
      bool near_silhouette = false;
      for (const auto& s : p.silhouettes) near_silhouette |= std::abs(s.column_px - t.column_px) < 10.0;
      if (near_silhouette) continue;
      EdgeCheck e;
      e.light_id = r.light_id;
      e.edge = "terminator";
      e.predicted_column_px = t.column_px;
      const auto c = measure_terminator(r.reference, t.lit_on_left, t.column_px);
      e.measured = c.has_value();
      e.measured_column_px = c.value_or(kNotMeasured);
      if (c) {
        e.error_px = *c - t.column_px;
        const auto ts = geometry::theta_s_at_deg(m.setup, *c, g.row_px);
        e.error_deg = ts ? *ts - t.theta_s_deg : e.error_px * p.dtheta_s_dcolumn_deg;
      } else {
        e.note = "no ramp of the reference strip reaching zero";
      }
      g.edges.push_back(e);
    }
  }
  for (const EdgeCheck& e : g.edges) {
    if (!e.measured) continue;
    ++g.measured;
    g.max_abs_error_deg = std::max(g.max_abs_error_deg, std::abs(e.error_deg));
  }
  g.passed = true;
  for (const EdgeCheck& e : g.edges) g.passed = g.passed && !g.off(e);
  if (g.passed) return g;

  // Which setup values are likely wrong.
  const auto bad = [&](const EdgeCheck& e) { return g.off(e); };
  bool silhouette_bad = false;
  double shift_sum = 0.0, widen_sum = 0.0;
  int both = 0;
  for (const EdgeCheck& e : g.edges) silhouette_bad |= e.edge != "terminator" && bad(e);
  for (const LightStripRows& r : rows) {
    const EdgeCheck *l = nullptr, *rt = nullptr;
    for (const EdgeCheck& e : g.edges)
      if (e.light_id == r.light_id && e.measured) {
        if (e.edge == "silhouette left") l = &e;
        if (e.edge == "silhouette right") rt = &e;
      }
    if (l && rt) {
      ++both;
      shift_sum += 0.5 * (l->error_px + rt->error_px);
      widen_sum += rt->error_px - l->error_px;
    }
  }
  if (silhouette_bad) {
    std::string s = "the camera ([camera] distance_mm, focal_px, principal_x_px or yaw_deg of " +
                    m.setup_source + "): the silhouette is not where the setup puts it";
    if (both > 0) {
      const double shift = shift_sum / both, widen = widen_sum / both;
      if (std::abs(widen) > std::abs(shift))
        s += "; the cylinder looks " + std::string(widen > 0 ? "wider" : "narrower") + " by " +
             deg(std::abs(widen)) + " px than predicted: distance_mm or focal_px first";
      else
        s += "; the cylinder is shifted by " + deg(shift) +
             " px against the prediction: principal_x_px or yaw_deg first";
    }
    g.suspects.push_back(s);
  }
  for (const EdgeCheck& e : g.edges) {
    if (e.edge != "terminator" || !bad(e)) continue;
    // With its silhouette off too, the camera may explain the terminator: said once, below.
    bool own_silhouette_bad = false, own_silhouette = false;
    for (const EdgeCheck& s : g.edges) {
      own_silhouette_bad |= s.light_id == e.light_id && s.edge != "terminator" && bad(s);
      own_silhouette |= s.light_id == e.light_id && s.edge != "terminator" && s.measured;
    }
    if (own_silhouette_bad || (!own_silhouette && silhouette_bad)) continue;
    const auto& light = m.setup.light(e.light_id);
    g.suspects.push_back("light '" + e.light_id + "' theta_deg = " + format_number(light.theta_deg) +
                         ": its terminator is " + deg(e.error_deg) +
                         "° of θ_S off while the silhouette agrees, so θ_L is likely off by about that much");
  }
  bool terminator_with_camera = false;
  for (const EdgeCheck& e : g.edges)
    terminator_with_camera |= e.edge == "terminator" && bad(e) && silhouette_bad;
  if (terminator_with_camera)
    g.suspects.front() +=
        " (the terminators are off too: the camera's error moves them as well, and a light's theta_deg may "
        "add to it)";
  return g;
}

void require_geometry(const Manifest& m, const GeometryCheck& g) {
  if (g.passed) return;
  std::ostringstream s;
  s << "the geometry check failed: the cylinder's edges in the pictures disagree with the setup by up to "
    << deg(g.max_abs_error_deg) << "° of θ_S (tolerance " << deg(g.tolerance_deg) << "° and "
    << deg(g.min_error_px) << " px):";
  for (const EdgeCheck& e : g.edges)
    if (g.off(e))
      s << " light '" << e.light_id << "' " << e.edge << " at column " << deg(e.measured_column_px)
        << ", predicted " << deg(e.predicted_column_px) << " (" << deg(e.error_deg) << "°);";
  s << " likely wrong:";
  for (std::size_t i = 0; i < g.suspects.size(); ++i) s << (i ? "; " : " ") << g.suspects[i];
  s << ". Refine the setup from these pictures with `photogonio capture check " << m.path.string()
    << " --refine-setup`, or calibrate it with `photogonio calibrate ruler`";
  throw InputError(m.path.string(), 0, "setup", s.str());
}

double diffuse_profile_misfit(const geometry::Setup& setup, int light_index, const RowBand& rows,
                              const std::vector<double>& profile) {
  const auto rg = geometry::row_geometry(setup, centre_row(rows));
  const auto& e = rg.light[static_cast<std::size_t>(light_index)].irradiance_rel;
  const geometry::PredictedEdges p = geometry::predict_edges(setup, light_index, centre_row(rows));
  double e_max = 0.0;
  for (double x : e) e_max = std::max(e_max, x);
  std::vector<std::size_t> cols;
  for (std::size_t k = 0; k < rg.size() && k < profile.size(); ++k) {
    const int c = rg.column[k];
    bool near_edge = false;
    for (const auto& s : p.silhouettes) near_edge |= std::abs(c - s.column_px) < 20.0;
    if (rg.hit[k] && e[k] > 0.1 * e_max && !near_edge && std::isfinite(profile[static_cast<std::size_t>(c)]))
      cols.push_back(k);
  }
  if (cols.size() < 10 || !(e_max > 0.0)) return kNotMeasured;
  double ve = 0.0, ee = 0.0;
  for (std::size_t k : cols) {
    ve += profile[static_cast<std::size_t>(rg.column[k])] * e[k];
    ee += e[k] * e[k];
  }
  const double s = ve / ee;
  if (!(s > 0.0)) return std::numeric_limits<double>::infinity();
  double ss = 0.0;
  for (std::size_t k : cols) {
    const double d = profile[static_cast<std::size_t>(rg.column[k])] - s * e[k];
    ss += d * d;
  }
  return std::sqrt(ss / static_cast<double>(cols.size())) / (s * e_max);
}

void check_strips_not_swapped(const Manifest& m, const std::vector<LightStripRows>& rows) {
  if (m.reference.kind != ReferenceKind::kWhiteOnCylinder) return;
  for (const LightStripRows& r : rows) {
    const int li = light_index_of(m.setup, r.light_id);
    const double ref = diffuse_profile_misfit(m.setup, li, m.reference_rows, r.reference);
    const double sam = diffuse_profile_misfit(m.setup, li, m.sample_rows, r.sample);
    if (ref > 0.2 && sam < 0.05) {
      const auto range = [](const RowBand& b) {
        return std::to_string(b.begin) + ":" + std::to_string(b.end);
      };
      throw InputError(m.path.string(), 0, "regions.reference_rows",
                       "the strips look swapped: under light '" + r.light_id + "' the reference rows " +
                           range(m.reference_rows) +
                           " do not have a diffuse white's profile across the columns (misfit " +
                           format_number(ref) + " of its peak) while the sample rows " +
                           range(m.sample_rows) + " do (misfit " + format_number(sam) +
                           "); exchange regions.sample_rows and regions.reference_rows");
    }
  }
}

std::string format_geometry_check(const GeometryCheck& g) {
  std::ostringstream s;
  s << "geometry check at row " << deg(g.row_px) << " (tolerance " << deg(g.tolerance_deg) << "° of θ_S and "
    << deg(g.min_error_px) << " px):\n";
  for (const EdgeCheck& e : g.edges) {
    s << "  light " << e.light_id << "  " << e.edge << ": predicted column " << deg(e.predicted_column_px);
    if (e.measured)
      s << ", measured " << deg(e.measured_column_px) << ", off by " << deg(e.error_px)
        << " px = " << deg(e.error_deg) << "°\n";
    else
      s << ", not measured (" << e.note << ")\n";
  }
  if (g.measured == 0)
    s << "no edge could be measured: the check was not made\n";
  else
    s << (g.passed ? "passed" : "FAILED") << ": largest disagreement " << deg(g.max_abs_error_deg)
      << "° over " << g.measured << " edges\n";
  for (const std::string& x : g.suspects) s << "  likely wrong: " << x << "\n";
  return s.str();
}

nlohmann::json geometry_check_json(const GeometryCheck& g) {
  nlohmann::json edges = nlohmann::json::array();
  for (const EdgeCheck& e : g.edges) {
    nlohmann::json j{{"light_id", e.light_id},
                     {"edge", e.edge},
                     {"predicted_column_px", e.predicted_column_px},
                     {"measured", e.measured}};
    if (e.measured) {
      j["measured_column_px"] = e.measured_column_px;
      j["error_px"] = e.error_px;
      j["error_deg"] = e.error_deg;
    } else {
      j["note"] = e.note;
    }
    edges.push_back(j);
  }
  return {{"tolerance_deg", g.tolerance_deg},
          {"row_px", g.row_px},
          {"edges", edges},
          {"measured", g.measured},
          {"max_abs_error_deg", g.max_abs_error_deg},
          {"passed", g.passed},
          {"suspects", g.suspects}};
}

}  // namespace photogonio::measure
