// The demo job's checks of its options (jobs/demo.h): refused before anything is written.
#include <gtest/gtest.h>

#include <filesystem>

#include "photogonio/core/error.h"
#include "photogonio/jobs/demo.h"
#include "support/test_support.h"

namespace photogonio::jobs {
namespace {

std::string demo_error(const DemoOptions& o) {
  try {
    run_demo(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(Demo, RefusesBadOptionsAndWritesNothing) {
  DemoOptions o;
  o.out = test::temp_dir("demo_options") / "out";
  o.quiet = true;
  o.render_px = 4097;
  EXPECT_NE(demo_error(o).find("--render-px"), std::string::npos);
  o.render_px = 0;
  o.render_spp = 0;
  EXPECT_NE(demo_error(o).find("--render-spp"), std::string::npos);
  o.render_spp = 1;
  o.materials.clear();
  EXPECT_EQ(demo_error(o), "--materials: give at least one material");
  o.materials = {"red"};
  o.study_models.clear();
  EXPECT_NE(demo_error(o).find("--study-models"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(o.out));
}

}  // namespace
}  // namespace photogonio::jobs
