#include "photogonio/measure/merl_samples.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "photogonio/core/error.h"
#include "photogonio/core/units.h"

namespace photogonio::measure {

SampleTable merl_sample_table(const brdf::MerlTable& table, const MerlSampling& s,
                              const std::string& source) {
  using brdf::MerlTable;
  for (const auto& [step, name] : {std::pair{s.theta_h_step, "theta_h"}, std::pair{s.theta_d_step, "theta_d"},
                                   std::pair{s.phi_d_step, "phi_d"}})
    if (step < 1) throw InputError("--merl-step", 0, name, "every step must be at least 1");
  if (!(s.max_theta_deg > 0.0 && s.max_theta_deg <= 90.0))
    throw InputError("--merl-max-theta", 0, "", "the grazing limit must be in (0, 90] degrees");
  if (!(s.relative_u > 0.0 && std::isfinite(s.relative_u)))
    throw InputError("--merl-u", 0, "", "the relative uncertainty must be a finite number > 0");
  SampleTable t;
  t.channels = {"r", "g", "b"};
  t.quantity = "radiance_factor";
  t.metadata = {{"source", source},
                {"merl_sampling",
                 {{"step", {s.theta_h_step, s.theta_d_step, s.phi_d_step}},
                  {"max_theta_deg", s.max_theta_deg},
                  {"relative_u", s.relative_u}}}};
  const double cos_max = std::cos(deg_to_rad(s.max_theta_deg));
  for (int ih = 0; ih < MerlTable::kThetaH; ih += s.theta_h_step)
    for (int id = 0; id < MerlTable::kThetaD; id += s.theta_d_step)
      for (int ip = 0; ip < MerlTable::kPhiD; ip += s.phi_d_step) {
        const double u = static_cast<double>(ih) / MerlTable::kThetaH;
        const brdf::HalfDiffAngles a{u * u * 0.5 * kPi, 0.0,
                                     static_cast<double>(id) / MerlTable::kThetaD * 0.5 * kPi,
                                     static_cast<double>(ip) / MerlTable::kPhiD * kPi};
        Eigen::Vector3d l, v;
        brdf::from_half_diff(a, l, v);
        if (!(l.z() > cos_max && v.z() > cos_max)) continue;
        Sample smp;
        bool data = true;
        for (int c = 0; c < 3; ++c) {
          const double raw = table.raw(c, ih, id, ip);
          if (!(raw >= 0.0)) data = false;
          const double beta = kPi * raw * MerlTable::kScale[c];  // β = π f_r
          smp.beta.push_back(beta);
          smp.u_beta.push_back(std::max(s.relative_u * beta, 1e-12));
        }
        if (!data) continue;
        smp.light_id = "merl";
        smp.column = ip + MerlTable::kPhiD * (id + MerlTable::kThetaD * ih);
        smp.theta_l_deg = rad_to_deg(std::atan2(l.x(), l.z()));
        smp.theta_s_deg = rad_to_deg(a.theta_h);
        smp.lx = l.x();
        smp.ly = l.y();
        smp.lz = l.z();
        smp.vx = v.x();
        smp.vy = v.y();
        smp.vz = v.z();
        smp.theta_i_deg = rad_to_deg(std::acos(std::clamp(l.z(), -1.0, 1.0)));
        smp.theta_r_deg = rad_to_deg(std::acos(std::clamp(v.z(), -1.0, 1.0)));
        smp.phi_i_deg = rad_to_deg(std::atan2(l.y(), l.x()));
        smp.phi_r_deg = rad_to_deg(std::atan2(v.y(), v.x()));
        smp.inplane_i_deg = rad_to_deg(std::atan2(l.x(), l.z()));
        smp.inplane_r_deg = rad_to_deg(std::atan2(v.x(), v.z()));
        smp.flags = 0;
        t.append(smp);
      }
  if (t.size() == 0) throw InputError(source, 0, "", "no MERL bin with data is left by this sampling");
  return t;
}

}  // namespace photogonio::measure
