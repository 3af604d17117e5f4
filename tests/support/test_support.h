#pragma once
// Helpers shared by the tests: where the reference data and the CLI are, temporary
// directories, running the CLI.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace photogonio::test {

// A published reference table in the repository: tests/data/<name> (tables the tests alone
// read, see tests/data/README.md), else the product's embedded source tables data/<name>.
std::filesystem::path reference_data(const std::string& name);
// The built photogonio executable.
std::filesystem::path cli_path();
// A fresh empty directory under the system temp dir, unique to this test; removed when the
// test program ends (unless PHOTOGONIO_KEEP_TEST_DIRS is set).
std::filesystem::path temp_dir(const std::string& tag);
// A path in single quotes for a shell command line (run_cli).
std::string q(const std::filesystem::path& p);
// A whole file as bytes (binary read), and a JSON file parsed.
std::string read_text(const std::filesystem::path& p);
// Writes `text` to p (replacing it); throws std::runtime_error when the file cannot be written.
void write_text(const std::filesystem::path& p, const std::string& text);
nlohmann::json read_json(const std::filesystem::path& p);

struct CliResult {
  int exit_code;
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs `photogonio ARGS` (a shell-quoted argument string) and captures its output.
CliResult run_cli(const std::string& args);

}  // namespace photogonio::test
