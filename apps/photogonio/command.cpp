#include "command.h"

namespace photogonio::cli {

std::map<std::string, CommandInfo>& command_registry() {
  static std::map<std::string, CommandInfo> registry;
  return registry;
}

bool register_command(const std::string& path, const std::string& description, CommandSetup setup) {
  command_registry()[path] = CommandInfo{description, std::move(setup)};
  return true;
}

void add_out_option(CLI::App& cmd, CommonOptions& o, const std::string& what, bool required) {
  auto* opt = cmd.add_option("--out,-o", o.out, what);
  if (required) opt->required();
}
void add_force_option(CLI::App& cmd, CommonOptions& o) {
  cmd.add_flag("--force", o.force, "replace an existing output (inputs are never replaced)");
}
void add_quiet_option(CLI::App& cmd, CommonOptions& o) {
  cmd.add_flag("--quiet,-q", o.quiet, "print nothing but errors");
}
void add_json_option(CLI::App& cmd, CommonOptions& o) {
  cmd.add_flag("--json", o.json, "print the summary as JSON on standard output");
}
void add_seed_option(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--seed", o.seed, "seed of every random process (recorded in the output)")
      ->capture_default_str();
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
