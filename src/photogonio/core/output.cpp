#include "photogonio/core/output.h"

#include <algorithm>
#include <atomic>
#include <fstream>
#include <iterator>
#include <random>

#include <unistd.h>

#include "photogonio/core/error.h"

namespace photogonio {

namespace fs = std::filesystem;

namespace {

fs::path temp_name_for(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  return dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                std::to_string(counter++));
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace

void check_output_path(const fs::path& out, const OutputPolicy& policy) {
  if (out.empty()) throw InputError("", 0, "--out", "no output path given");
  for (const auto& in : policy.inputs)
    if (!in.empty() && same_file(in, out))
      throw InputError(out.string(), 0, "--out", "is one of the inputs; refusing to overwrite it");
  std::error_code ec;
  if (fs::exists(out, ec) && !policy.force)
    throw InputError(out.string(), 0, "--out", "already exists; pass --force to replace it");
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
    throw InputError(out.string(), 0, "--out", "its directory '" + parent.string() + "' does not exist");
}

StagedFile::StagedFile(fs::path target) : target_(std::move(target)), temp_(temp_name_for(target_)) {}

StagedFile::~StagedFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void StagedFile::commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw InputError(target_.string(), 0, "", "cannot write the file: " + ec.message());
  committed_ = true;
}

void write_text_atomic(const fs::path& out, const std::string& text) {
  StagedFile staged(out);
  {
    std::ofstream f(staged.path(), std::ios::binary);
    if (!f) throw InputError(out.string(), 0, "", "cannot create the file");
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.flush();
    if (!f) throw InputError(out.string(), 0, "", "write failed (disk full?)");
  }
  staged.commit();
}

StagedDirectory::StagedDirectory(fs::path target)
    : target_(std::move(target)), temp_(temp_name_for(target_)) {
  fs::create_directories(temp_);
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

namespace {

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
    std::ofstream out(e.path(), std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw InputError(e.path().string() + ": cannot rewrite the staged file");
  }
}

}  // namespace

void StagedDirectory::commit() {
  std::error_code ec;
  relocate_text_files(temp_, temp_.string(), target_.string());
  if (fs::exists(target_, ec)) {
    if (!fs::is_directory(target_, ec))
      throw InputError(target_.string(), 0, "--out", "exists and is not a directory");
    fs::remove_all(target_, ec);
    if (ec) throw InputError(target_.string(), 0, "--out", "cannot replace the directory: " + ec.message());
  }
  fs::rename(temp_, target_, ec);
  if (ec) throw InputError(target_.string(), 0, "--out", "cannot create the directory: " + ec.message());
  committed_ = true;
}

}  // namespace photogonio
