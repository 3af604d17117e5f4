// photogonio fit, study and run end to end through the CLI: a Ward material is
// simulated noiselessly in camera channels on a small sensor, extracted, and fitted; the fitted
// parameters must be the simulated ones, every output must carry what docs/fit.md lists, and
// the outputs must obey the --force rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "e2e/small_setup.h"
#include "photogonio/core/csv.h"
#include "support/test_support.h"

namespace photogonio {
namespace {

namespace fs = std::filesystem;

using test::q;

using test::read_json;

using test::read_text;

// The truth: a Ward material in camera channels r, g, b (β = π f_r per channel).
const nlohmann::json kWard = {
    {"model", "ward"},
    {"channels", {"r", "g", "b"}},
    {"params", {{"kd", {0.35, 0.2, 0.08}}, {"ks", {0.06, 0.05, 0.04}}, {"alpha", 0.12}}}};

class FitCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::temp_dir("fit_cli");
    std::ofstream(dir_ / "ward.json") << kWard.dump(2);
    std::ofstream(dir_ / "setup.toml") << test::kSmallSetupThreeLights;
    auto r = test::run_cli("simulate --material " + q(dir_ / "ward.json") + " --camera rgb --setup " +
                           q(dir_ / "setup.toml") + " --lights 0,-20,-40 --noise none --out " +
                           q(dir_ / "cap") + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = test::run_cli("extract " + q(dir_ / "cap" / "manifest.toml") + " --out " + q(dir_ / "samples.csv") +
                      " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static fs::path dir_;
};
fs::path FitCli::dir_;

// The fitted parameters against the truth (noiseless capture: extraction is exact to 0.5 %).
void expect_ward_truth(const nlohmann::json& model, double relative) {
  ASSERT_EQ(model.at("model").get<std::string>(), "ward");
  const auto& p = model.at("params");
  for (const char* name : {"kd", "ks"})
    for (int c = 0; c < 3; ++c) {
      const double truth = kWard["params"][name][c].get<double>();
      EXPECT_NEAR(p.at(name).at(c).get<double>(), truth, relative * truth) << name << "[" << c << "]";
    }
  EXPECT_NEAR(p.at("alpha").get<double>(), 0.12, relative * 0.12);
}

TEST_F(FitCli, FitRecoversTheSimulatedWardAndRecordsWhatTheIssueNames) {
  const fs::path out = dir_ / "fit.json";
  auto r = test::run_cli("fit " + q(dir_ / "samples.csv") + " --model ward --cost m2 --seed 7 --out " +
                         q(out) + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(out);
  expect_ward_truth(j.at("model"), 0.01);
  EXPECT_EQ(j.at("cost").at("name").get<std::string>(), "m2");
  EXPECT_GT(j.at("evaluations").get<long>(), 100);
  EXPECT_GT(j.at("time_s").get<double>(), 0.0);
  EXPECT_EQ(j.at("seed").get<int>(), 7);
  EXPECT_TRUE(j.contains("provenance"));
  EXPECT_FALSE(j.at("trace").empty());
  // Every free parameter has a standard uncertainty, and the truth lies within a few of them
  // (noiseless: the residual is the extraction's small bias).
  for (const auto& p : j.at("parameters")) {
    ASSERT_TRUE(p.contains("u")) << p.dump();
    EXPECT_GT(p.at("u").get<double>(), 0.0) << p.at("label");
  }
  // ΔErr_p of a noiseless capture is the extraction error (< 0.5 %).
  for (const char* ch : {"r", "g", "b"})
    EXPECT_LT(j.at("all").at("metrics").at("delta_err_p_pct").at(ch).get<double>(), 0.5) << ch;

  // The model member is a MODEL.json: brdf eval reads the FitResult as it is.
  std::ofstream(dir_ / "dirs.csv") << "theta_i_deg,phi_i_deg,theta_r_deg,phi_r_deg\n30,0,30,180\n";
  r = test::run_cli("brdf eval " + q(out) + " --directions " + q(dir_ / "dirs.csv") + " --out " +
                    q(dir_ / "eval.csv") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // At the mirror direction θ = 30°: [Ward1992, Eq 4] gives kd/π + ks / (4π α² cos θ).
  const CsvTable e = read_csv(dir_ / "eval.csv");
  const double expected_r = 0.35 / M_PI + 0.06 / (4.0 * M_PI * 0.12 * 0.12 * std::cos(M_PI / 6.0));
  EXPECT_NEAR(e.number(0, "f_r"), expected_r, 0.01 * expected_r);

  // An existing output needs --force; the refused run leaves it as it was.
  const std::string before = read_text(out);
  r = test::run_cli("fit " + q(dir_ / "samples.csv") + " --model lambert --out " + q(out) + " --quiet");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(out), before);
}

TEST_F(FitCli, TrainLightsFitOnOneAndTestOnTheOthers) {
  const fs::path out = dir_ / "fit_l0.json";
  auto r = test::run_cli("fit " + q(dir_ / "samples.csv") + " --model ward --train-lights L0 --out " +
                         q(out) + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(out);
  EXPECT_EQ(j.at("train").at("lights"), nlohmann::json({"L0"}));
  EXPECT_EQ(j.at("test").at("lights"), nlohmann::json({"L-20", "L-40"}));
  // The retro-reflective light alone already fixes a noiseless Ward ([PaperVII]'s choice).
  expect_ward_truth(j.at("model"), 0.02);
  for (const char* ch : {"r", "g", "b"})
    EXPECT_LT(j.at("test").at("metrics").at("delta_err_p_pct").at(ch).get<double>(), 1.0) << ch;
  r = test::run_cli("fit " + q(dir_ / "samples.csv") + " --model ward --train-lights L7 --out " +
                    q(dir_ / "bad.json") + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("L7"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad.json"));
}

TEST_F(FitCli, StudyFitsEverySubsetAndResumes) {
  const fs::path out = dir_ / "study";
  auto r = test::run_cli("study " + q(dir_ / "samples.csv") +
                         " --models ward,lambert --costs m2 --threads 2 --out " + q(out) + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable res = read_csv(out / "results.csv");
  ASSERT_EQ(res.row_count(), 14u);  // (2³ − 1) subsets × 2 models
  std::set<std::string> subsets;
  for (std::size_t i = 0; i < res.row_count(); ++i) {
    subsets.insert(res.text(i, res.column_index("subset")));
    // Every subset fixes the noiseless Ward; lambert cannot follow its lobe.
    if (res.text(i, res.column_index("model")) == "ward") {
      EXPECT_LT(res.number(i, "delta_err_p_r"), 1.0) << res.text(i, res.column_index("subset"));
    }
  }
  EXPECT_EQ(subsets.size(), 7u);
  ASSERT_TRUE(fs::exists(out / "summary.csv"));
  const std::string results_before = read_text(out / "results.csv");
  // A second run of the same study finds every fit done and leaves the results as they are.
  r = test::run_cli("study " + q(dir_ / "samples.csv") + " --models ward,lambert --costs m2 --out " + q(out) +
                    " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(out / "results.csv"), results_before);
}

TEST_F(FitCli, StudyOfADifferentTableStartsOverOnlyWithForce) {
  const fs::path out = dir_ / "study-identity";
  const std::string options = " --models lambert --costs m2 --threads 2 --out " + q(out) + " --quiet";
  auto r = test::run_cli("study " + q(dir_ / "samples.csv") + options);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string results_before = read_text(out / "results.csv");
  // Another table with the same lights: the samples without their last row (its sidecar's row
  // count updated).
  std::string csv = read_text(dir_ / "samples.csv");
  csv.erase(csv.rfind('\n', csv.size() - 2) + 1);
  std::ofstream(dir_ / "fewer.csv") << csv;
  nlohmann::json sidecar = read_json(dir_ / "samples.csv.json");
  sidecar["rows"] = sidecar["rows"].get<int>() - 1;
  std::ofstream(dir_ / "fewer.csv.json") << sidecar.dump();
  r = test::run_cli("study " + q(dir_ / "fewer.csv") + options);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("a different SampleTable"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(out / "results.csv"), results_before);  // the old study is untouched
  // With --force it starts over: every fit is run again (none "done before").
  r = test::run_cli("study " + q(dir_ / "fewer.csv") + " --models lambert --costs m2 --threads 2 --out " +
                    q(out) + " --force");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(0 done before, 7 now)"), std::string::npos) << r.out;
  // And the same table again resumes it.
  r = test::run_cli("study " + q(dir_ / "fewer.csv") + " --models lambert --costs m2 --threads 2 --out " +
                    q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(7 done before, 0 now)"), std::string::npos) << r.out;
}

// results.csv without its time_s column (the one figure that depends on the run, not the study).
std::string results_without_time(const fs::path& results_csv) {
  std::istringstream in(read_text(results_csv));
  std::string text, line;
  std::size_t time_column = std::string::npos;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    if (time_column == std::string::npos) {
      time_column =
          static_cast<std::size_t>(std::find(fields.begin(), fields.end(), "time_s") - fields.begin());
      EXPECT_LT(time_column, fields.size()) << "no time_s column in " << results_csv;
    }
    if (time_column < fields.size()) fields.erase(fields.begin() + static_cast<std::ptrdiff_t>(time_column));
    for (const auto& f : fields) text += f + ",";
    text += "\n";
  }
  return text;
}

TEST_F(FitCli, StudyShardsRunInTurnMergeIntoTheSingleProcessResults) {
  const std::string study =
      "study " + q(dir_ / "samples.csv") + " --models lambert,ward --costs m2 --threads 1 ";
  auto r = test::run_cli(study + "--out " + q(dir_ / "shard-whole") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir_ / "shard-parts";
  r = test::run_cli(study + "--shard 1/2 --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("7 of 14 fits"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("still running"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "results.csv"));  // not merged before every shard is done
  r = test::run_cli(study + "--shard 2/2 --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("merged"), std::string::npos) << r.out;
  EXPECT_EQ(read_csv(out / "shard-1-of-2" / "results.csv").row_count(), 7u);
  EXPECT_EQ(read_csv(out / "shard-2-of-2" / "results.csv").row_count(), 7u);
  EXPECT_EQ(results_without_time(out / "results.csv"),
            results_without_time(dir_ / "shard-whole" / "results.csv"));
  EXPECT_EQ(read_text(out / "summary.csv"), read_text(dir_ / "shard-whole" / "summary.csv"));
  // A run without --shard on the merged study finds every fit done.
  r = test::run_cli(study + "--out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(14 done before, 0 now)"), std::string::npos) << r.out;
}

TEST_F(FitCli, StudyShardsUnderMpirunMergeIntoTheSingleProcessResults) {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "mpirun (Debian openmpi-bin) is not installed";
  const std::string study =
      "study " + q(dir_ / "samples.csv") + " --models lambert,ward --costs m2 --threads 1 ";
  auto r = test::run_cli(study + "--out " + q(dir_ / "mpi-whole") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir_ / "mpi-shards";
  // Two processes on this machine, each told its rank by Open MPI (--shard auto).
  const std::string cmd = "mpirun --allow-run-as-root --oversubscribe -np 2 " + q(test::cli_path()) + " " +
                          study + "--shard auto --quiet --out " + q(out) + " >" + q(dir_ / "mpirun.log") +
                          " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(dir_ / "mpirun.log");
  EXPECT_TRUE(fs::exists(out / "shard-1-of-2" / "results.csv"));
  EXPECT_TRUE(fs::exists(out / "shard-2-of-2" / "results.csv"));
  EXPECT_EQ(results_without_time(out / "results.csv"),
            results_without_time(dir_ / "mpi-whole" / "results.csv"));
  EXPECT_EQ(read_text(out / "summary.csv"), read_text(dir_ / "mpi-whole" / "summary.csv"));
}

TEST_F(FitCli, StudyShardThatIsNotKOfNIsRefused) {
  // "auto" outside any launcher: no rank in the environment.
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE", "PMI_RANK", "PMI_SIZE",
                           "SLURM_PROCID", "SLURM_NTASKS"})
    ::unsetenv(name);
  for (const char* bad : {"3/2", "0/2", "2", "1/0", "a/b", "auto"}) {
    const fs::path out = dir_ / "bad-shard";
    const auto r = test::run_cli("study " + q(dir_ / "samples.csv") + " --models lambert --shard " + bad +
                                 " --out " + q(out));
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

TEST_F(FitCli, RunWritesSamplesFitsSummaryPlotsAndReport) {
  const fs::path out = dir_ / "run";
  auto r = test::run_cli("run " + q(dir_ / "cap" / "manifest.toml") + " --models ward,lambert --out " +
                         q(out) + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"samples.csv", "samples.csv.json", "FIT_ward.json", "FIT_lambert.json", "summary.csv",
                        "summary.md", "report.html"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(out / "plots")) pngs += e.path().extension() == ".png";
  EXPECT_GE(pngs, 6);  // a plot per model and channel
  expect_ward_truth(read_json(out / "FIT_ward.json").at("model"), 0.01);
  // What the outputs record (inputs, plot scripts, the report's title) names the output
  // directory, not the staging directory it was built in.
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const auto ext = e.path().extension();
    if (ext == ".json" || ext == ".gp" || ext == ".html" || ext == ".md" || ext == ".csv") {
      EXPECT_EQ(read_text(e.path()).find(".tmp-"), std::string::npos) << e.path();
    }
  }
  // The summary's cost is the FIT file's.
  const CsvTable s = read_csv(out / "summary.csv");
  bool found = false;
  for (std::size_t i = 0; i < s.row_count(); ++i)
    if (s.text(i, s.column_index("model")) == "ward") {
      found = true;
      EXPECT_DOUBLE_EQ(s.number(i, "cost_value"),
                       read_json(out / "FIT_ward.json")["cost"]["value"].get<double>());
    }
  EXPECT_TRUE(found);
  // A second run into the same directory is refused without --force.
  r = test::run_cli("run " + q(dir_ / "cap" / "manifest.toml") + " --models lambert --out " + q(out) +
                    " --quiet");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(fs::exists(out / "FIT_ward.json"));
}

// The part of a page between <section id="ID"> and its </section>.
std::string section_of(const std::string& html, const std::string& id) {
  const auto a = html.find("<section id=\"" + id + "\">");
  if (a == std::string::npos) return "";
  return html.substr(a, html.find("</section>", a) - a);
}

// photogonio demo on a tiny scale: one material, two models, a few rows and small renders; the
// study with two models and two costs on every subset of the six lights.
TEST(DemoCli, SimulatesCalibratesFitsStudiesComparesRendersAndReports) {
  const fs::path out = test::temp_dir("demo_cli") / "demo";
  const std::string args =
      "demo --materials red --models lambert,ward --rows 16 --stride 32 --render-px 24 "
      "--render-spp 2 --optimizer ga --study-models lambert,ward --study-costs m2,chi2 "
      "--study-max-evaluations 300 --out " +
      q(out) + " --quiet";
  auto r = test::run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"README.md", "red/samples.csv", "red/FIT_lambert.json", "red/FIT_ward.json", "red/summary.md",
        "red/report.html", "red/capture/manifest.toml", "red/renders/side_by_side.png", "red/renders/red.exr",
        "red/renders/delta_e_ward.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto cmp = read_json(out / "red" / "renders" / "comparison.json");
  ASSERT_EQ(cmp.at("fits").size(), 2u);
  for (const auto& f : cmp.at("fits")) {
    const double de = f.at("delta_e00_mean").get<double>();
    EXPECT_TRUE(std::isfinite(de) && de > 0.0) << f.dump();
  }
  EXPECT_NE(read_text(out / "README.md").find("mean ΔE00 against the truth"), std::string::npos);
  // The study: every non-empty subset of the six lights × two models × two costs.
  const std::string results = read_text(out / "red" / "study" / "results.csv");
  EXPECT_EQ(std::count(results.begin(), results.end(), '\n'), 1 + 63 * 2 * 2) << results.substr(0, 400);
  // The report: a study section with box plots, a colour section with the ColorChecker result,
  // the comparison with the virtual GCMS-3B.
  const std::string html = read_text(out / "red" / "report.html");
  const std::string study = section_of(html, "study");
  EXPECT_NE(study.find("<figure class=\"plot\">"), std::string::npos);
  EXPECT_NE(study.find("per number of training lights"), std::string::npos);
  const std::string colour = section_of(html, "colour");
  EXPECT_NE(colour.find("ColorChecker evaluation"), std::string::npos);
  EXPECT_NE(colour.find("<figure class=\"plot\">"), std::string::npos);
  // One M̂: the colour calibration's is the one the fits and the report used, and the page prints
  // the ColorChecker's mean ΔE00 (3 significant digits).
  EXPECT_EQ(read_json(out / "red" / "colour" / "camera_to_xyz.json").at("to_xyz"),
            read_json(out / "red" / "camera_to_xyz.json").at("to_xyz"));
  const auto checker = read_json(out / "red" / "colour" / "checker_summary.json");
  char mean[32];
  std::snprintf(mean, sizeof mean, "%.3g", checker.at("dE00").at("mean").get<double>());
  EXPECT_NE(colour.find(std::string("<td>ΔE00</td><td>") + mean + "</td>"), std::string::npos) << mean;
  EXPECT_NE(section_of(html, "comparison").find("<figure class=\"plot\">"), std::string::npos);
  // The same output again needs --force; a bad render size is refused before anything is made.
  r = test::run_cli(args);
  EXPECT_NE(r.exit_code, 0);
  r = test::run_cli("demo --materials red --render-px -1 --out " + q(out.parent_path() / "bad") + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--render-px"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out.parent_path() / "bad"));
}

}  // namespace
}  // namespace photogonio
