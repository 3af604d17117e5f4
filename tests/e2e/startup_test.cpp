// The command line starts without the shared libraries behind the plugins (core/plugin.h):
// OpenCV's imgcodecs and pagmo2 are loaded only by a command that needs them. The dynamic
// loader's own record of what it loads (LD_DEBUG=libs) is the witness.
#include <cstdlib>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace {

using namespace photogonio::test;
namespace fs = std::filesystem;

struct Launch {
  int exit_code;
  std::string loader_log;
};

Launch launch_logging_libraries(const std::string& args, const fs::path& dir) {
  const fs::path log = dir / "loader.log";
  const std::string cmd =
      "LD_DEBUG=libs '" + cli_path().string() + "' " + args + " >/dev/null 2>'" + log.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(log)};
}

// Whether the loader initialised a library whose file name contains `library`.
bool loaded(const Launch& l, const std::string& library) {
  std::istringstream lines(l.loader_log);
  for (std::string line; std::getline(lines, line);) {
    const auto at = line.find("calling init: ");
    if (at != std::string::npos && line.find(library, at) != std::string::npos) return true;
  }
  return false;
}

TEST(Startup, VersionLoadsNeitherTheImageCodecsNorPagmo) {
  const auto dir = temp_dir("startup_version");
  const Launch l = launch_logging_libraries("version", dir);
  ASSERT_EQ(l.exit_code, 0);
  // The witness works: the loader names what the CLI does link.
  ASSERT_TRUE(loaded(l, "libopencv_core.so")) << l.loader_log;
  EXPECT_FALSE(loaded(l, "libopencv_imgcodecs.so"));
  EXPECT_FALSE(loaded(l, "libgdal.so"));
  EXPECT_FALSE(loaded(l, "libpagmo.so"));
  EXPECT_FALSE(loaded(l, "libphotogonio_"));
}

TEST(Startup, AnImageOutputLoadsTheCodecPluginAndOnlyIt) {
  const auto dir = temp_dir("startup_render");
  write_text(dir / "lambert.json", R"({"model":"lambert","params":{"kd":[0.5,0.5,0.5]}})");
  const Launch l = launch_logging_libraries("render " + q(dir / "lambert.json") +
                                                " --light uniform --width 8 --height 8 --spp 1 --seed 1 "
                                                "--quiet --out " +
                                                q(dir / "a.png"),
                                            dir);
  ASSERT_EQ(l.exit_code, 0) << l.loader_log.substr(0, 2000);
  EXPECT_TRUE(fs::exists(dir / "a.png"));
  EXPECT_TRUE(loaded(l, "libphotogonio_codecs.so"));
  EXPECT_TRUE(loaded(l, "libopencv_imgcodecs.so"));
  EXPECT_FALSE(loaded(l, "libphotogonio_evolve.so"));
  EXPECT_FALSE(loaded(l, "libpagmo.so"));
}

}  // namespace
