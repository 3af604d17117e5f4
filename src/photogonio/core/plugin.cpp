#include "photogonio/core/plugin.h"

#include <dlfcn.h>

#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>

#include "photogonio/core/plugin_dirs.h"

namespace photogonio {

namespace fs = std::filesystem;

namespace {

// The directory of the file that holds this code: the executable when the library is linked
// statically into it, the shared object (e.g. the Python extension) otherwise.
fs::path holder_directory() {
  Dl_info info{};
  std::error_code ec;
  if (dladdr(reinterpret_cast<void*>(&plugin_directories), &info) != 0 && info.dli_fname != nullptr &&
      info.dli_fname[0] == '/') {
    const fs::path p = fs::canonical(info.dli_fname, ec);
    if (!ec) return p.parent_path();
  }
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  return ec ? fs::path{} : exe.parent_path();
}

struct Loaded {
  std::mutex mutex;
  std::map<std::string, void*> handles;
};

Loaded& loaded() {
  static Loaded l;
  return l;
}

}  // namespace

std::vector<fs::path> plugin_directories() {
  std::vector<fs::path> dirs;
  const auto add = [&dirs](const fs::path& d) {
    if (d.empty()) return;
    for (const auto& e : dirs)
      if (e == d) return;
    dirs.push_back(d);
  };
  if (const char* env = std::getenv("PHOTOGONIO_PLUGIN_DIR"); env != nullptr && env[0] != '\0') add(env);
  const fs::path holder = holder_directory();
  if (!holder.empty()) {
    add((holder / detail::kPluginDirFromBinDir).lexically_normal());
    add((holder.parent_path() / "lib" / "photogonio").lexically_normal());
  }
  add(detail::kInstalledPluginDir);
  add(detail::kBuildPluginDir);
  return dirs;
}

void* plugin_symbol(const std::string& name, const std::string& purpose, const char* symbol) {
  Loaded& l = loaded();
  const std::lock_guard<std::mutex> lock(l.mutex);
  void*& handle = l.handles[name];
  const std::string file = "libphotogonio_" + name + ".so";
  if (handle == nullptr) {
    std::string searched;
    for (const fs::path& dir : plugin_directories()) {
      const fs::path candidate = dir / file;
      std::error_code ec;
      if (!fs::is_regular_file(candidate, ec)) {
        searched += (searched.empty() ? "" : ", ") + dir.string();
        continue;
      }
      handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) {
        const char* why = dlerror();
        throw std::runtime_error("cannot load the plugin " + candidate.string() + " (" + purpose +
                                 "): " + (why != nullptr ? why : "unknown loader error"));
      }
      break;
    }
    if (handle == nullptr)
      throw std::runtime_error("the plugin " + file + " (" + purpose + ") is not installed: looked in " +
                               searched + "; reinstall photogonio or set PHOTOGONIO_PLUGIN_DIR");
  }
  dlerror();
  void* address = dlsym(handle, symbol);
  if (address == nullptr)
    throw std::runtime_error("the plugin " + file + " (" + purpose + ") has no symbol " + symbol +
                             ": it belongs to another version of photogonio");
  return address;
}

}  // namespace photogonio
