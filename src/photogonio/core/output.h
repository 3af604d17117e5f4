#pragma once
// Output files that are never half-written and cannot destroy what a user gave: everything is
// written under a temporary name beside the target and renamed into place; an output never
// replaces, contains or lies inside an input; a replaced output is removed only once the new
// one stands in its place; a second concurrent writer of the same output is refused.
#include <filesystem>
#include <string>
#include <vector>

namespace photogonio {

// What an output may replace. An existing output is replaced only with `force`; an input is
// never replaced.
struct OutputPolicy {
  bool force = false;
  std::vector<std::filesystem::path> inputs;
};

// Throws InputError when `out` is, contains or lies inside one of `inputs` (weakly canonical
// paths compared); the message names both.
void check_output_against_inputs(const std::filesystem::path& out,
                                 const std::vector<std::filesystem::path>& inputs);

// Throws InputError when `out` may not be written under the policy: `out` is empty; `out` is,
// contains or lies inside one of the inputs (weakly canonical paths compared); `out` exists and
// is neither a regular file nor a directory (a FIFO, a device); `out` exists without `force`;
// its directory does not exist.
// Without `force` the process remembers that `out` was absent: a StagedOutput of `out` that
// finds it present at commit (another run wrote it meanwhile) throws instead of replacing it.
void check_output_path(const std::filesystem::path& out, const OutputPolicy& policy);

// Writes text (or bytes) to `out` through a staged file (StagedFile) and a rename.
void write_text_atomic(const std::filesystem::path& out, const std::string& text);

// Writes `bytes` to `path`, checking every write and the close: a failure throws InputError
// naming `target` (the file the bytes are meant for).
void write_bytes_checked(const std::filesystem::path& path, const std::string& bytes,
                         const std::filesystem::path& target);

// The advisory lock of one output: flock on `.<name>.lock` beside `target`, removed when the
// lock is let go. A second lock of the same output (another process, or another object in this
// one) throws InputError while the first lives.
class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& target);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// An output (a file or a directory) built under a temporary name beside `target`
// (`.<name>.s` and six random characters) that becomes `target` on commit() and is removed if
// the object is destroyed first (an exception, a failed step).
// - While it lives it holds the output's OutputLock: a second writer of the same output fails
//   with InputError.
// - Holding the lock, it removes the staging entries of the same output that an interrupted run
//   left behind (the temporary-name pattern, older than this process); an old output left aside
//   by an interrupted replacement is removed, or, when the target is missing, put back (and
//   InputError thrown: the caller's policy was checked without it).
// - On commit, holding the lock: a target that check_output_path found absent without force
//   and that exists now (another run wrote it after this one started) is kept, and commit
//   throws InputError; the staged output is then removed with the object.
// - On commit an existing target is renamed aside (`.<name>.o…`), the new output renamed into
//   place, and only then the old one removed; when the second rename fails the old output is
//   restored. A file never replaces a directory, nor a directory a file.
// - Directories: on commit, text outputs inside (.json .md .html .csv .toml .gp .txt) that name
//   the staging directory (recorded inputs, plot scripts) are rewritten to name the target, so
//   that what they record is where the files end up.
// Names longer than NAME_MAX allows for the suffixes are shortened in the staging names, so
// that any legal file name can be written.
class StagedOutput {
 public:
  enum class Kind { file, directory };
  StagedOutput(std::filesystem::path target, Kind kind);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  const std::filesystem::path& path() const { return temp_; }  // write here (inside, for a directory)
  const std::filesystem::path& target() const { return target_; }
  void commit();

 private:
  std::filesystem::path target_;
  Kind kind_;
  OutputLock lock_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// A staged file: write path() (e.g. with write_bytes_checked), then commit().
class StagedFile : public StagedOutput {
 public:
  explicit StagedFile(std::filesystem::path target) : StagedOutput(std::move(target), Kind::file) {}
};

// A staged directory (created, with its parents): write inside path(), then commit().
class StagedDirectory : public StagedOutput {
 public:
  explicit StagedDirectory(std::filesystem::path target) : StagedOutput(std::move(target), Kind::directory) {}
};

namespace detail {
// The rename(2) the staging uses; tests replace it to inject a failure.
using RenameFunction = int (*)(const char* from, const char* to);
extern RenameFunction output_rename;
}  // namespace detail

}  // namespace photogonio
