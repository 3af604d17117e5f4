#include "photogonio/fit/study.h"
#include "photogonio/core/terminal.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <memory>
#include <tuple>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "photogonio/brdf/registry.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/fit/study_shard.h"
#include "photogonio/measure/content_hash.h"

namespace photogonio::fit {

namespace fs = std::filesystem;

namespace {

struct Job {
  std::vector<std::string> subset;
  std::string model;
  CostKind cost;
  OptimizerKind optimizer;
  std::uint64_t seed;
  std::string key;
};

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::vector<std::string> header(const std::vector<std::string>& channels) {
  std::vector<std::string> h{"key",
                             "subset",
                             "subset_size",
                             "model",
                             "cost",
                             "optimizer",
                             "seed",
                             "cost_value",
                             "evaluations",
                             "time_s",
                             "train_samples",
                             "test_samples",
                             "delta_err_p_mean",
                             "err",
                             "duv_mean",
                             "de00_mean",
                             "test_delta_err_p_mean",
                             "test_duv_mean"};
  for (const auto& c : channels) h.push_back("delta_err_p_" + c);
  for (const auto& c : channels) h.push_back("rms_" + c);
  h.push_back("params");
  return h;
}

std::string csv_number(double v) { return std::isfinite(v) ? format_number(v) : ""; }

std::vector<std::string> result_row(const Job& j, const FitResult& r) {
  const auto& a = r.all;
  std::vector<std::string> row{j.key,
                               join(j.subset, "+"),
                               std::to_string(j.subset.size()),
                               j.model,
                               cost_name(j.cost),
                               optimizer_name(j.optimizer),
                               std::to_string(j.seed),
                               csv_number(r.cost_value),
                               std::to_string(r.optimization.evaluations),
                               csv_number(r.time_s),
                               std::to_string(r.train.samples),
                               std::to_string(r.test.samples),
                               csv_number(a.delta_err_p_mean),
                               csv_number(a.err),
                               a.colour ? csv_number(a.colour->duv_mean) : "",
                               a.colour ? csv_number(a.colour->de00_mean) : "",
                               r.test.samples ? csv_number(r.test.delta_err_p_mean) : "",
                               r.test.samples && r.test.colour ? csv_number(r.test.colour->duv_mean) : ""};
  for (double v : a.delta_err_p) row.push_back(csv_number(v));
  for (double v : a.rms) row.push_back(csv_number(v));
  std::string params;
  for (const auto& p : r.parameters)
    params += (params.empty() ? "" : ";") + p.label + "=" + csv_number(p.value);
  row.push_back(params);
  return row;
}

void progress_bar(std::size_t done, std::size_t total, double elapsed_s) {
  static const bool terminal = stderr_is_terminal();
  // Into a log: a line at every tenth of the study instead of redrawing in place.
  if (!terminal && done != total && (total < 10 || done % (total / 10) != 0)) return;
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  const double eta = done ? elapsed_s * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
  std::fprintf(stderr, "%sstudy [%s%s] %zu/%zu fits, %.0f s, ETA %.0f s %s", terminal ? "\r" : "",
               std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done, total,
               elapsed_s, eta, terminal ? "" : "\n");
  std::fflush(stderr);
}

}  // namespace

nlohmann::json study_config_json(const StudyOptions& o) {
  nlohmann::json costs = nlohmann::json::array(), opts = nlohmann::json::array();
  for (auto c : o.costs) costs.push_back(cost_name(c));
  for (auto k : o.optimizers) opts.push_back(optimizer_name(k));
  return {{"models", o.models}, {"costs", costs},     {"optimizers", opts},
          {"seeds", o.seeds},   {"lights", o.lights}, {"fit", fit_options_json(o.base)}};
}

std::vector<std::vector<std::string>> light_subsets(const std::vector<std::string>& lights) {
  const std::size_t n = lights.size();
  if (n > 20)
    throw InputError("study: " + std::to_string(n) + " lights give too many subsets (at most 20 lights)");
  std::vector<std::uint32_t> masks;
  for (std::uint32_t m = 1; m < (1u << n); ++m) masks.push_back(m);
  std::stable_sort(masks.begin(), masks.end(),
                   [](std::uint32_t a, std::uint32_t b) { return std::popcount(a) < std::popcount(b); });
  std::vector<std::vector<std::string>> out;
  for (auto m : masks) {
    std::vector<std::string> s;
    for (std::size_t k = 0; k < n; ++k)
      if (m & (1u << k)) s.push_back(lights[k]);
    out.push_back(s);
  }
  return out;
}

BoxStats box_stats(std::vector<double> v) {
  BoxStats b;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  b.n = v.size();
  if (v.empty()) return b;
  std::sort(v.begin(), v.end());
  const auto q = [&](double p) {  // [Hyndman1996] type 7
    const double h = (static_cast<double>(v.size()) - 1.0) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  b.min = v.front();
  b.max = v.back();
  b.q1 = q(0.25);
  b.median = q(0.5);
  b.q3 = q(0.75);
  const double iqr = b.q3 - b.q1;
  const double lo_fence = b.q1 - 1.5 * iqr, hi_fence = b.q3 + 1.5 * iqr;
  b.whisker_low = b.max;
  b.whisker_high = b.min;
  for (double x : v) {
    if (x < lo_fence || x > hi_fence) {
      b.outliers.push_back(x);
    } else {
      b.whisker_low = std::min(b.whisker_low, x);
      b.whisker_high = std::max(b.whisker_high, x);
    }
  }
  return b;
}

namespace {

// The finished rows of a results.csv by key (complete lines only: a line cut by an
// interruption is dropped); a missing file has none.
std::map<std::string, std::string> finished_rows(const fs::path& results_csv,
                                                 const std::vector<std::string>& cols) {
  std::map<std::string, std::string> rows;
  if (!fs::exists(results_csv)) return rows;
  std::ifstream in(results_csv);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) {
      first = false;
      if (split(line, ',') != cols) throw InputError(results_csv.string() + ": unexpected header");
      continue;
    }
    if (in.eof()) break;  // no newline: a partial line
    const auto fields = split(line, ',');
    if (fields.size() == cols.size()) rows.emplace(fields[0], line);
  }
  return rows;
}

// results.csv with the rows of `jobs` that `rows` holds, in the order of `jobs`.
std::string results_text(const std::vector<Job>& jobs, const std::map<std::string, std::string>& rows,
                         const std::vector<std::string>& cols) {
  std::string text = join(cols, ",") + "\n";
  for (const auto& j : jobs)
    if (const auto it = rows.find(j.key); it != rows.end()) text += it->second + "\n";
  return text;
}

// The study's identity without the shard that ran it.
nlohmann::json without_shard(nlohmann::json config) {
  if (config.is_object()) config.erase("shard");
  return config;
}

// The finished rows of every shard directory in `dir` that ran this study (`config`).
std::map<std::string, std::string> shard_rows(const fs::path& dir, const nlohmann::json& config,
                                              const std::vector<std::string>& cols) {
  std::map<std::string, std::string> rows;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return rows;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.rfind("shard-", 0) != 0) continue;
    const fs::path json = entry.path() / "study.json";
    if (!fs::exists(json)) continue;
    if (without_shard(read_json_file(json)["config"]) != config) continue;
    rows.merge(finished_rows(entry.path() / "results.csv", cols));
  }
  return rows;
}

// Box-and-whisker statistics per model, cost, optimiser and subset size of results.csv.
void write_summary(const fs::path& results_csv, const fs::path& summary_csv,
                   const std::vector<std::string>& channels) {
  const CsvTable t = read_csv(results_csv);
  std::vector<std::string> metrics{"delta_err_p_mean", "duv_mean", "de00_mean", "err"};
  for (const auto& c : channels) metrics.push_back("delta_err_p_" + c);
  std::map<std::tuple<std::string, std::string, std::string, int>, std::map<std::string, std::vector<double>>>
      groups;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const auto key =
        std::make_tuple(t.text(r, t.column_index("model")), t.text(r, t.column_index("cost")),
                        t.text(r, t.column_index("optimizer")), static_cast<int>(t.number(r, "subset_size")));
    for (const auto& m : metrics) {
      const auto& s = t.text(r, t.column_index(m));
      if (!s.empty()) groups[key][m].push_back(t.number(r, m));
    }
  }
  CsvWriter w({"model", "cost", "optimizer", "subset_size", "metric", "n", "min", "q1", "median", "q3", "max",
               "whisker_low", "whisker_high", "outliers"});
  w.comment(
      "photogonio study: box-and-whisker statistics over every subset of each size [PaperVI, Fig 7, 9]");
  w.comment("metrics evaluated on every usable sample; quartiles Hyndman-Fan type 7; whiskers 1.5 IQR");
  for (const auto& [key, ms] : groups)
    for (const auto& m : metrics) {
      if (!ms.count(m)) continue;
      const BoxStats b = box_stats(ms.at(m));
      std::string outl;
      for (double x : b.outliers) outl += (outl.empty() ? "" : ";") + csv_number(x);
      w.row({std::get<0>(key), std::get<1>(key), std::get<2>(key), std::to_string(std::get<3>(key)), m,
             std::to_string(b.n), csv_number(b.min), csv_number(b.q1), csv_number(b.median), csv_number(b.q3),
             csv_number(b.max), csv_number(b.whisker_low), csv_number(b.whisker_high), outl});
    }
  write_text_atomic(summary_csv, w.str());
}

// Whether `dir` holds anything but shard directories (and the hidden lock and staging entries
// of the runs writing there).
bool holds_other_than_shards(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (!(entry.is_directory() && name.rfind("shard-", 0) == 0)) return true;
  }
  return false;
}

bool has_shards(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_directory() && entry.path().filename().string().rfind("shard-", 0) == 0) return true;
  return false;
}

// The shards of one study merge one at a time: a blocking lock on `dir`/.shards.lock (a shard
// that finishes while another merges waits for it rather than failing).
class MergeLock {
 public:
  explicit MergeLock(const fs::path& dir) : path_(dir / ".shards.lock") {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(path_.string(), 0, "", "cannot create the file");
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) {
        ::close(fd_);
        throw InputError(path_.string(), 0, "", "cannot lock the file");
      }
  }
  ~MergeLock() { ::close(fd_); }
  MergeLock(const MergeLock&) = delete;
  MergeLock& operator=(const MergeLock&) = delete;

 private:
  fs::path path_;
  int fd_ = -1;
};

// Resume, or refuse a different study, in `work` (a study directory or a shard's).
void check_resumable(const fs::path& work, const nlohmann::json& config, bool force,
                     const std::string& table_hash, const fs::path& results_csv, const fs::path& summary_csv,
                     const fs::path& config_json) {
  if (!fs::exists(work)) {
    fs::create_directories(work);
    return;
  }
  if (!fs::is_directory(work)) throw InputError(work.string() + ": exists and is not a directory");
  const bool has_config = fs::exists(config_json);
  nlohmann::json old_config;
  bool same = false;
  if (has_config) {
    old_config = read_json_file(config_json)["config"];
    same = old_config == config;
  }
  if (same) return;
  if (!force && has_config && old_config.is_object()) {
    nlohmann::json old_options = old_config, options = config;
    old_options.erase("samples_content_hash");
    options.erase("samples_content_hash");
    if (old_options == options) {
      const auto old_hash = old_config.value("samples_content_hash", std::string("not recorded"));
      throw InputError(work.string() +
                       ": holds this study of a different SampleTable (its table's content "
                       "hash is " +
                       old_hash + ", this table's " + table_hash +
                       "); use --force to start over on this table, or another --out");
    }
  }
  if (!force && (has_config || holds_other_than_shards(work)))
    throw InputError(work.string() + ": holds " + (has_config ? "a different study" : "other files") +
                     " (use --force to start this study afresh)");
  fs::remove(results_csv);
  fs::remove(summary_csv);
}

}  // namespace

StudyResult run_study(const measure::SampleTable& table, const StudyOptions& o, const fs::path& dir,
                      bool force, const nlohmann::json& provenance) {
  const bool sharded = o.shard.count > 1;
  // A shard works in its own directory inside `dir`; the study's files are `dir`'s.
  const fs::path work = sharded ? dir / shard_directory_name(o.shard) : dir;
  StudyResult res;
  res.results_csv = dir / "results.csv";
  res.summary_csv = dir / "summary.csv";
  res.config_json = dir / "study.json";
  const fs::path work_results = work / "results.csv", work_summary = work / "summary.csv",
                 work_config = work / "study.json";
  const auto lights = o.lights.empty() ? table.light_ids() : o.lights;
  StudyOptions opts = o;
  opts.lights = lights;
  // Every model is known before any fit starts (an unknown name is bad input, not a failed fit).
  for (const auto& model : o.models)
    if (!brdf::find_model_info(model)) (void)brdf::make_model(nlohmann::json{{"model", model}}, "--models");
  nlohmann::json config = study_config_json(opts);
  // The study's identity: its options and its input (a different table is a different study).
  const std::string table_hash = measure::content_hash(table);
  config["samples_content_hash"] = table_hash;
  nlohmann::json work_config_json = config;
  if (sharded)
    work_config_json["shard"] = std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count);
  const auto cols = header(table.channels);

  std::vector<Job> jobs;
  for (const auto& subset : light_subsets(lights))
    for (const auto& model : o.models)
      for (auto cost : o.costs)
        for (auto opt : o.optimizers)
          for (auto seed : o.seeds) {
            Job j{subset, model, cost, opt, seed, ""};
            j.key = join(subset, "+") + "|" + model + "|" + cost_name(cost) + "|" + optimizer_name(opt) +
                    "|" + std::to_string(seed);
            jobs.push_back(j);
          }
  res.jobs = jobs.size();
  std::vector<Job> mine;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (in_shard(i, o.shard)) mine.push_back(jobs[i]);
  res.shard_jobs = mine.size();

  // One writer at a time in `work`: a second one fails instead of interleaving its lines.
  fs::create_directories(sharded ? dir : (dir.has_parent_path() ? dir.parent_path() : fs::path(".")));
  const OutputLock lock(work);
  if (sharded && fs::exists(res.config_json) &&
      without_shard(read_json_file(res.config_json)["config"]) != config && !force)
    throw InputError(dir.string() + ": holds a different study (use --force to start this study afresh)");
  check_resumable(work, work_config_json, force, table_hash, work_results, work_summary, work_config);
  write_json_atomic(work_config, {{"config", work_config_json}, {"provenance", provenance}});

  // Finished jobs: this directory's rows, and (for the whole study) those of its shards.
  std::unique_ptr<MergeLock> whole_study_lock;
  if (!sharded && has_shards(dir)) whole_study_lock = std::make_unique<MergeLock>(dir);
  std::map<std::string, std::string> rows = finished_rows(work_results, cols);
  if (!sharded) rows.merge(shard_rows(dir, config, cols));
  write_text_atomic(work_results, results_text(mine, rows, cols));
  std::vector<const Job*> pending;
  for (const auto& j : mine)
    if (!rows.count(j.key)) pending.push_back(&j);
  res.done_before = mine.size() - pending.size();
  res.run_now = pending.size();

  std::ofstream out(work_results, std::ios::app);
  if (!out) throw InputError(work_results.string(), 0, "", "cannot open the file to append to it");
  std::mutex mu;
  std::atomic<std::size_t> finished{res.done_before};
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(o.threads));
  std::string first_error;
  tbb::parallel_for(std::size_t{0}, pending.size(), [&](std::size_t i) {
    const Job& j = *pending[i];
    FitOptions fo = o.base;
    fo.model = j.model;
    if (fo.constraints.fixed.empty() && fo.constraints.tied.empty())
      fo.constraints = in_plane_constraints(fo.model);
    fo.cost = j.cost;
    fo.optimizer.kind = j.optimizer;
    fo.optimizer.seed = j.seed;
    fo.train_lights = j.subset;
    fo.uncertainty = false;
    try {
      const FitResult r = fit_samples(table, fo);
      const auto row = result_row(j, r);
      std::lock_guard<std::mutex> lock(mu);
      out << join(row, ",") << "\n";
      out.flush();
      if (!out) throw InputError(work_results.string(), 0, "", "write failed (disk full?)");
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mu);
      if (first_error.empty()) first_error = j.key + ": " + e.what();
    }
    const std::size_t n = ++finished;
    if (!o.quiet) {
      std::lock_guard<std::mutex> lock(mu);
      progress_bar(n, mine.size(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  });
  out.close();
  if (!o.quiet) std::fprintf(stderr, "\n");
  if (!out && first_error.empty())
    throw InputError(work_results.string(), 0, "", "write failed (disk full?)");
  if (!first_error.empty()) throw ComputeError("study: a fit failed (" + first_error + ")");

  // The rows in the order of the job list, whatever order the fits finished in.
  rows = finished_rows(work_results, cols);
  write_text_atomic(work_results, results_text(mine, rows, cols));
  if (!sharded) {
    write_summary(res.results_csv, res.summary_csv, table.channels);
    res.merged = true;
    return res;
  }
  // A shard: the last one to finish (every job of the study done in some shard) merges.
  const MergeLock merge_lock(dir);
  rows = shard_rows(dir, config, cols);
  for (const auto& j : jobs)
    if (!rows.count(j.key)) {
      res.merged = false;
      return res;
    }
  write_json_atomic(res.config_json, {{"config", config}, {"provenance", provenance}});
  write_text_atomic(res.results_csv, results_text(jobs, rows, cols));
  write_summary(res.results_csv, res.summary_csv, table.channels);
  res.merged = true;
  return res;
}

}  // namespace photogonio::fit
