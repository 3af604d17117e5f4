#include "support/test_support.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace photogonio::test {

namespace fs = std::filesystem;

fs::path reference_data(const std::string& name) {
  const fs::path source = fs::path(PHOTOGONIO_SOURCE_DIR);
  const fs::path test_table = source / "tests" / "data" / name;
  if (fs::exists(test_table)) return test_table;
  return source / "data" / name;
}

fs::path cli_path() { return fs::path(PHOTOGONIO_CLI); }

namespace {
// Every directory temp_dir made, removed when the test program ends (set
// PHOTOGONIO_KEEP_TEST_DIRS to keep them for a look after a failure).
struct TempDirs {
  std::vector<fs::path> made;
  ~TempDirs() {
    if (std::getenv("PHOTOGONIO_KEEP_TEST_DIRS")) return;
    std::error_code ec;
    for (const auto& d : made) fs::remove_all(d, ec);
  }
};
TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}
}  // namespace

fs::path temp_dir(const std::string& tag) {
  static int counter = 0;
  const fs::path dir =
      fs::temp_directory_path() /
      ("photogonio-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  temp_dirs().made.push_back(dir);
  return dir;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + p.string());
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

CliResult run_cli(const std::string& args) {
  const fs::path dir = temp_dir("cli");
  const std::string cmd = "'" + cli_path().string() + "' " + args + " >'" + (dir / "out").string() + "' 2>'" +
                          (dir / "err").string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
  fs::remove_all(dir);
  return r;
}

}  // namespace photogonio::test
