// Where plugins are looked for, and the error for one that is not there (core/plugin.h).
#include "photogonio/core/plugin.h"

#include <cstdlib>
#include <stdexcept>

#include <gtest/gtest.h>

#include "photogonio/core/plugin_dirs.h"

namespace {

namespace fs = std::filesystem;

bool contains(const std::vector<fs::path>& dirs, const fs::path& d) {
  for (const auto& e : dirs)
    if (e == d) return true;
  return false;
}

TEST(Plugin, TheEnvironmentDirectoryComesFirstThenTheBuildTreeIsSearched) {
  ::setenv("PHOTOGONIO_PLUGIN_DIR", "/opt/elsewhere/plugins", 1);
  const auto dirs = photogonio::plugin_directories();
  ::unsetenv("PHOTOGONIO_PLUGIN_DIR");
  ASSERT_FALSE(dirs.empty());
  EXPECT_EQ(dirs.front(), fs::path("/opt/elsewhere/plugins"));
  EXPECT_TRUE(contains(dirs, photogonio::detail::kBuildPluginDir));
  EXPECT_TRUE(contains(dirs, photogonio::detail::kInstalledPluginDir));
  EXPECT_FALSE(contains(photogonio::plugin_directories(), "/opt/elsewhere/plugins"));
}

TEST(Plugin, AMissingPluginIsAnErrorNamingItsFileAndEveryDirectorySearched) {
  try {
    photogonio::plugin_symbol("no_such_plugin", "testing the loader", "entry");
    FAIL() << "a plugin that does not exist was loaded";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("libphotogonio_no_such_plugin.so"), std::string::npos) << what;
    EXPECT_NE(what.find("testing the loader"), std::string::npos) << what;
    for (const auto& d : photogonio::plugin_directories())
      EXPECT_NE(what.find(d.string()), std::string::npos) << d << " not named in: " << what;
  }
}

}  // namespace
