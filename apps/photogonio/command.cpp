#include "command.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include <CLI/CLI.hpp>

namespace photogonio::cli {

Option& Option::required() {
  option_->required();
  return *this;
}
Option& Option::capture_default_str() {
  option_->capture_default_str();
  return *this;
}
Option& Option::delimiter(char separator) {
  option_->delimiter(separator);
  return *this;
}
Option& Option::expected(int min, int max) {
  option_->expected(min, max);
  return *this;
}
namespace {
std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
CLI::Validator range_check(double min, double max) {
  const std::string want = max == std::numeric_limits<double>::max()
                               ? "at least " + number_text(min)
                               : "in [" + number_text(min) + ", " + number_text(max) + "]";
  return CLI::Validator(
      [min, max, want](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "";  // not a number: CLI11's own message
        return v >= min && v <= max ? "" : "'" + text + "' must be " + want;
      },
      want, "range");
}
}  // namespace

Option& Option::at_least(double min) {
  option_->check(range_check(min, std::numeric_limits<double>::max()));
  return *this;
}
Option& Option::positive() {
  option_->check(CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "";
        return v > 0.0 ? "" : "'" + text + "' must be positive";
      },
      "positive", "positive"));
  return *this;
}
Option& Option::in_range(double min, double max) {
  option_->check(range_check(min, max));
  return *this;
}
Option& Option::excludes(const Option& other) {
  option_->excludes(other.option_);
  return *this;
}

namespace {
// "nan", "inf" and what overflows a double are refused before CLI11 converts the value.
const CLI::Validator kFinite(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0') return "";  // not a number: CLI11's own message
      return std::isfinite(v) ? "" : "'" + text + "' is not a finite number";
    },
    "FINITE", "finite");
}  // namespace

std::size_t Option::count() const { return option_->count(); }
std::string Option::name() const { return option_->get_name(); }

Option Command::add_option(const std::string& name, std::string& value, const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Command::add_option(const std::string& name, double& value, const std::string& description) {
  return Option(app_->add_option(name, value, description)->check(kFinite));
}
Option Command::add_option(const std::string& name, int& value, const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Command::add_option(const std::string& name, unsigned long long& value,
                           const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Command::add_option(const std::string& name, std::size_t& value, const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Command::add_option(const std::string& name, std::vector<std::string>& value,
                           const std::string& description) {
  return Option(app_->add_option(name, value, description));
}
Option Command::add_option(const std::string& name, std::vector<double>& value,
                           const std::string& description) {
  return Option(app_->add_option(name, value, description)->check(kFinite));
}
Option Command::add_flag(const std::string& name, bool& value, const std::string& description) {
  return Option(app_->add_flag(name, value, description));
}
void Command::callback(std::function<void()> run) { app_->callback(std::move(run)); }

Command Command::add_subcommand(const std::string& name, const std::string& description) {
  return Command(*app_->add_subcommand(name, description));
}
void Command::description(const std::string& text) { app_->description(text); }
void Command::require_subcommand() { app_->require_subcommand(1); }

void Registry::add(CommandSpec spec) {
  const std::string path = spec.path;
  commands_[path] = std::move(spec);
}

void add_out_option(Command& cmd, CommonOptions& o, const std::string& what, bool required) {
  auto opt = cmd.add_option("--out,-o", o.out, what);
  if (required) opt.required();
}
void add_force_option(Command& cmd, CommonOptions& o) {
  cmd.add_flag("--force", o.force, "replace an existing output (inputs are never replaced)");
}
void add_quiet_option(Command& cmd, CommonOptions& o) {
  cmd.add_flag("--quiet,-q", o.quiet, "print nothing but errors");
}
void add_json_option(Command& cmd, CommonOptions& o) {
  cmd.add_flag("--json", o.json, "print the summary as JSON on standard output");
}
void add_seed_option(Command& cmd, CommonOptions& o) {
  cmd.add_option("--seed", o.seed, "seed of every random process (recorded in the output)")
      .capture_default_str()
      .at_least(0);
}

namespace {
std::string& invocation_storage() {
  static std::string s;
  return s;
}
}  // namespace
const std::string& invocation() { return invocation_storage(); }
void set_invocation(std::string s) { invocation_storage() = std::move(s); }

}  // namespace photogonio::cli
