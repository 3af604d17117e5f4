#include <gtest/gtest.h>

#include <fstream>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "support/test_support.h"

namespace photogonio {
namespace {

TEST(Csv, ParsesCommentsHeaderAndNumbers) {
  const auto t =
      parse_csv("# quantity: brdf\nwavelength_nm,a\n# mid comment\n400,0.5\n410,+1e-3\n", "mem.csv");
  ASSERT_EQ(t.row_count(), 2u);
  EXPECT_EQ(t.header[1], "a");
  EXPECT_DOUBLE_EQ(t.number(1, "a"), 1e-3);
  EXPECT_EQ(t.comment_value("quantity"), "brdf");
  EXPECT_EQ(t.row_line[1], 5);
}

TEST(Csv, ErrorsNameFileLineAndField) {
  const auto t = parse_csv("x,y\n1,2\n3,nan\n", "bad.csv");
  try {
    t.number(1, "y");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.csv:3: field 'y': 'nan' is not a finite number");
  }
  EXPECT_THROW(parse_csv("x,y\n1\n", "ragged.csv"), InputError);
  EXPECT_THROW(t.column_index("z"), InputError);
  EXPECT_THROW(read_csv("/nonexistent/file.csv"), InputError);
}

TEST(Csv, NumbersRoundTrip) {
  for (double v : {0.1, 1.0 / 3.0, 6.02214076e23, -2.5e-300}) {
    const auto t = parse_csv("v\n" + format_number(v) + "\n", "rt");
    EXPECT_EQ(t.number(0, 0), v);
  }
}

TEST(Output, RefusesExistingUnlessForcedAndNeverAnInput) {
  const auto dir = test::temp_dir("output");
  const auto file = dir / "a.csv";
  write_text_atomic(file, "x\n1\n");
  EXPECT_THROW(check_output_path(file, {}), InputError);
  OutputPolicy forced;
  forced.force = true;
  EXPECT_NO_THROW(check_output_path(file, forced));
  forced.inputs = {file};
  EXPECT_THROW(check_output_path(file, forced), InputError);
  EXPECT_THROW(check_output_path(dir / "missing" / "b.csv", {}), InputError);
}

TEST(Output, StagedDirectoryLeavesNothingWhenNotCommitted) {
  const auto dir = test::temp_dir("staged");
  {
    StagedDirectory staged(dir / "result");
    std::ofstream(staged.path() / "half.txt") << "half";
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "result"));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  {
    StagedDirectory staged(dir / "result");
    std::ofstream(staged.path() / "whole.txt") << "whole";
    staged.commit();
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "result" / "whole.txt"));
}

TEST(Output, CommittedTextOutputsNameTheTargetNotTheStagingDirectory) {
  const auto dir = test::temp_dir("staged_relocate");
  const std::filesystem::path target = dir / "run";
  std::string staged_path;
  {
    StagedDirectory staged(target);
    staged_path = staged.path().string();
    std::filesystem::create_directories(staged.path() / "plots");
    std::ofstream(staged.path() / "fit.json")
        << "{\"input\": \"" << (staged.path() / "samples.csv").string() << "\"}";
    std::ofstream(staged.path() / "plots" / "a.gp")
        << "plot '" << (staged.path() / "plots" / "a.dat").string() << "'";
    std::ofstream(staged.path() / "image.png") << staged_path;  // not a text output: left alone
    staged.commit();
  }
  EXPECT_EQ(test::read_text(target / "fit.json"),
            "{\"input\": \"" + (target / "samples.csv").string() + "\"}");
  EXPECT_EQ(test::read_text(target / "plots" / "a.gp"),
            "plot '" + (target / "plots" / "a.dat").string() + "'");
  EXPECT_EQ(test::read_text(target / "image.png"), staged_path);
}

}  // namespace
}  // namespace photogonio
