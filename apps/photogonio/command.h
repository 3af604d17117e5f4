#pragma once
// The command line's façade: a command adds its positionals, options and flags to a Command
// and sets its callback; only command.cpp and main.cpp see the parser (CLI11) behind it. Each
// command file defines one `register_<file>(Registry&)` (commands.h), called from commands.cpp.
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace photogonio::cli {

// One option or positional of a command; the setters return the option for chaining.
class Option {
 public:
  explicit Option(CLI::Option* option) : option_(option) {}
  Option& required();
  // --help shows the value the option has before parsing.
  Option& capture_default_str();
  // A vector option also accepts its values in one argument split at `separator`.
  Option& delimiter(char separator);
  // A vector option takes between `min` and `max` values.
  Option& expected(int min, int max);
  // A value (each value of a vector option) below `min`, or outside [min, max], is a usage
  // error (exit 2) naming the option.
  Option& at_least(double min);
  Option& positive();  // > 0
  Option& in_range(double min, double max);
  // Giving both this option and `other` is a usage error.
  Option& excludes(const Option& other);
  // After the parse: how often the option was given, and its name ("--rows").
  std::size_t count() const;
  std::string name() const;

 private:
  CLI::Option* option_;
};

// A command (or group of commands) of the tree: `photogonio fit`, `photogonio colour`.
class Command {
 public:
  explicit Command(CLI::App& app) : app_(&app) {}
  // A name without a leading '-' is a positional; "--name,-n" an option. A number option
  // (double, or each value of a vector of doubles) must be finite: "nan" and "inf" are usage
  // errors.
  Option add_option(const std::string& name, std::string& value, const std::string& description);
  Option add_option(const std::string& name, double& value, const std::string& description);
  Option add_option(const std::string& name, int& value, const std::string& description);
  Option add_option(const std::string& name, unsigned long long& value, const std::string& description);
  Option add_option(const std::string& name, std::size_t& value, const std::string& description);
  Option add_option(const std::string& name, std::vector<std::string>& value, const std::string& description);
  Option add_option(const std::string& name, std::vector<double>& value, const std::string& description);
  // "--name" sets the flag; "!--no-name" clears it.
  Option add_flag(const std::string& name, bool& value, const std::string& description);
  // Runs after a successful parse of this command's arguments.
  void callback(std::function<void()> run);

  Command add_subcommand(const std::string& name, const std::string& description);
  void description(const std::string& text);
  // A group ("colour", "calibrate") needs one of its subcommands.
  void require_subcommand();

 private:
  CLI::App* app_;
};

// A command: the words of its path ("fit", "colour delta-e"), its one-line description, and
// the function that adds its options and callback.
struct CommandSpec {
  std::string path;
  std::string description;
  std::function<void(Command& cmd)> setup;
};

// Every command, by path.
class Registry {
 public:
  void add(CommandSpec spec);
  const std::map<std::string, CommandSpec>& commands() const { return commands_; }

 private:
  std::map<std::string, CommandSpec> commands_;
};

// Options every command spells the same way.
struct CommonOptions {
  std::string out;
  bool force = false;
  bool quiet = false;
  bool json = false;
  unsigned long long seed = 1;
};
void add_out_option(Command& cmd, CommonOptions& o, const std::string& what, bool required = true);
void add_force_option(Command& cmd, CommonOptions& o);
void add_quiet_option(Command& cmd, CommonOptions& o);
void add_json_option(Command& cmd, CommonOptions& o);
void add_seed_option(Command& cmd, CommonOptions& o);

// The full command line, recorded in every output's provenance.
const std::string& invocation();
void set_invocation(std::string s);

}  // namespace photogonio::cli
