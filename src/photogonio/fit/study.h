#pragma once
// The lighting-subset study ([PaperVI, Fig 7 and 9]): every non-empty combination of
// the capture's lights (2ⁿ − 1) × models × costs × optimisers × seeds, each a fit on that
// subset and an evaluation on every usable sample. Jobs run in parallel (TBB, all cores);
// each finished job is appended to DIR/results.csv at once, so an interrupted study resumes
// without redoing finished fits. DIR/summary.csv holds box-and-whisker statistics per subset
// size.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "photogonio/fit/fit.h"
#include "photogonio/fit/study_shard.h"

namespace photogonio::fit {

struct StudyOptions {
  std::vector<std::string> models{"abc"};
  std::vector<CostKind> costs{CostKind::m2};
  std::vector<OptimizerKind> optimizers{OptimizerKind::auto_};
  std::vector<std::uint64_t> seeds{1};
  std::vector<std::string> lights;  // empty: every light of the table
  FitOptions base;                  // matrix, constraints, include_flagged, optimiser settings
  bool quiet = false;               // no progress bar
  int threads = 0;                  // 0: all cores
  Shard shard;                      // this process's part of the job list (fit/study_shard.h)
};
nlohmann::json study_config_json(const StudyOptions& o);

// Every non-empty subset of `lights`, smallest first (then in binary order).
std::vector<std::vector<std::string>> light_subsets(const std::vector<std::string>& lights);

struct BoxStats {
  std::size_t n = 0;
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
  double whisker_low = 0, whisker_high = 0;  // most extreme values within 1.5 IQR of the box
  std::vector<double> outliers;              // beyond the whiskers
};
// Quartiles by linear interpolation between order statistics ([Hyndman1996], type 7).
BoxStats box_stats(std::vector<double> values);

struct StudyResult {
  std::size_t jobs = 0;         // the whole study's
  std::size_t shard_jobs = 0;   // this shard's (all of them without sharding)
  std::size_t done_before = 0;  // of this shard's, finished before this run
  std::size_t run_now = 0;
  bool merged = false;  // results.csv and summary.csv hold the whole study
  std::filesystem::path results_csv, summary_csv, config_json;
};

// Runs (or resumes) the study in `dir` (created when absent). A `dir` holding a different
// study is refused unless `force` (then its results are discarded). results.csv lists the
// jobs in the order of the job list. With a shard K/N (N > 1) the run does its share of the
// jobs in `dir`/shard-K-of-N/ and, when every shard's jobs are done, merges them into `dir`;
// a run without shards takes the finished jobs of `dir`'s shards of the same study as done.
StudyResult run_study(const measure::SampleTable& table, const StudyOptions& options,
                      const std::filesystem::path& dir, bool force, const nlohmann::json& provenance);

}  // namespace photogonio::fit
