#pragma once
// Subcommand registration: each subcommand is one file that registers itself with
// PHOTOGONIO_COMMAND, so adding a command touches no other file.
#include <functional>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

namespace photogonio::cli {

// Adds the subcommand's options and its callback to `cmd` (already named and described).
using CommandSetup = std::function<void(CLI::App& cmd)>;

struct CommandInfo {
  std::string description;
  CommandSetup setup;
};

// Path is the words of the command: "fit", "colour delta-e", "calibrate matrix".
std::map<std::string, CommandInfo>& command_registry();
bool register_command(const std::string& path, const std::string& description, CommandSetup setup);

// Options every command spells the same way.
struct CommonOptions {
  std::string out;
  bool force = false;
  bool quiet = false;
  bool json = false;
  unsigned long long seed = 1;
};
void add_out_option(CLI::App& cmd, CommonOptions& o, const std::string& what, bool required = true);
void add_force_option(CLI::App& cmd, CommonOptions& o);
void add_quiet_option(CLI::App& cmd, CommonOptions& o);
void add_json_option(CLI::App& cmd, CommonOptions& o);
void add_seed_option(CLI::App& cmd, CommonOptions& o);

// The full command line, recorded in every output's provenance.
const std::string& invocation();
void set_invocation(std::string s);

}  // namespace photogonio::cli

#define PHOTOGONIO_CONCAT_INNER(a, b) a##b
#define PHOTOGONIO_CONCAT(a, b) PHOTOGONIO_CONCAT_INNER(a, b)
// PHOTOGONIO_COMMAND("colour delta-e", "CIE76 / CIEDE2000 colour differences", [](CLI::App& cmd) {...});
#define PHOTOGONIO_COMMAND(path, description, setup)                              \
  static const bool PHOTOGONIO_CONCAT(photogonio_command_registered_, __LINE__) = \
      ::photogonio::cli::register_command(path, description, setup)
