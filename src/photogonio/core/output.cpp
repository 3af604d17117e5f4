#include "photogonio/core/output.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <mutex>
#include <random>
#include <set>
#include <string_view>
#include <system_error>
#include <thread>

#include "photogonio/core/error.h"

namespace photogonio {

namespace fs = std::filesystem;

detail::RenameFunction detail::output_rename = &std::rename;

namespace {

// Staging entries older than this belong to an earlier (interrupted) run.
const fs::file_time_type kProcessStart = fs::file_time_type::clock::now();

constexpr std::size_t kNameMax = 255;  // NAME_MAX of Linux file systems
constexpr std::size_t kRandomChars = 6;
constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
constexpr char kStagedTag = 's';  // `.<name>.s??????`: the output being written
constexpr char kAsideTag = 'o';   // `.<name>.o??????`: the old output during a replacement

std::string errno_text(int err) { return std::generic_category().message(err); }

// `out/` names `out`.
fs::path without_trailing_separator(fs::path p) {
  while (!p.has_filename() && p.has_relative_path()) p = p.parent_path();
  return p;
}

fs::path parent_of(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

// `.<name>.`, shortened so that the longest staging name (base, tag, random) fits NAME_MAX.
std::string staging_base(const fs::path& target) {
  std::string base = "." + target.filename().string() + ".";
  const std::size_t max_base = kNameMax - 1 - kRandomChars;
  if (base.size() > max_base) base.resize(max_base);
  return base;
}

bool is_staging_name(const std::string& name, const std::string& base, char tag) {
  if (name.size() != base.size() + 1 + kRandomChars || name.compare(0, base.size(), base) != 0 ||
      name[base.size()] != tag)
    return false;
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(base.size() + 1), name.end(),
                     [](char c) { return std::string_view(kAlphabet).find(c) != std::string_view::npos; });
}

std::string random_name(const std::string& base, char tag) {
  thread_local std::mt19937_64 rng{std::random_device{}() ^ static_cast<std::uint64_t>(::getpid())};
  std::uniform_int_distribution<std::size_t> pick(0, sizeof(kAlphabet) - 2);
  std::string name = base + tag;
  for (std::size_t i = 0; i < kRandomChars; ++i) name += kAlphabet[pick(rng)];
  return name;
}

// Takes the advisory lock on `lock`; throws when another writer holds it.
int acquire_lock(const fs::path& lock, const fs::path& target) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError(target.string(), 0, "", "cannot create the file");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd);
      if (err == EWOULDBLOCK)
        throw InputError(target.string(), 0, "",
                         "another process is writing this output (it holds the lock " + lock.string() +
                             "); try again when it has finished");
      throw InputError(target.string(), 0, "", "cannot lock " + lock.string() + ": " + errno_text(err));
    }
    // The holder before us removes the lock file as it lets go: the lock counts only if the
    // file we locked is still the one at `lock`.
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::stat(lock.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino)
      return fd;
    ::close(fd);
  }
  throw InputError(target.string(), 0, "", "cannot lock " + lock.string());
}

// Removes what an interrupted run of the same output left beside it: staged outputs, and an
// old output renamed aside (put back, and an InputError thrown, when the target is missing).
void remove_stale_entries(const fs::path& target, const std::string& base) {
  std::error_code ec;
  std::vector<fs::path> staged, aside;
  for (fs::directory_iterator it(parent_of(target), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const bool is_staged = is_staging_name(name, base, kStagedTag);
    if (!is_staged && !is_staging_name(name, base, kAsideTag)) continue;
    std::error_code tec;
    const auto written = fs::last_write_time(it->path(), tec);
    if (tec || written >= kProcessStart) continue;
    (is_staged ? staged : aside).push_back(it->path());
  }
  for (const auto& p : staged) fs::remove_all(p, ec);
  bool restored = false;
  for (const auto& p : aside) {
    if (!fs::exists(fs::symlink_status(target, ec)) &&
        detail::output_rename(p.c_str(), target.c_str()) == 0) {
      restored = true;
      continue;
    }
    fs::remove_all(p, ec);
  }
  // Whether the restored output may be replaced is the caller's policy, checked before it was back.
  if (restored)
    throw InputError(target.string(), 0, "",
                     "an interrupted run had moved the previous output aside; it is back in place: run "
                     "again (with --force to replace it)");
}

// Replaces every `from` by `to` in the staged text files under `dir`.
void relocate_text_files(const fs::path& dir, const std::string& from, const std::string& to) {
  static const char* kText[] = {".json", ".md", ".html", ".csv", ".toml", ".gp", ".txt"};
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = e.path().extension().string();
    if (std::find(std::begin(kText), std::end(kText), ext) == std::end(kText)) continue;
    std::string text;
    {
      std::ifstream in(e.path(), std::ios::binary);
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    if (text.find(from) == std::string::npos) continue;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
    write_bytes_checked(e.path(), text, e.path());
  }
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

// Absolute, symbolic links of the existing part resolved, no trailing separator.
fs::path comparable(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) c = fs::absolute(p).lexically_normal();
  return without_trailing_separator(c);
}

// Whether `inner` lies strictly below `outer`.
bool lies_within(const fs::path& inner, const fs::path& outer) {
  const auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end() && i != inner.end();
}

// The outputs this process found absent when it checked them without force
// (check_output_path): their commit must find them still absent (StagedOutput::commit).
class AbsentOutputs {
 public:
  void expect_absent(const fs::path& out) {
    const std::lock_guard<std::mutex> hold(mutex_);
    paths_.insert(comparable(out));
  }
  void forget(const fs::path& out) {
    const std::lock_guard<std::mutex> hold(mutex_);
    paths_.erase(comparable(out));
  }
  bool expected_absent(const fs::path& out) {
    const std::lock_guard<std::mutex> hold(mutex_);
    return paths_.count(comparable(out)) != 0;
  }

 private:
  std::mutex mutex_;
  std::set<fs::path> paths_;
};

AbsentOutputs& absent_outputs() {
  static AbsentOutputs outputs;
  return outputs;
}

// The test hook PHOTOGONIO_TEST_HOLD_BEFORE_LOCK=<file>: a process about to lock an output
// creates `<file>.held` and waits (at most 60 s) until `<file>` exists, so that a test can let a
// second process write the same output between this one's check and its commit.
void hold_for_test() {
  const char* release = std::getenv("PHOTOGONIO_TEST_HOLD_BEFORE_LOCK");
  if (release == nullptr || *release == '\0') return;
  std::error_code ec;
  { std::ofstream(std::string(release) + ".held").put('\n'); }
  for (int waited_ms = 0; waited_ms < 60000 && !fs::exists(release, ec); waited_ms += 10)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

}  // namespace

void check_output_against_inputs(const fs::path& out, const std::vector<fs::path>& inputs) {
  if (out.empty()) return;
  const fs::path out_c = comparable(out);
  for (const auto& in : inputs) {
    if (in.empty()) continue;
    if (same_file(in, out))
      throw InputError(out.string(), 0, "--out", "is one of the inputs; refusing to overwrite it");
    const fs::path in_c = comparable(in);
    if (in_c == out_c)
      throw InputError(out.string(), 0, "--out", "is one of the inputs; refusing to overwrite it");
    if (lies_within(in_c, out_c))
      throw InputError(out.string(), 0, "--out",
                       "contains the input '" + in.string() + "'; refusing to replace it");
    if (lies_within(out_c, in_c))
      throw InputError(out.string(), 0, "--out",
                       "lies inside the input '" + in.string() + "'; refusing to write into it");
  }
}

void check_output_path(const fs::path& out, const OutputPolicy& policy) {
  if (out.empty()) throw InputError("", 0, "--out", "no output path given");
  check_output_against_inputs(out, policy.inputs);
  std::error_code ec;
  const auto st = fs::status(out, ec);
  if (fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st))
    throw InputError(out.string(), 0, "--out",
                     "exists and is neither a regular file nor a directory (a FIFO, socket or device); "
                     "refusing to write to it");
  if (fs::exists(st) && !policy.force)
    throw InputError(out.string(), 0, "--out", "already exists; pass --force to replace it");
  const fs::path parent = parent_of(out);
  if (!fs::is_directory(parent, ec))
    throw InputError(out.string(), 0, "--out", "its directory '" + parent.string() + "' does not exist");
  if (policy.force)
    absent_outputs().forget(out);
  else
    absent_outputs().expect_absent(out);
}

void write_bytes_checked(const fs::path& path, const std::string& bytes, const fs::path& target) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError(target.string(), 0, "", "cannot create the file");
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) throw InputError(target.string(), 0, "", "write failed (disk full?)");
}

void write_text_atomic(const fs::path& out, const std::string& text) {
  StagedFile staged(out);
  write_bytes_checked(staged.path(), text, out);
  staged.commit();
}

OutputLock::OutputLock(const fs::path& target) : path_(parent_of(target) / (staging_base(target) + "lock")) {
  fd_ = acquire_lock(path_, target);
}

OutputLock::~OutputLock() {
  ::unlink(path_.c_str());  // while still holding it (see acquire_lock)
  ::close(fd_);
}

namespace {

// The parent of `target` (created for a directory), before the lock is taken beside it.
const fs::path& prepared(const fs::path& target, StagedOutput::Kind kind) {
  if (kind == StagedOutput::Kind::directory) fs::create_directories(parent_of(target));
  hold_for_test();
  return target;
}

}  // namespace

StagedOutput::StagedOutput(fs::path target, Kind kind)
    : target_(without_trailing_separator(std::move(target))), kind_(kind), lock_(prepared(target_, kind_)) {
  const fs::path dir = parent_of(target_);
  const std::string base = staging_base(target_);
  remove_stale_entries(target_, base);
  for (int attempt = 0; temp_.empty(); ++attempt) {
    const fs::path candidate = dir / random_name(base, kStagedTag);
    if (kind_ == Kind::directory) {
      if (fs::create_directory(candidate)) temp_ = candidate;
    } else {
      const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd >= 0) {
        ::close(fd);
        temp_ = candidate;
      } else if (errno != EEXIST || attempt > 100) {
        throw InputError(target_.string(), 0, "", "cannot create the file");
      }
    }
  }
}

StagedOutput::~StagedOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

void StagedOutput::commit() {
  const bool is_dir = kind_ == Kind::directory;
  const std::string field = is_dir ? "--out" : "";
  const std::string cannot_write = is_dir ? "cannot create the directory: " : "cannot write the file: ";
  std::error_code ec;
  const auto st = fs::status(target_, ec);
  // Checked absent without --force, present now: another run wrote it in between. Under the
  // lock, so no other cooperating writer can commit between this test and the rename below.
  const bool expected_absent = absent_outputs().expected_absent(target_);
  if (fs::exists(fs::symlink_status(target_, ec)) && expected_absent)
    throw InputError(target_.string(), 0, "--out",
                     "another run wrote this output after this one started; it is kept, and this "
                     "run's output is discarded (pass --force to replace it)");
  if (is_dir) relocate_text_files(temp_, temp_.string(), target_.string());
  if (!fs::exists(st)) {
    if (detail::output_rename(temp_.c_str(), target_.c_str()) != 0) {
      const int err = errno;
      throw InputError(target_.string(), 0, field, cannot_write + errno_text(err));
    }
    committed_ = true;
    if (expected_absent) absent_outputs().forget(target_);
    return;
  }
  if (is_dir && !fs::is_directory(st))
    throw InputError(target_.string(), 0, "--out", "exists and is not a directory");
  if (!is_dir && fs::is_directory(st))
    throw InputError(target_.string(), 0, "", cannot_write + errno_text(EISDIR));
  // Old output aside, new one in, then the old one removed; the old one back if the new fails.
  const fs::path dir = parent_of(target_);
  const std::string base = staging_base(target_);
  fs::path aside = dir / random_name(base, kAsideTag);
  while (fs::exists(fs::symlink_status(aside, ec))) aside = dir / random_name(base, kAsideTag);
  if (detail::output_rename(target_.c_str(), aside.c_str()) != 0) {
    const int err = errno;
    throw InputError(target_.string(), 0, field,
                     std::string(is_dir ? "cannot replace the directory: " : "cannot replace the file: ") +
                         errno_text(err));
  }
  if (detail::output_rename(temp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    if (detail::output_rename(aside.c_str(), target_.c_str()) != 0)
      throw InputError(target_.string(), 0, field,
                       cannot_write + errno_text(err) + "; the previous output is kept at " + aside.string());
    throw InputError(target_.string(), 0, field,
                     cannot_write + errno_text(err) + "; the previous output is kept");
  }
  committed_ = true;
  fs::remove_all(aside, ec);  // what is left is removed by the next run's cleanup
}

}  // namespace photogonio
