#include "photogonio/gonio/comparison.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "photogonio/colour/difference.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/units.h"

namespace photogonio::gonio {

namespace {

using Eigen::Index;

Statistics statistics(std::vector<double> v) {
  Statistics s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0.0, sq = 0.0;
  for (double x : v) {
    sum += x;
    sq += x * x;
    s.max = std::max(s.max, x);
  }
  s.mean = sum / static_cast<double>(v.size());
  s.rms = std::sqrt(sq / static_cast<double>(v.size()));
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return s;
}

nlohmann::json stats_json(const Statistics& s) {
  return {{"mean", s.mean}, {"median", s.median}, {"max", s.max}, {"rms", s.rms}, {"n", s.n}};
}

// Interpolator over values and uncertainties side by side (columns 0..N−1 values, N..2N−1 u).
GridInterpolator make_interpolator(const ChannelReference& ref, const InterpolationOptions& options) {
  Eigen::ArrayXXd both(ref.value.rows(), 2 * ref.value.cols());
  const Eigen::ArrayXXd u =
      ref.u_value.size() ? ref.u_value : Eigen::ArrayXXd::Zero(ref.value.rows(), ref.value.cols());
  both << ref.value, u;
  return GridInterpolator(ref.theta_i_deg, ref.theta_r_deg, both, options, "reference");
}

LightSummary summarise(const std::string& id, double theta_l,
                       const std::vector<const SampleComparison*>& rows, std::size_t channels,
                       const CompareOptions& options) {
  LightSummary s;
  s.light_id = id;
  s.theta_l_deg = theta_l;
  s.delta_err_p.assign(channels, 0.0);
  s.mean_relative.assign(channels, 0.0);
  s.rms_z.assign(channels, 0.0);
  s.fraction_within.assign(channels, 0.0);
  std::vector<std::size_t> n_rel(channels, 0);
  std::vector<double> abs_dy, dy, duv, de00;
  for (const auto* r : rows) {
    ++s.samples;
    if (!r->covered) ++s.outside_reference;
    if (r->flags & ~static_cast<std::uint32_t>(measure::kFlagOutsideReference)) ++s.flagged;
    if (!r->used) continue;
    ++s.compared;
    for (std::size_t c = 0; c < channels; ++c) {
      const auto ci = static_cast<Index>(c);
      const double u = std::sqrt(r->u_ours(ci) * r->u_ours(ci) + r->u_angle(ci) * r->u_angle(ci) +
                                 r->u_ref(ci) * r->u_ref(ci));
      const double diff = r->ours(ci) - r->ref(ci);
      if (r->ref(ci) > 0.0) {
        // [Sole2019, Eq 3.5]: ΔErr_p = 100/P Σ |x_m − x_e| / x_m (m: the reference).
        s.delta_err_p[c] += 100.0 * std::abs(diff) / r->ref(ci);
        s.mean_relative[c] += diff / r->ref(ci);
        ++n_rel[c];
      }
      const double z = u > 0.0 ? diff / u : (diff == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
      s.rms_z[c] += z * z;
      if (std::abs(z) <= options.coverage_factor) s.fraction_within[c] += 1.0;
    }
    if (r->has_xyz) {
      s.has_xyz = true;
      if (std::isfinite(r->rel_delta_y)) {
        abs_dy.push_back(100.0 * std::abs(r->rel_delta_y));
        dy.push_back(100.0 * r->rel_delta_y);
      }
      duv.push_back(r->delta_uv);
      if (r->has_de00) {
        s.has_de00 = true;
        de00.push_back(r->delta_e00);
      }
    }
  }
  for (std::size_t c = 0; c < channels; ++c) {
    if (n_rel[c]) {
      s.delta_err_p[c] /= static_cast<double>(n_rel[c]);
      s.mean_relative[c] /= static_cast<double>(n_rel[c]);
    }
    if (s.compared) {
      s.rms_z[c] = std::sqrt(s.rms_z[c] / static_cast<double>(s.compared));
      s.fraction_within[c] /= static_cast<double>(s.compared);
    }
  }
  s.abs_rel_delta_y_percent = statistics(abs_dy);
  s.mean_rel_delta_y_percent = statistics(dy).mean;
  s.delta_uv = statistics(duv);
  s.delta_e00 = statistics(de00);
  return s;
}

nlohmann::json light_json(const LightSummary& s, const std::vector<std::string>& channels) {
  nlohmann::json j{{"light_id", s.light_id},
                   {"theta_l_deg", s.theta_l_deg},
                   {"samples", s.samples},
                   {"compared", s.compared},
                   {"outside_reference", s.outside_reference},
                   {"flagged", s.flagged}};
  nlohmann::json ch = nlohmann::json::object();
  for (std::size_t c = 0; c < channels.size(); ++c)
    ch[channels[c]] = {{"delta_err_p_percent", s.delta_err_p[c]},
                       {"mean_relative", s.mean_relative[c]},
                       {"rms_z", s.rms_z[c]},
                       {"fraction_within", s.fraction_within[c]}};
  j["channels"] = ch;
  if (s.has_xyz) {
    j["abs_rel_delta_y_percent"] = stats_json(s.abs_rel_delta_y_percent);
    j["mean_rel_delta_y_percent"] = s.mean_rel_delta_y_percent;
    j["delta_uv"] = stats_json(s.delta_uv);
  }
  if (s.has_de00) j["delta_e00"] = stats_json(s.delta_e00);
  return j;
}

}  // namespace

std::optional<OursToXyz> xyz_channels_to_xyz(const std::vector<std::string>& channels) {
  if (channels != std::vector<std::string>{"X", "Y", "Z"}) return std::nullopt;
  return OursToXyz{Eigen::MatrixXd::Identity(3, 3), "the channels are X, Y, Z"};
}

OursToXyz matrix_to_xyz(const colour::ColourMatrix& m, const std::vector<std::string>& channels,
                        const colour::Camera* camera, const colour::Spectrum* light_spd) {
  Eigen::MatrixXd out(3, static_cast<Index>(channels.size()));
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const auto it = std::find(m.channels.begin(), m.channels.end(), channels[c]);
    if (it == m.channels.end())
      throw InputError("matrix", 0, "channels", "M̂ has no channel '" + channels[c] + "' of the samples");
    out.col(static_cast<Index>(c)) = m.to_xyz.col(it - m.channels.begin());
  }
  if (static_cast<std::size_t>(m.channels.size()) != channels.size())
    throw InputError("matrix", 0, "channels", "M̂ and the samples have different channel counts");
  std::string how = "M̂ (" + m.method + ")";
  if (camera && light_spd) {
    // β_k is relative to the white's signal s_k = Σ Q_k I Δλ: the camera signal is β_k s_k.
    const std::vector<double> grid = camera->sensitivity.front().wavelength_nm;
    const Eigen::MatrixXd raw = colour::camera_weights(*camera, *light_spd, grid, 1.0, false);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const std::size_t k = camera->channel_index(channels[c]);
      out.col(static_cast<Index>(c)) *= raw.row(static_cast<Index>(k)).sum();
    }
    how += " on camera signals β_k·Σ Q_k I Δλ";
  }
  const double white_y = out.row(1).sum();
  if (!(std::abs(white_y) > 0.0)) throw InputError("matrix", 0, "to_xyz", "M̂ maps the white to Y = 0");
  out /= white_y;
  how += ", scaled so the perfect diffuser has Y = 1";
  return {out, how};
}

Comparison compare(const measure::SampleTable& samples, const ChannelReference& reference,
                   const CompareOptions& options, const ChannelReference* reference_xyz,
                   const OursToXyz* to_xyz, const colour::XYZ* white) {
  Comparison out;
  out.channels = samples.channels;
  out.options = options;
  // extract's u_β already holds slope × u(angle) when its manifest stated the geometry's
  // uncertainty: adding the angle term again would count it twice.
  out.angle_term_in_u_beta =
      samples.metadata.is_object() && samples.metadata.value("u_beta_includes_geometry", false);
  const std::size_t nc = samples.channel_count();
  // The reference's columns in the samples' channel order.
  ChannelReference ref = reference;
  {
    Eigen::ArrayXXd v(reference.value.rows(), static_cast<Index>(nc)), u(v.rows(), v.cols());
    for (std::size_t c = 0; c < nc; ++c) {
      const auto it = std::find(reference.channels.begin(), reference.channels.end(), samples.channels[c]);
      if (it == reference.channels.end()) {
        std::string have;
        for (const auto& ch : reference.channels) have += (have.empty() ? "" : ",") + ch;
        throw InputError("reference", 0, "channels",
                         "the reference has no channel '" + samples.channels[c] + "' (it has " + have +
                             "): give --sensitivities and --spd to convert a spectral reference");
      }
      const Index k = it - reference.channels.begin();
      v.col(static_cast<Index>(c)) = reference.value.col(k);
      if (reference.u_value.size())
        u.col(static_cast<Index>(c)) = reference.u_value.col(k);
      else
        u.col(static_cast<Index>(c)).setZero();
    }
    ref.channels = samples.channels;
    ref.value = v;
    ref.u_value = u;
  }
  const GridInterpolator interp = make_interpolator(ref, options.interpolation);
  std::optional<GridInterpolator> interp_xyz;
  if (reference_xyz && to_xyz) interp_xyz.emplace(make_interpolator(*reference_xyz, options.interpolation));

  const double pi_or_one = samples.quantity == "brdf" ? kPi : 1.0;
  std::vector<double> buf(2 * nc), di(2 * nc), dr(2 * nc), xbuf(6), xdi(6), xdr(6);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    SampleComparison s;
    s.sample = i;
    s.flags = samples.flags[i];
    s.ours.resize(static_cast<Index>(nc));
    s.u_ours.resize(static_cast<Index>(nc));
    s.u_angle = Eigen::ArrayXd::Zero(static_cast<Index>(nc));
    s.ref = Eigen::ArrayXd::Constant(static_cast<Index>(nc), std::numeric_limits<double>::quiet_NaN());
    s.u_ref = Eigen::ArrayXd::Zero(static_cast<Index>(nc));
    for (std::size_t c = 0; c < nc; ++c) {
      s.ours(static_cast<Index>(c)) = samples.beta(static_cast<Index>(i), static_cast<Index>(c)) * pi_or_one;
      s.u_ours(static_cast<Index>(c)) =
          samples.u_beta(static_cast<Index>(i), static_cast<Index>(c)) * pi_or_one;
    }
    const double ti = samples.inplane_i_deg[i], tr = samples.inplane_r_deg[i];
    const double ui = samples.u_inplane_i_deg.empty() ? 0.0 : samples.u_inplane_i_deg[i];
    const double ur = samples.u_inplane_r_deg.empty() ? 0.0 : samples.u_inplane_r_deg[i];
    const auto res = interp.eval(ti, tr, buf.data());
    s.covered = res.covered;
    s.mirrored = res.mirrored;
    if (!s.covered) {
      s.flags |= measure::kFlagOutsideReference;
    } else {
      const bool angles_uncertain =
          options.angle_uncertainty && !out.angle_term_in_u_beta && (ui > 0.0 || ur > 0.0);
      if (angles_uncertain) interp.gradient(ti, tr, di.data(), dr.data());
      for (std::size_t c = 0; c < nc; ++c) {
        const auto ci = static_cast<Index>(c);
        s.ref(ci) = buf[c];
        const double rel = options.reference_relative_uncertainty * buf[c];
        s.u_ref(ci) = std::sqrt(buf[nc + c] * buf[nc + c] + rel * rel);
        if (angles_uncertain) s.u_angle(ci) = std::hypot(di[c] * ui, dr[c] * ur);
      }
      if (interp_xyz && interp_xyz->eval(ti, tr, xbuf.data()).covered) {
        s.has_xyz = true;
        s.ref_xyz = {xbuf[0], xbuf[1], xbuf[2]};
        const Eigen::Vector3d ours = to_xyz->matrix * s.ours.matrix();
        s.ours_xyz = {ours(0), ours(1), ours(2)};
        double u2 = 0.0;
        for (std::size_t c = 0; c < nc; ++c)
          u2 += std::pow(to_xyz->matrix(1, static_cast<Index>(c)) * s.u_ours(static_cast<Index>(c)), 2);
        if (angles_uncertain && interp_xyz->gradient(ti, tr, xdi.data(), xdr.data()))
          u2 += std::pow(xdi[1] * ui, 2) + std::pow(xdr[1] * ur, 2);
        s.u_ours_y = std::sqrt(u2);
        s.rel_delta_y = colour::relative_delta_y(s.ref_xyz.Y, s.ours_xyz.Y);  // [PaperIII, Eq 15]
        s.ours_uv = colour::xyz_to_uv(s.ours_xyz);                            // [PaperVI, Eq 12]
        s.ref_uv = colour::xyz_to_uv(s.ref_xyz);
        s.delta_uv = colour::delta_uv(s.ref_uv, s.ours_uv);  // [PaperVI, Eq 13]
        if (white) {
          s.has_de00 = true;
          s.delta_e00 = colour::delta_e_2000(colour::xyz_to_lab(s.ref_xyz, *white),
                                             colour::xyz_to_lab(s.ours_xyz, *white));
        }
      }
    }
    const std::uint32_t other = s.flags & ~static_cast<std::uint32_t>(measure::kFlagOutsideReference);
    s.used = s.covered && (options.include_flagged || other == 0);
    out.samples.push_back(std::move(s));
  }

  std::map<std::string, std::vector<const SampleComparison*>> by_light;
  std::map<std::string, double> theta_l;
  std::vector<const SampleComparison*> all;
  for (const auto& s : out.samples) {
    by_light[samples.light_id[s.sample]].push_back(&s);
    theta_l[samples.light_id[s.sample]] = samples.theta_l_deg[s.sample];
    all.push_back(&s);
  }
  for (const auto& id : samples.light_ids())
    out.lights.push_back(summarise(id, theta_l[id], by_light[id], nc, options));
  out.overall = summarise("all", std::numeric_limits<double>::quiet_NaN(), all, nc, options);
  return out;
}

measure::SampleTable flag_outside_reference(const measure::SampleTable& samples,
                                            const Comparison& comparison) {
  measure::SampleTable t = samples;
  for (const auto& s : comparison.samples)
    if (!s.covered) t.add_flags(s.sample, measure::kFlagOutsideReference);
  return t;
}

std::string per_sample_csv(const measure::SampleTable& samples, const Comparison& c) {
  const bool xyz = std::any_of(c.samples.begin(), c.samples.end(), [](const auto& s) { return s.has_xyz; });
  const bool de00 = std::any_of(c.samples.begin(), c.samples.end(), [](const auto& s) { return s.has_de00; });
  std::vector<std::string> h{"light_id",      "theta_l_deg", "column",   "inplane_i_deg",
                             "inplane_r_deg", "covered",     "mirrored", "used"};
  for (const auto& ch : c.channels)
    for (const char* p : {"ours_", "u_ours_", "u_angle_", "ref_", "u_ref_", "rel_", "z_"})
      h.push_back(p + ch);
  if (xyz)
    for (const char* n : {"Y_ours", "u_Y_ours", "Y_ref", "rel_delta_y", "u_prime_ours", "v_prime_ours",
                          "u_prime_ref", "v_prime_ref", "delta_uv"})
      h.push_back(n);
  if (de00) h.push_back("delta_e00");
  h.push_back("flags");
  CsvWriter w(h);
  w.comment("photogonio compare: per-sample comparison with the reference instrument (radiance factor beta)");
  w.comment(
      "rel_<c> = ours/ref - 1; z_<c> = (ours - ref) / sqrt(u_ours^2 + u_angle^2 + u_ref^2); "
      "rel_delta_y: [PaperIII, Eq 15]; delta_uv: [PaperVI, Eq 13]");
  auto num = [](double v) { return std::isfinite(v) ? format_number(v) : std::string("nan"); };
  for (const auto& s : c.samples) {
    const std::size_t i = s.sample;
    std::vector<std::string> row{samples.light_id[i],
                                 num(samples.theta_l_deg[i]),
                                 std::to_string(samples.column[i]),
                                 num(samples.inplane_i_deg[i]),
                                 num(samples.inplane_r_deg[i]),
                                 s.covered ? "1" : "0",
                                 s.mirrored ? "1" : "0",
                                 s.used ? "1" : "0"};
    for (std::size_t ch = 0; ch < c.channels.size(); ++ch) {
      const auto k = static_cast<Index>(ch);
      const double u =
          std::sqrt(s.u_ours(k) * s.u_ours(k) + s.u_angle(k) * s.u_angle(k) + s.u_ref(k) * s.u_ref(k));
      const double rel = s.covered && s.ref(k) != 0.0 ? s.ours(k) / s.ref(k) - 1.0 : std::nan("");
      const double z = s.covered && u > 0.0 ? (s.ours(k) - s.ref(k)) / u : std::nan("");
      for (double v : {s.ours(k), s.u_ours(k), s.u_angle(k), s.ref(k), s.u_ref(k), rel, z})
        row.push_back(num(v));
    }
    if (xyz) {
      const double nan = std::nan("");
      for (double v : s.has_xyz ? std::vector<double>{s.ours_xyz.Y, s.u_ours_y, s.ref_xyz.Y, s.rel_delta_y,
                                                      s.ours_uv.u_prime, s.ours_uv.v_prime, s.ref_uv.u_prime,
                                                      s.ref_uv.v_prime, s.delta_uv}
                                : std::vector<double>(9, nan))
        row.push_back(num(v));
    }
    if (de00) row.push_back(s.has_de00 ? num(s.delta_e00) : "nan");
    row.push_back(measure::flags_to_string(s.flags));
    w.row(row);
  }
  return w.str();
}

std::string per_light_csv(const Comparison& c) {
  const bool xyz = c.overall.has_xyz, de00 = c.overall.has_de00;
  std::vector<std::string> h{"light_id", "theta_l_deg",       "samples",
                             "compared", "outside_reference", "flagged"};
  for (const auto& ch : c.channels)
    for (const char* p : {"delta_err_p_", "mean_rel_", "rms_z_", "within_"}) h.push_back(p + ch);
  if (xyz)
    for (const char* n :
         {"mean_abs_rel_dy_pct", "max_abs_rel_dy_pct", "mean_rel_dy_pct", "mean_delta_uv", "max_delta_uv"})
      h.push_back(n);
  if (de00)
    for (const char* n : {"mean_delta_e00", "median_delta_e00", "max_delta_e00"}) h.push_back(n);
  CsvWriter w(h);
  w.comment(
      "photogonio compare: per-light summary; delta_err_p in percent [Sole2019, Eq 3.5]; within_<c>: "
      "fraction "
      "with |z| <= " +
      format_number(c.options.coverage_factor));
  auto num = [](double v) { return std::isfinite(v) ? format_number(v) : std::string("nan"); };
  std::vector<const LightSummary*> rows;
  for (const auto& l : c.lights) rows.push_back(&l);
  rows.push_back(&c.overall);
  for (const auto* l : rows) {
    std::vector<std::string> row{l->light_id,
                                 num(l->theta_l_deg),
                                 std::to_string(l->samples),
                                 std::to_string(l->compared),
                                 std::to_string(l->outside_reference),
                                 std::to_string(l->flagged)};
    for (std::size_t ch = 0; ch < c.channels.size(); ++ch)
      for (double v : {l->delta_err_p[ch], l->mean_relative[ch], l->rms_z[ch], l->fraction_within[ch]})
        row.push_back(num(v));
    if (xyz)
      for (double v : {l->abs_rel_delta_y_percent.mean, l->abs_rel_delta_y_percent.max,
                       l->mean_rel_delta_y_percent, l->delta_uv.mean, l->delta_uv.max})
        row.push_back(num(v));
    if (de00)
      for (double v : {l->delta_e00.mean, l->delta_e00.median, l->delta_e00.max}) row.push_back(num(v));
    w.row(row);
  }
  return w.str();
}

nlohmann::json summary_json(const Comparison& c) {
  nlohmann::json lights = nlohmann::json::array();
  for (const auto& l : c.lights) lights.push_back(light_json(l, c.channels));
  return {{"channels", c.channels},
          {"options",
           {{"interpolation", cubic_method_name(c.options.interpolation.method)},
            {"coordinate", coordinate_name(c.options.interpolation.coordinate)},
            {"mirror_symmetry", c.options.interpolation.mirror_symmetry},
            {"reference_relative_uncertainty", c.options.reference_relative_uncertainty},
            {"angle_uncertainty", c.options.angle_uncertainty},
            {"angle_term", !c.options.angle_uncertainty ? "off"
                           : c.angle_term_in_u_beta     ? "not added: the samples' u_beta already includes it"
                                                        : "added"},
            {"include_flagged", c.options.include_flagged},
            {"coverage_factor", c.options.coverage_factor}}},
          {"lights", lights},
          {"overall", light_json(c.overall, c.channels)}};
}

}  // namespace photogonio::gonio
