#pragma once
// Output files that are never half-written and never overwrite what a user gave silently:
// everything is written to a temporary name beside the target, then renamed.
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

// Throws InputError when `out` may not be written under the policy.
void check_output_path(const std::filesystem::path& out, const OutputPolicy& policy);

// Writes text (or bytes) to `out` through a temporary file and a rename.
void write_text_atomic(const std::filesystem::path& out, const std::string& text);

// A temporary file beside `target` that becomes `target` on commit() and is removed if the
// object is destroyed first (an exception, a failed step).
class StagedFile {
 public:
  explicit StagedFile(std::filesystem::path target);
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  const std::filesystem::path& path() const { return temp_; }  // write here
  const std::filesystem::path& target() const { return target_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// A directory built under a temporary name and renamed onto `target` on commit(); an existing
// target (allowed by the policy) is replaced only at commit. Removed if never committed.
// On commit, text outputs inside (.json .md .html .csv .toml .gp .txt) that name the staging
// directory (recorded inputs, plot scripts) are rewritten to name the target, so that what
// they record is where the files end up.
class StagedDirectory {
 public:
  explicit StagedDirectory(std::filesystem::path target);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  const std::filesystem::path& path() const { return temp_; }  // write inside here
  const std::filesystem::path& target() const { return target_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

}  // namespace photogonio
