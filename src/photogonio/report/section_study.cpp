// The lighting-subset study [PaperVI, Fig 7 and 9]: box-and-whisker plots of each metric per
// number of lights in the training subset, one box per model (and cost) side by side.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "photogonio/core/error.h"
#include "photogonio/fit/study.h"
#include "photogonio/report/html.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

namespace {

// The axis label of a study metric column (gnuplot enhanced text); `plain` without the markup.
std::string metric_label(const std::string& column, bool plain = false) {
  std::string lower = column;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  const bool test = lower.rfind("test_", 0) == 0;
  const std::string where = test ? " on the lights not trained on" : " on every usable sample";
  if (lower.find("err_p") != std::string::npos) return "ΔErr_p, mean over channels (%)" + where;
  if (lower.find("uv") != std::string::npos) return (plain ? "mean ΔE_u'v'" : "mean ΔE_{u'v'}") + where;
  if (lower.find("de00") != std::string::npos) return (plain ? "mean ΔE00" : "mean ΔE_{00}") + where;
  if (lower == "err") return "Err (1)" + where;
  return column;
}

std::vector<std::string> study_metrics(const CsvTable& t, const std::string& size_col) {
  std::vector<std::string> out;
  for (const char* m : {"delta_err_p_mean", "duv_mean", "test_delta_err_p_mean", "test_duv_mean"})
    if (t.has_column(m)) {
      const auto c = t.column_index(m);
      bool any = false;
      for (std::size_t r = 0; r < t.row_count() && !any; ++r) any = !t.text(r, c).empty();
      if (any) out.emplace_back(m);
    }
  if (!out.empty()) return out;
  for (const auto& h : t.header) {
    std::string lower = h;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    if (h != size_col && lower != "cost_value" &&
        (lower.find("err") != std::string::npos || lower.find("uv") != std::string::npos))
      out.push_back(h);
  }
  return out;
}

}  // namespace

std::string study_section(const RunData& run, PageCounters& page) {
  if (!run.study)
    return unavailable(
        "no lighting-subset study in the run directory (run `photogonio study` into DIR/study)");
  const auto& t = *run.study;
  const std::string size_col = t.has_column("subset_size") ? "subset_size" : "n_lights";
  const auto metrics = study_metrics(t, size_col);
  if (metrics.empty()) return unavailable("the study CSV has no ΔErr_p / ΔE_u'v' columns");
  const auto sc = t.column_index(size_col);
  // A series is a model, with the cost (and optimizer) when the study varied them.
  std::set<std::string> costs, optimizers, models, subsets;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    if (t.has_column("cost")) costs.insert(t.text(r, t.column_index("cost")));
    if (t.has_column("optimizer")) optimizers.insert(t.text(r, t.column_index("optimizer")));
    if (t.has_column("model")) models.insert(t.text(r, t.column_index("model")));
    if (t.has_column("subset")) subsets.insert(t.text(r, t.column_index("subset")));
  }
  auto series_of = [&](std::size_t r) {
    std::string s = t.has_column("model") ? t.text(r, t.column_index("model")) : "all";
    if (costs.size() > 1) s += ", cost " + t.text(r, t.column_index("cost"));
    if (optimizers.size() > 1) s += ", " + t.text(r, t.column_index("optimizer"));
    return s;
  };
  int max_size = 0;
  for (std::size_t r = 0; r < t.row_count(); ++r) try {
      max_size = std::max(max_size, static_cast<int>(std::lround(t.number(r, sc))));
    } catch (const InputError&) {
    }
  std::string body = paragraph(
      "Every non-empty subset of the capture's lights (" + std::to_string(subsets.size()) + " subsets of " +
      std::to_string(max_size) + " lights) was used to train each model" +
      (costs.size() > 1 ? " with each cost" : "") + " (" + std::to_string(t.row_count()) +
      " fits), and each fit evaluated. The boxes show, per number of lights in the training subset, the "
      "quartiles of the metric over the subsets of that size, the whiskers the most extreme values within "
      "1.5 IQR, the points the outliers; models side by side (Paper VI Fig 7 and 9).");
  std::map<std::string, std::map<int, double>> median_err;  // series → size → median of the first metric
  for (const auto& metric : metrics) {
    const auto mc = t.column_index(metric);
    std::map<std::string, std::map<int, std::vector<double>>> values;
    double lo = INFINITY, hi = 0.0;
    for (std::size_t r = 0; r < t.row_count(); ++r) {
      double size = 0.0, value = 0.0;
      try {
        size = t.number(r, sc);
        value = t.number(r, mc);
      } catch (const InputError&) {
        continue;
      }
      values[series_of(r)][static_cast<int>(std::lround(size))].push_back(value);
      lo = std::min(lo, value);
      hi = std::max(hi, value);
    }
    if (values.empty()) continue;
    const std::size_t ns = values.size();
    const double slot = 0.8 / static_cast<double>(ns), width = 0.85 * slot;
    Plot p;
    p.width_px = 1150;
    p.height_px = 480;
    std::ostringstream cmd;
    cmd << "plot ";
    int k = 0;
    for (const auto& [series, by_size] : values) {
      std::ostringstream box, out;
      const double off = (k - 0.5 * (static_cast<double>(ns) - 1.0)) * slot;
      for (const auto& [size, v] : by_size) {
        const auto b = fit::box_stats(v);
        const double x = size + off;
        box << x << " " << b.whisker_low << " " << b.q1 << " " << b.median << " " << b.q3 << " "
            << b.whisker_high << " " << width << "\n";
        for (double o : b.outliers) out << x << " " << o << "\n";
        if (metric == metrics.front()) median_err[series][size] = b.median;
      }
      const std::string bf = "box" + std::to_string(k) + ".dat", of = "out" + std::to_string(k) + ".dat";
      p.data[bf] = box.str();
      p.data[of] = out.str().empty() ? "nan nan\n" : out.str();
      cmd << (k ? ", " : "") << "'" << bf << "' using 1:3:2:6:5:7 with candlesticks whiskerbars 0.5 lt "
          << k + 1 << " fs solid 0.35 border lt " << k + 1 << " title " << gp_quote(series) << ", '" << bf
          << "' using 1:4:4:4:4:7 with candlesticks lt " << k + 1 << " lw 3 notitle, '" << of
          << "' using 1:2 with points pt 6 ps 0.5 lt " << k + 1 << " notitle";
      ++k;
    }
    std::ostringstream s;
    s << "set xlabel 'number of lights in the training subset'\nset ylabel "
      << "\"" << metric_label(metric) << "\"\nset xrange [0.4:" << max_size + 0.6
      << "]\nset xtics 1\nset mxtics 1\nset grid noxtics ytics\n";
    if (lo > 0.0 && hi / lo > 30.0) s << "set logscale y\nset format y '10^{%L}'\n";
    p.script = s.str() + cmd.str() + "\n";
    body += plot_figure(
        p, "Study: " + metric_label(metric, true) + " per number of training lights, per model", page);
  }
  if (!median_err.empty()) {
    std::vector<std::string> head{"model (median of " + metrics.front() + ")"};
    for (int n = 1; n <= max_size; ++n) head.push_back(std::to_string(n) + (n == 1 ? " light" : " lights"));
    std::vector<std::vector<std::string>> rows;
    for (const auto& [series, by_size] : median_err) {
      std::vector<std::string> row{series};
      for (int n = 1; n <= max_size; ++n) row.push_back(by_size.count(n) ? fmt(by_size.at(n), 3) : "–");
      rows.push_back(row);
    }
    body += html_table(head, rows);
  }
  return body;
}

}  // namespace photogonio::report
