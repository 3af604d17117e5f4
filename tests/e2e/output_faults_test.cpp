// The output commit under faults, through the CLI: a write that fails part-way (the file size
// limit, RLIMIT_FSIZE, in the child process) leaves no table and keeps an old one; two writers
// of one --out never leave two half outputs (docs/90-design.md, "Outputs").
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace photogonio {
namespace {
namespace fs = std::filesystem;
using test::q;

class OutputFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = test::temp_dir("output-faults");
    const auto r = test::run_cli("simulate --material red --out " + q(root_ / "cap") +
                                 " --rows 24 --lights 0,-30 --exposures 0.01,0.16 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  void SetUp() override {
    dir_ = root_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
  }
  std::string extract_args(const fs::path& out, bool force = false) const {
    return "extract " + q(root_ / "cap" / "manifest.toml") + " --out " + q(out) + " --quiet" +
           (force ? " --force" : "");
  }
  // Runs the CLI in a shell whose file size limit is `blocks` × 512 bytes and that ignores
  // SIGXFSZ, so a write beyond the limit fails with EFBIG instead of killing the process.
  static int run_limited(const std::string& args, int blocks, std::string* err) {
    const fs::path e = root_ / "limited.err";
    const std::string inner = "trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec " +
                              q(test::cli_path()) + " " + args + " 2>" + q(e);
    // The inner command in double quotes: the single-quoted paths stay intact.
    const int status = std::system(("sh -c \"" + inner + "\"").c_str());
    *err = test::read_text(e);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::size_t entries() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) n += !e.path().empty();
    return n;
  }
  static fs::path root_;
  fs::path dir_;
};
fs::path OutputFaults::root_;

TEST_F(OutputFaults, AWriteCutByTheFileSizeLimitLeavesNoTable) {
  const fs::path out = dir_ / "samples.csv";
  std::string err;
  const int code = run_limited(extract_args(out), 8, &err);
  EXPECT_EQ(code, 2) << err;
  EXPECT_NE(err.find("samples.csv"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".json"));
  EXPECT_EQ(entries(), 0u);  // no staging file, no lock left behind
}

TEST_F(OutputFaults, AWriteCutByTheFileSizeLimitKeepsTheOldTable) {
  const fs::path out = dir_ / "samples.csv";
  ASSERT_EQ(test::run_cli(extract_args(out)).exit_code, 0);
  const std::string csv = test::read_text(out), sidecar = test::read_text(out.string() + ".json");
  std::string err;
  const int code = run_limited(extract_args(out, true), 8, &err);
  EXPECT_EQ(code, 2) << err;
  EXPECT_EQ(test::read_text(out), csv);
  EXPECT_EQ(test::read_text(out.string() + ".json"), sidecar);
  EXPECT_EQ(entries(), 2u);  // the table and its sidecar, nothing beside them
}

TEST_F(OutputFaults, TwoWritersOfOneOutputNeverLeaveTwoHalves) {
  const fs::path out = dir_ / "samples.csv";
  for (const bool force : {false, true}) {
    fs::remove(out);
    fs::remove(out.string() + ".json");
    const std::string cli = q(test::cli_path()) + " " + extract_args(out, force);
    // Inside the double quotes `\$?` reaches the inner shell, which expands it per writer.
    const std::string both = "(" + cli + " 2>" + q(dir_ / "e1") + "; echo \\$? >" + q(dir_ / "c1") + ") & (" +
                             cli + " 2>" + q(dir_ / "e2") + "; echo \\$? >" + q(dir_ / "c2") + ") & wait";
    ASSERT_EQ(std::system(("sh -c \"" + both + "\"").c_str()), 0);
    const int c1 = std::stoi(test::read_text(dir_ / "c1")), c2 = std::stoi(test::read_text(dir_ / "c2"));
    const std::string e1 = test::read_text(dir_ / "e1"), e2 = test::read_text(dir_ / "e2");
    // Without --force exactly one writes; with it at least one. A writer that fails names the
    // other one's lock or its finished output; neither interleaves with the other.
    if (force)
      EXPECT_GE((c1 == 0) + (c2 == 0), 1) << e1 << e2;
    else
      EXPECT_EQ((c1 == 0) + (c2 == 0), 1) << e1 << e2;
    for (const auto& [c, e] : {std::pair{c1, e1}, std::pair{c2, e2}})
      if (c != 0) {
        EXPECT_EQ(c, 2) << e;
        EXPECT_TRUE(e.find("another process is writing this output") != std::string::npos ||
                    e.find("another run wrote this output") != std::string::npos ||
                    e.find("already exists") != std::string::npos)
            << e;
      }
    // What stands is one whole table with its own sidecar (the sidecar's row count matches).
    const std::string csv = test::read_text(out);
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csv.back(), '\n');
    long rows = -1;  // the header is not a row
    std::istringstream lines(csv);
    for (std::string line; std::getline(lines, line);) rows += !line.empty() && line[0] != '#';
    EXPECT_GT(rows, 0);
    EXPECT_EQ(test::read_json(out.string() + ".json").at("rows").get<long>(), rows);
    for (const char* f : {"e1", "e2", "c1", "c2"}) fs::remove(dir_ / f);
    EXPECT_EQ(entries(), 2u);
  }
}

// The second writer checks the output (absent) and is then held, through the test hook
// PHOTOGONIO_TEST_HOLD_BEFORE_LOCK, until the first has written the same output: its commit
// must find the output present, keep it and fail, instead of replacing it.
TEST_F(OutputFaults, ASecondWriterWithoutForceKeepsWhatTheFirstWroteMeanwhile) {
  const fs::path out = dir_ / "samples.csv", release = dir_ / "release";
  const fs::path held = release.string() + ".held", code = dir_ / "code", err = dir_ / "err";
  // The second run takes every other column, so that its table differs from the first's.
  const std::string second = "PHOTOGONIO_TEST_HOLD_BEFORE_LOCK=" + q(release) + " " + q(test::cli_path()) +
                             " " + extract_args(out) + " --stride 2 2>" + q(err) + "; echo \\$? >" +
                             q(dir_ / "code.tmp") + "; mv " + q(dir_ / "code.tmp") + " " + q(code);
  ASSERT_EQ(std::system(("sh -c \"" + second + "\" &").c_str()), 0);
  const auto wait_for = [](const fs::path& p) {
    for (int ms = 0; ms < 120000 && !fs::exists(p); ms += 10)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return fs::exists(p);
  };
  ASSERT_TRUE(wait_for(held)) << "the second run never reached its commit";
  ASSERT_FALSE(fs::exists(out));  // it checked the output absent
  const auto first = test::run_cli(extract_args(out));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string csv = test::read_text(out), sidecar = test::read_text(out.string() + ".json");
  std::ofstream(release) << "\n";
  ASSERT_TRUE(wait_for(code)) << "the second run did not finish";
  const std::string message = test::read_text(err);
  EXPECT_EQ(std::stoi(test::read_text(code)), 2) << message;
  EXPECT_NE(message.find(out.string()), std::string::npos) << message;
  EXPECT_NE(message.find("another run wrote this output"), std::string::npos) << message;
  // The first run's table and sidecar stand, whole; nothing of the second is left beside them.
  EXPECT_EQ(test::read_text(out), csv);
  EXPECT_EQ(test::read_text(out.string() + ".json"), sidecar);
  for (const fs::path& f : {release, held, code, err}) fs::remove(f);
  EXPECT_EQ(entries(), 2u);
}

}  // namespace
}  // namespace photogonio
