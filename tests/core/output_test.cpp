// Outputs that cannot destroy anything: replacement through a rename aside, refused targets,
// checked writes, the advisory lock, the cleanup of an interrupted run's staging entries.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "support/test_support.h"

namespace photogonio {
namespace {

namespace fs = std::filesystem;

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// The message of the InputError `f` throws ("" when it throws none).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A rename(2) whose second call fails with EXDEV: the new output cannot be moved into place.
int g_rename_calls = 0;
int rename_failing_second(const char* from, const char* to) {
  if (++g_rename_calls == 2) {
    errno = EXDEV;
    return -1;
  }
  return std::rename(from, to);
}

struct RenameHook {
  explicit RenameHook(detail::RenameFunction f) {
    g_rename_calls = 0;
    detail::output_rename = f;
  }
  ~RenameHook() { detail::output_rename = &std::rename; }
};

TEST(Output, ReplacementReplacesAndLeavesNothingBeside) {
  const auto dir = test::temp_dir("replace");
  write_text_atomic(dir / "a.csv", "old\n");
  write_text_atomic(dir / "a.csv", "new\n");
  EXPECT_EQ(test::read_text(dir / "a.csv"), "new\n");
  {
    StagedDirectory staged(dir / "run");
    write_text_atomic(staged.path() / "x.txt", "1");
    staged.commit();
  }
  {
    StagedDirectory staged(dir.string() + "/run/");  // a trailing separator names the same directory
    write_text_atomic(staged.path() / "y.txt", "2");
    staged.commit();
  }
  EXPECT_EQ(entries(dir / "run"), std::set<std::string>{"y.txt"});
  EXPECT_EQ(entries(dir), (std::set<std::string>{"a.csv", "run"}));
}

TEST(Output, FailingSecondRenameRestoresTheOldFile) {
  const auto dir = test::temp_dir("restore_file");
  write_text_atomic(dir / "a.csv", "old\n");
  std::string message;
  {
    RenameHook hook(&rename_failing_second);
    message = input_error([&] { write_text_atomic(dir / "a.csv", "new\n"); });
    EXPECT_EQ(g_rename_calls, 3);  // aside, into place (fails), back
  }
  EXPECT_NE(message.find((dir / "a.csv").string()), std::string::npos) << message;
  EXPECT_EQ(test::read_text(dir / "a.csv"), "old\n");
  EXPECT_EQ(entries(dir), std::set<std::string>{"a.csv"});
}

TEST(Output, FailingSecondRenameRestoresTheOldDirectory) {
  const auto dir = test::temp_dir("restore_dir");
  {
    StagedDirectory staged(dir / "run");
    write_text_atomic(staged.path() / "old.txt", "old");
    staged.commit();
  }
  {
    RenameHook hook(&rename_failing_second);
    StagedDirectory staged(dir / "run");
    write_text_atomic(staged.path() / "new.txt", "new");
    g_rename_calls = 0;  // the file inside was renamed once
    EXPECT_THROW(staged.commit(), InputError);
    EXPECT_EQ(g_rename_calls, 3);
  }
  EXPECT_EQ(entries(dir / "run"), std::set<std::string>{"old.txt"});
  EXPECT_EQ(test::read_text(dir / "run" / "old.txt"), "old");
  EXPECT_EQ(entries(dir), std::set<std::string>{"run"});
}

TEST(Output, FailedWriteThrowsAndKeepsTheOldOutput) {
  const auto dir = test::temp_dir("failed_write");
  const fs::path target = dir / "big.csv";
  write_text_atomic(target, "old\n");
  // In a child: files may not grow past 4 KiB, and the write of 1 MiB fails (EFBIG) instead of
  // killing the process.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(10);
    const std::string message = input_error([&] { write_text_atomic(target, std::string(1 << 20, 'x')); });
    if (message.find(target.string()) == std::string::npos) ::_exit(11);
    if (test::read_text(target) != "old\n") ::_exit(12);
    if (entries(dir) != std::set<std::string>{"big.csv"}) ::_exit(13);
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(test::read_text(target), "old\n");
}

TEST(Output, WriteToAFullDeviceThrowsNamingTheFile) {
  const std::string message =
      input_error([] { write_bytes_checked("/dev/full", std::string(1 << 16, 'x'), "result.csv"); });
  EXPECT_NE(message.find("result.csv"), std::string::npos) << message;
}

TEST(Output, OutThatContainsAnInputIsRefusedNamingBoth) {
  const auto dir = test::temp_dir("contains_input");
  const fs::path cap = dir / "cap";
  fs::create_directories(cap / "images");
  write_text_atomic(cap / "manifest.toml", "x = 1\n");
  write_text_atomic(cap / "images" / "0001.tiff", "image");
  const std::string message = input_error([&] {
    check_output_path(cap, {true, {cap / "manifest.toml", cap / "images" / "0001.tiff"}});
  });
  EXPECT_NE(message.find(cap.string()), std::string::npos) << message;
  EXPECT_NE(message.find((cap / "manifest.toml").string()), std::string::npos) << message;
  // Spelled differently (a trailing separator, a detour, a symbolic link): the same directory.
  EXPECT_THROW(check_output_path(cap.string() + "/", {true, {cap / "manifest.toml"}}), InputError);
  EXPECT_THROW(check_output_path(cap / "images" / "..", {true, {cap / "manifest.toml"}}), InputError);
  fs::create_directory_symlink(cap, dir / "link");
  EXPECT_THROW(check_output_path(dir / "link", {true, {cap / "manifest.toml"}}), InputError);
  EXPECT_THROW(check_output_path(dir, {true, {dir / "link" / "manifest.toml"}}), InputError);
  // An output inside an input directory is refused too; a sibling is fine.
  EXPECT_THROW(check_output_path(cap / "fit", {true, {cap}}), InputError);
  EXPECT_NO_THROW(check_output_path(dir / "fit", {true, {cap / "manifest.toml", cap}}));
  EXPECT_NO_THROW(check_output_path(dir / "cap2", {true, {cap}}));
}

TEST(Output, FifoOrDeviceTargetIsRefused) {
  const auto dir = test::temp_dir("fifo");
  const fs::path fifo = dir / "out.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string message = input_error([&] { check_output_path(fifo, {true, {}}); });
  EXPECT_NE(message.find("FIFO"), std::string::npos) << message;
  EXPECT_THROW(check_output_path("/dev/null", {true, {}}), InputError);
}

TEST(Output, SecondWriterFailsWhileTheFirstHoldsTheLock) {
  const auto dir = test::temp_dir("lock");
  const fs::path target = dir / "a.csv";
  {
    StagedFile first(target);
    EXPECT_TRUE(fs::exists(dir / ".a.csv.lock"));
    // Another process writing the same output.
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string message = input_error([&] { write_text_atomic(target, "second\n"); });
      ::_exit(message.find("another process is writing") != std::string::npos ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    // A second writer in this process is refused as well.
    EXPECT_THROW(StagedFile second(target), InputError);
    write_bytes_checked(first.path(), "first\n", target);
    first.commit();
  }
  EXPECT_EQ(test::read_text(target), "first\n");
  EXPECT_EQ(entries(dir), std::set<std::string>{"a.csv"});  // the lock file is gone
  write_text_atomic(target, "third\n");                     // and the lock free again
  EXPECT_EQ(test::read_text(target), "third\n");
}

TEST(Output, OutputWrittenByAnotherRunAfterTheCheckIsKept) {
  const auto dir = test::temp_dir("absent");
  for (const auto kind : {StagedOutput::Kind::file, StagedOutput::Kind::directory}) {
    const fs::path target = dir / (kind == StagedOutput::Kind::file ? "a.csv" : "run");
    check_output_path(target, {});  // absent: this run may create it, not replace it
    // Another run creates the output between this run's check and its commit.
    if (kind == StagedOutput::Kind::file) {
      std::ofstream(target) << "other\n";
    } else {
      fs::create_directory(target);
      std::ofstream(target / "x.txt") << "other\n";
    }
    std::string message;
    {
      StagedOutput staged(target, kind);
      const fs::path written = kind == StagedOutput::Kind::file ? staged.path() : staged.path() / "x.txt";
      write_bytes_checked(written, "mine\n", target);
      message = input_error([&] { staged.commit(); });
    }
    EXPECT_NE(message.find(target.string()), std::string::npos) << message;
    EXPECT_NE(message.find("another run wrote this output"), std::string::npos) << message;
    const fs::path kept = kind == StagedOutput::Kind::file ? target : target / "x.txt";
    EXPECT_EQ(test::read_text(kept), "other\n");
  }
  EXPECT_EQ(entries(dir), (std::set<std::string>{"a.csv", "run"}));  // no staging, no lock left
  // With --force the same sequence replaces the other run's output.
  const fs::path forced = dir / "a.csv";
  check_output_path(forced, {true, {}});
  write_text_atomic(forced, "mine\n");
  EXPECT_EQ(test::read_text(forced), "mine\n");
  // What this run created itself it may write again.
  const fs::path own = dir / "b.csv";
  check_output_path(own, {});
  write_text_atomic(own, "1\n");
  write_text_atomic(own, "2\n");
  EXPECT_EQ(test::read_text(own), "2\n");
}

TEST(Output, StaleStagingEntriesOfTheSameOutputAreRemoved) {
  const auto dir = test::temp_dir("stale");
  const auto an_hour_ago = fs::file_time_type::clock::now() - std::chrono::hours(1);
  // An interrupted run's staging directory and an old output left aside: older than this process.
  fs::create_directories(dir / ".run.sk3j9x2" / "plots");
  write_text_atomic(dir / ".run.sk3j9x2" / "plots" / "a.dat", "1 2\n");
  fs::last_write_time(dir / ".run.sk3j9x2", an_hour_ago);
  fs::create_directories(dir / ".run.oq0v7ab");
  fs::last_write_time(dir / ".run.oq0v7ab", an_hour_ago);
  // Not stale: another output's staging entry, and one younger than this process.
  fs::create_directories(dir / ".other.sk3j9x2");
  fs::last_write_time(dir / ".other.sk3j9x2", an_hour_ago);
  fs::create_directories(dir / ".run.syoung1");
  fs::create_directories(dir / "run");
  {
    StagedDirectory staged(dir / "run");
    write_text_atomic(staged.path() / "x.txt", "x");
    staged.commit();
  }
  EXPECT_EQ(entries(dir), (std::set<std::string>{"run", ".other.sk3j9x2", ".run.syoung1"}));
  EXPECT_EQ(entries(dir / "run"), std::set<std::string>{"x.txt"});
}

TEST(Output, OldOutputLeftAsideByAnInterruptedReplacementIsPutBack) {
  const auto dir = test::temp_dir("stale_aside");
  write_text_atomic(dir / "a.csv", "old\n");
  fs::rename(dir / "a.csv", dir / ".a.csv.o1b2c3d");  // interrupted between the two renames
  fs::last_write_time(dir / ".a.csv.o1b2c3d", fs::file_time_type::clock::now() - std::chrono::hours(1));
  EXPECT_THROW(write_text_atomic(dir / "a.csv", "new\n"), InputError);
  EXPECT_EQ(test::read_text(dir / "a.csv"), "old\n");
  EXPECT_EQ(entries(dir), std::set<std::string>{"a.csv"});
}

TEST(Output, LongestLegalNamesCanBeWritten) {
  const auto dir = test::temp_dir("long_name");
  for (std::size_t length : {245u, 255u}) {
    const fs::path target = dir / (std::string(length - 4, 'n') + ".csv");
    write_text_atomic(target, "x\n");
    write_text_atomic(target, "y\n");  // a replacement needs the aside name as well
    EXPECT_EQ(test::read_text(target), "y\n");
    fs::remove(target);
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace photogonio
