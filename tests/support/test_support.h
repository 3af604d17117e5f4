#pragma once
// Helpers shared by the tests: where the reference data and the CLI are, temporary
// directories, running the CLI.
#include <filesystem>
#include <string>

namespace photogonio::test {

// ../shared/data/<name> (published tables; read by tests only).
std::filesystem::path shared_data(const std::string& name);
// The built photogonio executable.
std::filesystem::path cli_path();
// A fresh empty directory under the system temp dir, unique to this test; removed when the
// test program ends (unless PHOTOGONIO_KEEP_TEST_DIRS is set).
std::filesystem::path temp_dir(const std::string& tag);

struct CliResult {
  int exit_code;
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs `photogonio ARGS` (a shell-quoted argument string) and captures its output.
CliResult run_cli(const std::string& args);

}  // namespace photogonio::test
