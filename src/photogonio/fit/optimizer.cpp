#include "photogonio/fit/optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include <Eigen/Cholesky>
#include <nlopt.hpp>
#include <stdexcept>

#include "photogonio/core/error.h"
#include "photogonio/core/plugin.h"
#include "photogonio/fit/evolve_table.h"

namespace photogonio::fit {

namespace {

constexpr double kFailedCost = 1e300;

// Counts evaluations, keeps the best point and the convergence trace.
class Tracker {
 public:
  Tracker(const Objective& f, std::size_t dim) : f_(f), best_x_(dim) {}
  double operator()(const double* x) {
    double v = f_(x);
    if (!std::isfinite(v)) v = kFailedCost;
    ++evaluations_;
    if (v < best_) {
      const bool record = trace_.size() < 400 || v < 0.999 * best_;
      best_ = v;
      std::copy(x, x + best_x_.size(), best_x_.begin());
      if (record) trace_.push_back({stage_, evaluations_, v});
    }
    return v;
  }
  void stage(const std::string& s) {
    stage_ = s;
    if (std::isfinite(best_)) trace_.push_back({s, evaluations_, best_});
  }
  double best() const { return best_; }
  const std::vector<double>& best_x() const { return best_x_; }
  long long evaluations() const { return evaluations_; }
  std::vector<TracePoint>& trace() { return trace_; }

 private:
  const Objective& f_;
  std::vector<double> best_x_;
  double best_ = std::numeric_limits<double>::infinity();
  long long evaluations_ = 0;
  std::string stage_;
  std::vector<TracePoint> trace_;
};

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free methods only
  return (*static_cast<Tracker*>(data))(x);
}

// One local run from x (in place); returns the best value found.
void run_local(nlopt::algorithm alg, Tracker& t, const std::vector<double>& lo, const std::vector<double>& hi,
               std::vector<double> x, const OptimizerOptions& o, double step_fraction) {
  const auto n = static_cast<unsigned>(x.size());
  if (n == 0) return;
  if (alg == nlopt::LN_BOBYQA && n < 2) alg = nlopt::LN_NELDERMEAD;
  nlopt::opt opt(alg, n);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(nlopt_objective, &t);
  opt.set_xtol_rel(o.xtol_rel);
  opt.set_ftol_rel(o.ftol_rel);
  opt.set_maxeval(o.max_evaluations > 0 ? o.max_evaluations : static_cast<int>(400 * n + 2000));
  std::vector<double> step(n);
  for (unsigned k = 0; k < n; ++k) {
    x[k] = std::clamp(x[k], lo[k], hi[k]);
    // A step that stays inside the box (BOBYQA needs the initial trust region inside it).
    const double room = std::max(hi[k] - x[k], x[k] - lo[k]);
    step[k] =
        std::max(std::min(step_fraction * (hi[k] - lo[k]), 0.5 * room), 1e-12 * (hi[k] - lo[k]) + 1e-300);
  }
  opt.set_initial_step(step);
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // The best point so far is kept by the tracker.
  } catch (const nlopt::forced_stop&) {
  } catch (const std::invalid_argument&) {
  }
}

// Levenberg–Marquardt on Σ r² from the tracker's best point ([Marquardt1963]; the damping
// update of [Nielsen1999]), forward-difference Jacobian, steps projected onto the box. Residual
// evaluations count as cost evaluations; the end point is handed to the tracker.
void levenberg_marquardt(const Residuals& res, Tracker& t, std::vector<double> x,
                         const std::vector<double>& lo, const std::vector<double>& hi,
                         long long& extra_evaluations, int max_iterations = 400) {
  const std::size_t n = lo.size();
  Eigen::VectorXd r, rt;
  res(x.data(), r);
  ++extra_evaluations;
  if (!r.allFinite()) return;
  double ss = r.squaredNorm();
  double lambda = 1e-3;
  const auto m = r.size();
  Eigen::MatrixXd J(m, static_cast<Eigen::Index>(n));
  for (int iter = 0; iter < max_iterations && ss > 0.0; ++iter) {
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<double> xh = x;
      double h = 1e-7 * std::max(std::abs(x[k]), 1e-3 * (hi[k] - lo[k]));
      if (xh[k] + h > hi[k]) h = -h;
      xh[k] += h;
      res(xh.data(), rt);
      ++extra_evaluations;
      J.col(static_cast<Eigen::Index>(k)) = (rt - r) / h;
    }
    if (!J.allFinite()) return;
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd Ad = A;
      for (Eigen::Index k = 0; k < Ad.rows(); ++k) Ad(k, k) += lambda * std::max(A(k, k), 1e-300);
      const Eigen::VectorXd step = Ad.ldlt().solve(-g);
      std::vector<double> xn = x;
      for (std::size_t k = 0; k < n; ++k)
        xn[k] = std::clamp(x[k] + step(static_cast<Eigen::Index>(k)), lo[k], hi[k]);
      res(xn.data(), rt);
      ++extra_evaluations;
      const double ssn = rt.allFinite() ? rt.squaredNorm() : std::numeric_limits<double>::infinity();
      if (ssn < ss) {
        const double gain = (ss - ssn) / ss;
        x = xn;
        r = rt;
        ss = ssn;
        lambda = std::max(lambda / 3.0, 1e-12);
        improved = true;
        if (gain < 1e-14) iter = 1000;
      } else {
        lambda *= 4.0;
      }
    }
    if (!improved) break;
  }
  t(x.data());
}

// Local runs from the best point, first with 5 % steps then with smaller ones, until a run
// no longer improves the cost (a stalled trust region or a collapsed simplex restarts fresh);
// then one Nelder–Mead run with small steps.
void polish_until_stalled(nlopt::algorithm alg, Tracker& t, const std::vector<double>& lo,
                          const std::vector<double>& hi, const OptimizerOptions& o, const Residuals& res,
                          long long& extra_evaluations) {
  if (res) levenberg_marquardt(res, t, t.best_x(), lo, hi, extra_evaluations);
  double step = 0.05;
  for (int round = 0; round < 6; ++round) {
    const double before = t.best();
    run_local(alg, t, lo, hi, t.best_x(), o, step);
    step = std::max(step * 0.1, 1e-6);
    if (round > 0 && !(t.best() < before - 1e-12 * std::abs(before))) break;
  }
  run_local(nlopt::LN_NELDERMEAD, t, lo, hi, t.best_x(), o, 1e-3);
}

const detail::EvolveTable& evolve_plugin() {
  static const detail::EvolveTable* const t = [] {
    using Entry = const detail::EvolveTable* (*)();
    const auto entry = reinterpret_cast<Entry>(
        plugin_symbol("evolve", "the global optimisers ga, cmaes and de", detail::kEvolveTableSymbol));
    const detail::EvolveTable* loaded = entry();
    if (loaded == nullptr || loaded->version != detail::kEvolveTableVersion)
      throw std::runtime_error("the plugin libphotogonio_evolve.so belongs to another version of photogonio");
    return loaded;
  }();
  return *t;
}

// Runs a population-based algorithm (the evolve plugin); returns up to `candidates` good and
// mutually distinct members of the final population (best first; distinct = ≥ 5 % of the box
// apart in some coordinate).
std::vector<std::vector<double>> run_global(OptimizerKind kind, const std::shared_ptr<Tracker>& t,
                                            const std::vector<double>& lo, const std::vector<double>& hi,
                                            const std::vector<double>& x0, const OptimizerOptions& o,
                                            std::uint64_t seed, std::size_t candidates) {
  const auto d = static_cast<int>(lo.size());
  detail::EvolveRequest request;
  switch (kind) {
    case OptimizerKind::ga:
      request.algorithm = detail::EvolveAlgorithm::sga;
      break;
    case OptimizerKind::cmaes:
      request.algorithm = detail::EvolveAlgorithm::cmaes;
      break;
    case OptimizerKind::de:
      request.algorithm = detail::EvolveAlgorithm::de;
      break;
    default:
      throw std::logic_error("run_global: " + optimizer_name(kind) + " is not a population-based optimiser");
  }
  request.lower = lo;
  request.upper = hi;
  request.start = x0;
  request.population = o.population > 0 ? o.population : std::max(40, 10 * d);
  request.generations = o.generations > 0 ? o.generations : (kind == OptimizerKind::cmaes ? 100 : 150);
  request.seed = static_cast<unsigned>(seed ^ (seed >> 32));
  request.cost = [t](const double* x) { return (*t)(x); };
  const detail::EvolvedPopulation pop = evolve_plugin().evolve(request);
  const auto& xs = pop.x;
  const auto& fs = pop.cost;
  std::vector<std::size_t> order(xs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fs[a] < fs[b]; });
  std::vector<std::vector<double>> picked;
  for (std::size_t i : order) {
    if (picked.size() >= candidates) break;
    bool distinct = true;
    for (const auto& p : picked) {
      bool far = false;
      for (std::size_t k = 0; k < lo.size(); ++k)
        far = far || std::abs(xs[i][k] - p[k]) > 0.05 * (hi[k] - lo[k]);
      distinct = distinct && far;
    }
    if (distinct) picked.push_back(xs[i]);
  }
  return picked;
}

// Levenberg–Marquardt from each candidate (a few distinct basins of the final population), so
// that one global run explores more than its single best point.
void descend_candidates(const std::vector<std::vector<double>>& candidates, const Residuals& res, Tracker& t,
                        const std::vector<double>& lo, const std::vector<double>& hi, long long& extra) {
  if (!res) return;
  for (const auto& c : candidates) levenberg_marquardt(res, t, c, lo, hi, extra);
}

// auto with a scan axis: grid over the first axis, a short descent at each grid point with that
// coordinate held within half a step, then the full polish from the best `kScanSeeds` grid
// points (at least one step apart); the best of those.
OptimizeResult scan_then_polish(const Objective& f, const std::vector<double>& lower,
                                const std::vector<double>& upper, const std::vector<double>& x0,
                                const OptimizerOptions& o, const Residuals& residuals) {
  constexpr std::size_t kScanSeeds = 5;
  constexpr int kScanIterations = 20;
  const std::size_t d = lower.size();
  const auto axis = o.scan.front();
  const std::size_t j = axis.index;
  std::mt19937_64 rng(o.seed);
  const double offset = std::uniform_real_distribution<double>(0.0, axis.step)(rng);
  OptimizeResult r;
  long long extra = 0, offset_evals = 0;
  struct Point {
    double cost;
    std::vector<double> x;
  };
  std::vector<Point> grid;
  Tracker scan(f, d);
  scan.stage("scan");
  for (double v = lower[j] + offset; v <= upper[j]; v += axis.step) {
    std::vector<double> lo = lower, hi = upper, x = x0;
    lo[j] = std::max(lower[j], v - 0.5 * axis.step);
    hi[j] = std::min(upper[j], v + 0.5 * axis.step);
    x[j] = v;
    Tracker t(f, d);
    t(x.data());
    if (residuals)
      levenberg_marquardt(residuals, t, x, lo, hi, extra, kScanIterations);
    else
      run_local(nlopt::LN_BOBYQA, t, lo, hi, x, o, 0.1);
    offset_evals += t.evaluations();
    grid.push_back({t.best(), t.best_x()});
    scan(t.best_x().data());
  }
  for (auto p : scan.trace()) r.trace.push_back(p);
  offset_evals += scan.evaluations();
  std::sort(grid.begin(), grid.end(), [](const Point& a, const Point& b) { return a.cost < b.cost; });
  std::vector<std::vector<double>> seeds;
  for (const auto& p : grid) {
    if (seeds.size() >= kScanSeeds) break;
    bool distinct = true;
    for (const auto& s : seeds) distinct = distinct && std::abs(s[j] - p.x[j]) >= axis.step;
    if (distinct) seeds.push_back(p.x);
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    Tracker t(f, d);
    t.stage("levenberg-marquardt");
    t(seeds[k].data());
    t.stage("bobyqa");
    polish_until_stalled(nlopt::LN_BOBYQA, t, lower, upper, o, residuals, extra);
    for (auto p : t.trace()) {
      p.evaluations += offset_evals;
      p.stage = "seed " + std::to_string(k + 1) + ": " + p.stage;
      r.trace.push_back(p);
    }
    offset_evals += t.evaluations();
    if (t.best() < best) {
      best = t.best();
      r.x = t.best_x();
    }
  }
  // The best point's equivalents (a film's mirror solution), each polished in full.
  std::size_t alternatives = 0;
  if (o.equivalents && !r.x.empty()) {
    for (auto alt : o.equivalents(r.x)) {
      for (std::size_t k = 0; k < d; ++k) alt[k] = std::clamp(alt[k], lower[k], upper[k]);
      Tracker t(f, d);
      t.stage("equivalent");
      t(alt.data());
      polish_until_stalled(nlopt::LN_BOBYQA, t, lower, upper, o, residuals, extra);
      for (auto p : t.trace()) {
        p.evaluations += offset_evals;
        r.trace.push_back(p);
      }
      offset_evals += t.evaluations();
      ++alternatives;
      if (t.best() < best) {
        best = t.best();
        r.x = t.best_x();
      }
    }
  }
  r.cost = best;
  r.evaluations = offset_evals + extra;
  r.stages = "auto(scan " + std::to_string(grid.size()) + " points+" + std::to_string(seeds.size()) +
             "x levenberg-marquardt+bobyqa+nelder-mead" +
             (alternatives ? "+" + std::to_string(alternatives) + " equivalent" : std::string()) + ")";
  return r;
}

nlopt::algorithm polish_algorithm(const std::string& name) {
  if (name == "nelder-mead") return nlopt::LN_NELDERMEAD;
  return nlopt::LN_BOBYQA;
}

}  // namespace

OptimizerKind parse_optimizer(const std::string& name, const std::string& source) {
  return parse_enum<OptimizerKind>(name, source);
}

std::string optimizer_name(OptimizerKind kind) { return std::string(enum_name(kind)); }

const std::vector<std::string>& optimizer_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& e : kOptimizerNames) v.emplace_back(e.name);
    return v;
  }();
  return names;
}

nlohmann::json optimizer_options_json(const OptimizerOptions& o) {
  nlohmann::json j{{"optimizer", optimizer_name(o.kind)},
                   {"seed", o.seed},
                   {"population", o.population},
                   {"generations", o.generations},
                   {"max_evaluations", o.max_evaluations},
                   {"xtol_rel", o.xtol_rel},
                   {"ftol_rel", o.ftol_rel},
                   {"restarts", o.restarts},
                   {"random_start", o.random_start},
                   {"polish", o.polish},
                   {"auto_runs", o.auto_runs}};
  if (!o.scan.empty()) {
    j["scan"] = nlohmann::json::array();
    for (const auto& a : o.scan) j["scan"].push_back({{"index", a.index}, {"step", a.step}});
  }
  return j;
}

OptimizeResult minimize(const Objective& f, const std::vector<double>& lower,
                        const std::vector<double>& upper, const std::vector<double>& x0_in,
                        const OptimizerOptions& o, const Residuals& residuals) {
  const std::size_t d = lower.size();
  if (upper.size() != d || x0_in.size() != d) throw ComputeError("minimize: bounds and start differ in size");
  for (std::size_t k = 0; k < d; ++k)
    if (!(lower[k] < upper[k]))
      throw ComputeError("minimize: empty bound interval for parameter " + std::to_string(k));
  auto tracker = std::make_shared<Tracker>(f, d);
  std::vector<double> x0 = x0_in;
  for (std::size_t k = 0; k < d; ++k) x0[k] = std::clamp(x0[k], lower[k], upper[k]);
  OptimizeResult r;
  if (d == 0) {
    r.cost = (*tracker)(x0.data());
    r.evaluations = 1;
    r.stages = "none";
    return r;
  }
  long long extra = 0;  // residual evaluations of Levenberg–Marquardt
  auto polish = [&](const std::string& name) {
    if (name == "none") return;
    tracker->stage(name);
    polish_until_stalled(polish_algorithm(name), *tracker, lower, upper, o, residuals, extra);
  };
  switch (o.kind) {
    case OptimizerKind::nelder_mead: {
      if (o.random_start) {
        std::mt19937_64 rng(o.seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (std::size_t k = 0; k < d; ++k) x0[k] = lower[k] + u(rng) * (upper[k] - lower[k]);
      }
      tracker->stage("nelder-mead");
      run_local(nlopt::LN_NELDERMEAD, *tracker, lower, upper, x0, o, 0.1);
      for (int i = 0; i < o.restarts; ++i) {
        tracker->stage("nelder-mead restart");
        run_local(nlopt::LN_NELDERMEAD, *tracker, lower, upper, tracker->best_x(), o, 0.1);
      }
      r.stages = "nelder-mead" + (o.restarts > 0 ? "x" + std::to_string(o.restarts + 1) : std::string());
      break;
    }
    case OptimizerKind::bobyqa: {
      tracker->stage("bobyqa");
      run_local(nlopt::LN_BOBYQA, *tracker, lower, upper, x0, o, 0.1);
      r.stages = "bobyqa";
      break;
    }
    case OptimizerKind::ga:
    case OptimizerKind::cmaes:
    case OptimizerKind::de: {
      tracker->stage(optimizer_name(o.kind));
      const auto cands = run_global(o.kind, tracker, lower, upper, x0, o, o.seed, 4);
      tracker->stage("levenberg-marquardt");
      descend_candidates(cands, residuals, *tracker, lower, upper, extra);
      polish(o.polish);
      r.stages = optimizer_name(o.kind) + (o.polish == "none" ? "" : "+" + o.polish);
      break;
    }
    case OptimizerKind::auto_: {
      if (!o.scan.empty()) return scan_then_polish(f, lower, upper, x0, o, residuals);
      // Independent genetic-algorithm runs; Levenberg–Marquardt from six distinct good members
      // of each final population, then BOBYQA and a short Nelder–Mead run; the best of all.
      const int runs = std::max(1, o.auto_runs);
      std::vector<double> best_x;
      double best = std::numeric_limits<double>::infinity();
      long long offset = 0;
      for (int run = 0; run < runs; ++run) {
        auto t = std::make_shared<Tracker>(f, d);
        t->stage("ga");
        const auto cands = run_global(OptimizerKind::ga, t, lower, upper, x0, o,
                                      o.seed + 7919u * static_cast<std::uint64_t>(run), 6);
        t->stage("levenberg-marquardt");
        descend_candidates(cands, residuals, *t, lower, upper, extra);
        t->stage("bobyqa");
        polish_until_stalled(nlopt::LN_BOBYQA, *t, lower, upper, o, residuals, extra);
        for (auto p : t->trace()) {
          p.evaluations += offset;
          p.stage = "run " + std::to_string(run + 1) + ": " + p.stage;
          r.trace.push_back(p);
        }
        offset += t->evaluations();
        if (t->best() < best) {
          best = t->best();
          best_x = t->best_x();
        }
      }
      r.evaluations = offset + extra;
      r.x = best_x;
      r.cost = best;
      r.stages = "auto(" + std::to_string(runs) + "x ga+levenberg-marquardt+bobyqa+nelder-mead)";
      return r;
    }
  }
  r.x = tracker->best_x();
  r.cost = tracker->best();
  r.evaluations = tracker->evaluations() + extra;
  r.trace = std::move(tracker->trace());
  return r;
}

}  // namespace photogonio::fit
