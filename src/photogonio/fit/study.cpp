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

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "photogonio/brdf/registry.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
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
  for (const auto& p : r.parameters) params += (params.empty() ? "" : ";") + p.label + "=" + csv_number(p.value);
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

StudyResult run_study(const measure::SampleTable& table, const StudyOptions& o, const fs::path& dir,
                      bool force, const nlohmann::json& provenance) {
  StudyResult res;
  res.results_csv = dir / "results.csv";
  res.summary_csv = dir / "summary.csv";
  res.config_json = dir / "study.json";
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
  const auto cols = header(table.channels);

  // One study at a time in `dir`: a second one fails instead of interleaving its lines.
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path());
  const OutputLock lock(dir);
  // Resume, or refuse a different study.
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir)) throw InputError(dir.string() + ": exists and is not a directory");
    const bool has_config = fs::exists(res.config_json);
    bool same = false;
    nlohmann::json old_config;
    if (has_config) {
      old_config = read_json_file(res.config_json)["config"];
      same = old_config == config;
    }
    if (!same) {
      if (!force && has_config && old_config.is_object()) {
        nlohmann::json old_options = old_config, options = config;
        old_options.erase("samples_content_hash");
        options.erase("samples_content_hash");
        if (old_options == options) {
          const auto old_hash = old_config.value("samples_content_hash", std::string("not recorded"));
          throw InputError(dir.string() +
                           ": holds this study of a different SampleTable (its table's content "
                           "hash is " +
                           old_hash + ", this table's " + table_hash +
                           "); use --force to start over on this table, or another --out");
        }
      }
      if (!force && (has_config || !fs::is_empty(dir)))
        throw InputError(dir.string() + ": holds " + (has_config ? "a different study" : "other files") +
                         " (use --force to start this study afresh)");
      fs::remove(res.results_csv);
      fs::remove(res.summary_csv);
    }
  } else {
    fs::create_directories(dir);
  }
  write_json_atomic(res.config_json, {{"config", config}, {"provenance", provenance}});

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

  // Finished jobs: complete lines of results.csv (a line cut by an interruption is dropped).
  std::set<std::string> done;
  std::vector<std::string> kept_lines;
  if (fs::exists(res.results_csv)) {
    std::ifstream in(res.results_csv);
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
      if (first) {
        first = false;
        if (split(line, ',') != cols) throw InputError(res.results_csv.string() + ": unexpected header");
        continue;
      }
      if (in.eof()) break;  // no newline: a partial line
      if (split(line, ',').size() == cols.size()) {
        done.insert(split(line, ',')[0]);
        kept_lines.push_back(line);
      }
    }
  }
  {
    // Rewrite without partial lines, then append.
    std::string text = join(cols, ",") + "\n";
    for (const auto& l : kept_lines) text += l + "\n";
    write_text_atomic(res.results_csv, text);
  }
  std::vector<const Job*> pending;
  for (const auto& j : jobs)
    if (!done.count(j.key)) pending.push_back(&j);
  res.done_before = jobs.size() - pending.size();
  res.run_now = pending.size();

  std::ofstream out(res.results_csv, std::ios::app);
  if (!out) throw InputError(res.results_csv.string(), 0, "", "cannot open the file to append to it");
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
      if (!out) throw InputError(res.results_csv.string(), 0, "", "write failed (disk full?)");
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mu);
      if (first_error.empty()) first_error = j.key + ": " + e.what();
    }
    const std::size_t n = ++finished;
    if (!o.quiet) {
      std::lock_guard<std::mutex> lock(mu);
      progress_bar(n, jobs.size(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  });
  out.close();
  if (!o.quiet) std::fprintf(stderr, "\n");
  if (!out && first_error.empty())
    throw InputError(res.results_csv.string(), 0, "", "write failed (disk full?)");
  if (!first_error.empty()) throw ComputeError("study: a fit failed (" + first_error + ")");

  // Box-and-whisker statistics per model, cost, optimiser and subset size.
  const CsvTable t = read_csv(res.results_csv);
  std::vector<std::string> metrics{"delta_err_p_mean", "duv_mean", "de00_mean", "err"};
  for (const auto& c : table.channels) metrics.push_back("delta_err_p_" + c);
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
             std::to_string(b.n), csv_number(b.min), csv_number(b.q1), csv_number(b.median), csv_number(b.q3), csv_number(b.max),
             csv_number(b.whisker_low), csv_number(b.whisker_high), outl});
    }
  write_text_atomic(res.summary_csv, w.str());
  return res;
}

}  // namespace photogonio::fit
