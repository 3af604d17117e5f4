#include "photogonio/fit/parameterization.h"

#include <algorithm>
#include <cmath>

#include "photogonio/brdf/registry.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"

namespace photogonio::fit {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// Flat indices of spec `name` in the model; InputError when unknown.
std::vector<std::size_t> flat_indices(const brdf::Model& m, const std::string& name,
                                      const std::string& option) {
  const auto& specs = m.param_specs();
  for (std::size_t s = 0; s < specs.size(); ++s)
    if (specs[s].name == name) {
      const std::size_t n = specs[s].per_channel ? m.channel_count() : 1;
      std::vector<std::size_t> out;
      for (std::size_t c = 0; c < n; ++c) out.push_back(m.param_offset(s) + c);
      return out;
    }
  std::string list;
  for (const auto& s : specs) list += (list.empty() ? "" : ", ") + s.name;
  throw InputError(option + ": model '" + m.name() + "' has no parameter '" + name + "' (it has: " + list +
                   ")");
}

}  // namespace

ParamConstraints parse_constraints(const std::vector<std::string>& fix, const std::vector<std::string>& tie) {
  ParamConstraints c;
  for (const auto& item : fix) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      c.fixed.emplace_back(trim(item), std::nullopt);
      continue;
    }
    const std::string name = trim(item.substr(0, eq)), value = trim(item.substr(eq + 1));
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError("--fix " + item + ": '" + value + "' is not a number");
    c.fixed.emplace_back(name, v);
  }
  for (const auto& item : tie) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--tie " + item + ": expected SOURCE=FOLLOWER, e.g. cx=cy");
    c.tied.emplace_back(trim(item.substr(0, eq)), trim(item.substr(eq + 1)));
  }
  return c;
}

nlohmann::json constraints_json(const ParamConstraints& c) {
  nlohmann::json j{{"fixed", nlohmann::json::object()}, {"tied", nlohmann::json::object()}};
  for (const auto& [name, v] : c.fixed) j["fixed"][name] = v ? nlohmann::json(*v) : nlohmann::json("start");
  for (const auto& [src, fol] : c.tied) j["tied"][fol] = src;
  return j;
}

ParamConstraints in_plane_constraints(const std::string& model_name) {
  ParamConstraints c;
  if (const auto* info = brdf::find_model_info(model_name)) c.tied = info->in_plane_ties;
  return c;
}

std::string status_name(ParamStatus s) { return std::string(enum_name(s)); }

Parameterization::Parameterization(const brdf::Model& model, const ParamConstraints& constraints)
    : model_(&model) {
  const std::size_t n = model.param_count();
  status_.assign(n, ParamStatus::free);
  source_.assign(n, 0);
  fixed_value_.assign(n, 0.0);
  log_.assign(n, false);
  origin_.assign(n, 0.0);
  label_.resize(n);
  spec_of_.resize(n);
  channel_of_.assign(n, -1);
  const auto& specs = model.param_specs();
  const auto params = model.params();
  for (std::size_t s = 0; s < specs.size(); ++s) {
    const std::size_t count = specs[s].per_channel ? model.channel_count() : 1;
    for (std::size_t c = 0; c < count; ++c) {
      const std::size_t k = model.param_offset(s) + c;
      spec_of_[k] = s;
      label_[k] = specs[s].per_channel ? specs[s].name + "[" + model.channels()[c] + "]" : specs[s].name;
      channel_of_[k] = specs[s].per_channel ? static_cast<int>(c) : -1;
      const bool offset = specs[s].scale == brdf::ParamScale::log_offset;
      origin_[k] = offset ? specs[s].lower : 0.0;
      log_[k] = (specs[s].scale == brdf::ParamScale::log && specs[s].upper > 0.0) ||
                (offset && specs[s].upper > specs[s].lower);
    }
  }
  for (const auto& [name, value] : constraints.fixed)
    for (std::size_t k : flat_indices(model, name, "--fix")) {
      status_[k] = ParamStatus::fixed;
      fixed_value_[k] = value ? *value : params[k];
      const auto& spec = specs[spec_of_[k]];
      if (value && !(*value >= spec.lower && *value <= spec.upper))
        throw InputError("--fix " + name + "=" + format_number(*value) + ": outside the bounds of " +
                         label_[k] + " in model '" + model.name() + "' [" + format_number(spec.lower) + ", " +
                         format_number(spec.upper) + "]");
    }
  for (const auto& [src, fol] : constraints.tied) {
    const auto s = flat_indices(model, src, "--tie");
    const auto f = flat_indices(model, fol, "--tie");
    if (s.size() != f.size() && s.size() != 1)
      throw InputError("--tie " + src + "=" + fol + ": '" + src + "' is shared and '" + fol +
                       "' per channel the other way round; tie parameters of the same layout");
    for (std::size_t i = 0; i < f.size(); ++i) {
      const std::size_t source = s.size() == 1 ? s[0] : s[i];
      if (source == f[i]) throw InputError("--tie " + src + "=" + fol + ": a parameter cannot follow itself");
      if (status_[source] != ParamStatus::free)
        throw InputError("--tie " + src + "=" + fol + ": '" + src + "' is itself fixed or tied");
      status_[f[i]] = ParamStatus::tied;
      source_[f[i]] = source;
    }
  }
  slot_.assign(n, -1);
  for (std::size_t k = 0; k < n; ++k)
    if (status_[k] == ParamStatus::free) {
      slot_[k] = static_cast<long>(free_index_.size());
      free_index_.push_back(k);
      const auto& spec = specs[spec_of_[k]];
      double lo = spec.lower, hi = spec.upper;
      if (log_[k]) {
        // A log-scale search needs a positive lower bound: 1e-9 of the upper one when the spec
        // starts at the origin.
        lo -= origin_[k];
        hi -= origin_[k];
        lo = std::log(lo > 0.0 ? lo : hi * 1e-9);
        hi = std::log(hi);
      }
      lower_.push_back(lo);
      upper_.push_back(hi);
    }
}

double Parameterization::spec_lower(std::size_t flat) const {
  return model_->param_specs()[spec_of_[flat]].lower;
}
double Parameterization::spec_upper(std::size_t flat) const {
  return model_->param_specs()[spec_of_[flat]].upper;
}

std::vector<double> Parameterization::start() const {
  std::vector<double> flat(model_->params().begin(), model_->params().end());
  auto x = to_internal(flat);
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k])) x[k] = lower_[k];
    x[k] = std::clamp(x[k], lower_[k], upper_[k]);
  }
  return x;
}

void Parameterization::to_flat(const double* x, std::vector<double>& flat) const {
  flat.resize(status_.size());
  for (std::size_t k = 0; k < status_.size(); ++k) {
    if (status_[k] == ParamStatus::fixed) {
      flat[k] = fixed_value_[k];
    } else if (status_[k] == ParamStatus::free) {
      const double v = x[slot_[k]];
      flat[k] = log_[k] ? origin_[k] + std::exp(v) : v;
    }
  }
  for (std::size_t k = 0; k < status_.size(); ++k)
    if (status_[k] == ParamStatus::tied) flat[k] = flat[source_[k]];
}

std::vector<double> Parameterization::to_flat(const std::vector<double>& x) const {
  std::vector<double> flat;
  to_flat(x.data(), flat);
  return flat;
}

std::vector<double> Parameterization::to_internal(const std::vector<double>& flat) const {
  std::vector<double> x(free_index_.size());
  for (std::size_t i = 0; i < free_index_.size(); ++i) {
    const double v = flat[free_index_[i]];
    x[i] = log_[free_index_[i]] ? std::log(v - origin_[free_index_[i]]) : v;
  }
  return x;
}

}  // namespace photogonio::fit
