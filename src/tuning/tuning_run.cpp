#include "nidplan/tuning/tuning_run.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "checkpoint_consistency.h"
#include "nidplan/tuning/elitist_cma_es.h"
#include "nidplan/tuning/monte_carlo_search.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/key_difference.h"
#include "nidplan/util/random.h"
#include "nidplan/util/thread_pool.h"

namespace nidplan::tuning {

namespace {

using nlohmann::json;

json toJson(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}
Eigen::VectorXd vectorFrom(const json& j) {
  const std::vector<double> v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
json toJson(const Measures& m) {
  return {m.d, m.c, m.m, m.l, m.i, m.g, m.s};
}
// The readers use at(): on a const json, operator[] with a missing key or index only asserts.
Measures measuresFrom(const json& j) {
  if (!j.is_array() || j.size() != 7)
    throw std::runtime_error("measures: expected 7 numbers");
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>(),
          j.at(3).get<double>(), j.at(4).get<double>(), j.at(5).get<double>(),
          j.at(6).get<double>()};
}
json toJson(const BestCandidate& b) {
  return {{"y", toJson(b.y)}, {"gamma", b.gamma}, {"measures", toJson(b.measures)}};
}
BestCandidate bestFrom(const json& j, Eigen::Index dimension) {
  BestCandidate b{vectorFrom(j.at("y")), j.at("gamma").get<double>(),
                  measuresFrom(j.at("measures"))};
  if (b.y.size() != dimension)
    throw std::runtime_error("a candidate of the wrong dimension");
  return b;
}

json settingsJson(const TuningSettings& s, const SearchBox& box) {
  json j = {{"optimizer", s.optimizer == OptimizerKind::Cma ? "cma" : "mc"},
            {"lambda", s.lambda},
            {"evaluations", s.evaluations},
            {"restarts", s.restarts},
            {"seed", s.seed},
            {"scenarios", s.scenarios},
            {"grasp", s.grasp},
            {"sigma0", s.sigma0},
            {"lower", toJson(box.lower)},
            {"upper", toJson(box.upper)}};
  // Absent when empty, so that a checkpoint written before the key existed by a run with
  // default trial settings still resumes.
  if (!s.evaluation_key.empty())
    j["evaluation"] = s.evaluation_key;
  return j;
}

// ": lambda 40 in the checkpoint, 20 now", or what tells the trials' keys apart; "" if the
// checkpoint's settings are not an object.
std::string settingsDifference(const json& was, const json& now) {
  if (!was.is_object())
    return "";
  auto text = [](const json& j, const char* name) {
    return j.contains(name) && j[name].is_string() ? j[name].get<std::string>() : std::string();
  };
  for (const auto& [name, value] : now.items())
    if (name != "evaluation" && (!was.contains(name) || was[name] != value))
      return ": " + name + " " + (was.contains(name) ? was[name].dump() : std::string("none")) +
             " in the checkpoint, " + value.dump() + " now";
  for (const auto& [name, value] : was.items())
    if (name != "evaluation" && !now.contains(name))
      return ": " + name + " " + value.dump() + " in the checkpoint, none now";
  const std::string keys = util::keyDifference(text(was, "evaluation"), text(now, "evaluation"));
  return keys.empty() ? "" : ": " + keys;
}

/// The optimiser of one restart, behind one face.
struct Search {
  std::unique_ptr<ElitistCmaEs> cma;
  std::unique_ptr<MonteCarloSearch> mc;
  const std::vector<Eigen::VectorXd>& ask() { return cma ? cma->ask() : mc->ask(); }
  void tell(const std::vector<double>& f) { cma ? cma->tell(f) : mc->tell(f); }
  std::string save() const { return cma ? cma->save() : mc->save(); }
};

}  // namespace

const BestCandidate& TuningResult::best() const {
  if (restarts.empty())
    throw std::logic_error("no finished restart");
  std::size_t b = 0;
  for (std::size_t i = 1; i < restarts.size(); ++i)
    if (restarts[i].gamma < restarts[b].gamma)
      b = i;
  return restarts[b];
}

namespace {

// The checkpoint of a run with these settings, read and checked.
json resumableCheckpoint(const TuningSettings& s, const SearchBox& box) {
  if (s.checkpoint.empty())
    throw util::InputError("--resume needs a checkpoint file");
  if (!std::filesystem::exists(s.checkpoint))
    throw util::InputError(util::SourceLocation{s.checkpoint, 0, 0},
                           "no checkpoint to resume (a run stopped before its first checkpoint "
                           "leaves none: start it again without --resume)");
  json cp;
  try {
    cp = json::parse(util::readFile(s.checkpoint));
  } catch (const json::exception& e) {
    throw util::InputError(util::SourceLocation{s.checkpoint, 0, 0},
                           std::string("not a checkpoint: ") + e.what());
  }
  if (!cp.is_object() || !cp.contains("version") || !cp["version"].is_number_integer())
    throw util::InputError(util::SourceLocation{s.checkpoint, 0, 0},
                           "not a checkpoint of nidplan tune");
  const json now = settingsJson(s, box);
  if (cp["version"].get<int>() != 1 || !cp.contains("settings") || cp["settings"] != now)
    throw util::InputError(util::SourceLocation{s.checkpoint, 0, 0},
                           "the checkpoint belongs to a run with other settings" +
                               settingsDifference(cp.value("settings", json()), now));
  return cp;
}

// What a checkpoint holds: the run so far and, mid-restart, the search and its best.
struct Resumed {
  std::vector<LogRow> log;
  std::vector<BestCandidate> restarts;
  std::size_t restart = 0, evals = 0;
  BestCandidate current;
  Search search;
};

// The checkpoint read whole and checked: its settings must be these, and its body what a run
// with them writes (so that a damaged one is refused before any trial).
Resumed resumedRun(const TuningSettings& s, const SearchBox& box) {
  const json cp = resumableCheckpoint(s, box);
  const auto n = box.lower.size();
  Resumed r;
  try {
    for (const auto& row : cp.at("log")) {
      if (!row.is_array() || row.size() != 4)
        throw std::runtime_error("a log row is not [restart, evaluation, gamma, s]");
      r.log.push_back({row.at(0).get<std::size_t>(), row.at(1).get<std::size_t>(),
                       row.at(2).get<double>(), row.at(3).get<double>()});
    }
    for (const auto& b : cp.at("restarts"))
      r.restarts.push_back(bestFrom(b, n));
    r.restart = cp.at("restart").get<std::size_t>();
    r.evals = cp.at("evaluations").get<std::size_t>();
    if (r.restart > s.restarts || r.evals > s.evaluations || r.restarts.size() != r.restart)
      throw std::runtime_error("restart or evaluation counts beyond the run's budget");
    if (cp.contains("current") != cp.contains("search"))
      throw std::runtime_error("a search without its current best, or a best without its search");
    std::optional<double> search_fitness;
    std::optional<std::size_t> generations;
    if (cp.contains("current"))
      r.current = bestFrom(cp.at("current"), n);
    if (cp.contains("search")) {
      const std::string state = cp.at("search").get<std::string>();
      // the settings matched, so the search must be this run's: its size, its lambda, its box
      // (compared by restore() before it allocates anything the state's sizes ask for)
      if (s.optimizer == OptimizerKind::Cma) {
        r.search.cma = std::make_unique<ElitistCmaEs>(
            ElitistCmaEs::restore(state, static_cast<int>(n), s.lambda));
        search_fitness = r.search.cma->parentFitness();
        generations = r.search.cma->generation();
      } else {
        r.search.mc = std::make_unique<MonteCarloSearch>(
            MonteCarloSearch::restore(state, box.lower, box.upper, s.lambda));
        if (!r.search.mc->hasBest())
          throw std::runtime_error("the Monte Carlo state has no best after a generation");
        search_fitness = r.search.mc->bestFitness();
      }
    }
    detail::checkConsistent(
        {r.log, r.restarts, r.restart, r.evals, cp.contains("current") ? &r.current : nullptr,
         search_fitness, generations},
        s, box);
  } catch (const util::InputError&) {
    throw;
  } catch (const std::exception& e) {  // right settings, but a damaged body
    throw util::InputError(util::SourceLocation{s.checkpoint, 0, 0},
                           std::string("damaged checkpoint: ") + e.what());
  }
  return r;
}

}  // namespace

void checkResumable(const TuningSettings& settings, const SearchBox& box) {
  resumedRun(settings, box);
}

TuningResult tune(const ScenarioEvaluation& evaluate, const SearchBox& box, const TuningSettings& s,
                  bool resume, const std::function<void(const TuningProgress&)>& progress) {
  const auto n = box.lower.size();
  if (n == 0 || box.upper.size() != n || (box.upper - box.lower).minCoeff() <= 0.0)
    throw util::InputError("the search box is empty");
  if (s.scenarios == 0)
    throw util::InputError("tuning needs at least one scenario");
  util::ThreadPool pool(s.threads);
  const Box penalty_box{box.lower, box.upper, s.box_penalty};

  TuningResult result;
  std::size_t restart = 0, evals = 0;
  std::vector<std::size_t> failures(s.scenarios, 0);  // per scenario, over this call's runs
  Search search;
  BestCandidate current;  // best of the running restart
  const json settings = settingsJson(s, box);

  if (resume) {
    Resumed r = resumedRun(s, box);
    result.log = std::move(r.log);
    result.restarts = std::move(r.restarts);
    restart = r.restart;
    evals = r.evals;
    current = std::move(r.current);
    search = std::move(r.search);
  }

  // gamma of candidates (evaluation numbers first, first + 1, ...); a NaN or an overflow counts
  // as the largest finite value, which no optimiser prefers and a checkpoint can hold (JSON has
  // no infinity). With no cap, all runs go to the pool at once. With a finite `cap`, adaptive
  // capping (Hutter, Hoos, Leyton-Brown & Stuetzle, ParamILS, JAIR 36, 2009): a candidate's
  // scenarios run one after another, and once those already run prove its gamma above the cap,
  // the rest are skipped and its gamma is given as that bound. The cap is the value the
  // optimiser compares candidates with (see the call), so it takes the same steps as with every
  // run made. The next run goes to the candidate least far along, so that the candidates finish
  // together; as one candidate's runs are one after another, a pool of more threads than
  // candidates is not filled.
  auto evaluateBatch = [&](const std::vector<Eigen::VectorXd>& ys, std::size_t first, double cap,
                           std::vector<double>& gammas, std::vector<Measures>& means) {
    const std::size_t k = s.scenarios, count = ys.size();
    const std::uint64_t stream = util::Rng::derive(s.seed, restart);
    auto run = [&](std::size_t c, std::size_t sc) {
      return evaluate(penalty_box.project(ys[c]), sc,
                      util::Rng::derive(stream, (first + c) * k + sc));
    };
    // The scenarios that failed most often so far come first: they raise the bound fastest.
    // Only how many runs are skipped depends on this order, not the result: a finished
    // candidate's mean adds its runs in scenario order, and the bound's own order is covered by
    // the margin below.
    std::vector<std::size_t> order(k);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return failures[a] > failures[b]; });
    std::vector<Measures> runs(count * k);
    std::vector<std::size_t> done(count, 0);
    std::vector<char> capped(count, 0);
    gammas.assign(count, 0.0);
    means.assign(count, Measures{});
    if (!std::isfinite(cap)) {
      pool.parallelFor(runs.size(), [&](std::size_t j) { runs[j] = run(j / k, j % k); });
      done.assign(count, k);
    } else {
      std::vector<Measures> sums(count);  // of the runs so far
      std::vector<char> running(count, 0);
      std::mutex mutex;
      pool.parallelFor(pool.size(), [&](std::size_t) {
        std::unique_lock<std::mutex> lock(mutex);
        for (;;) {
          std::size_t c = count;
          for (std::size_t i = 0; i < count; ++i)
            if (!running[i] && !capped[i] && done[i] < k && (c == count || done[i] < done[c]))
              c = i;
          if (c == count)
            return;  // what is left runs on other threads
          running[c] = 1;
          const std::size_t sc = order[done[c]];
          lock.unlock();
          const Measures b = run(c, sc);
          lock.lock();
          running[c] = 0;
          runs[c * k + sc] = b;
          add(sums[c], b);
          ++done[c];
          if (done[c] < k) {
            const double bound = gammaLowerBound(sums[c], done[c], k, s.thresholds, s.constants) +
                                 penalty_box.penaltyOf(ys[c]);
            // the margin covers pow(), which need not be correctly rounded, and the sum's order
            if (bound > cap + 1e-9 * std::fabs(cap)) {
              capped[c] = 1;
              gammas[c] = bound;
            }
          }
        }
      });
    }
    result.evaluations += count;
    for (std::size_t c = 0; c < count; ++c) {
      result.scenario_runs += done[c];
      for (std::size_t i = 0; i < done[c]; ++i)
        failures[order[i]] += runs[c * k + order[i]].s < 1.0;
      if (capped[c])
        continue;  // its means were not all measured; nothing reads them
      means[c] =
          mean(std::vector<Measures>(runs.begin() + static_cast<std::ptrdiff_t>(c * k),
                                     runs.begin() + static_cast<std::ptrdiff_t>((c + 1) * k)));
      const double g =
          gamma(means[c], s.thresholds, s.grasp, s.constants) + penalty_box.penaltyOf(ys[c]);
      gammas[c] = std::isfinite(g) ? g : std::numeric_limits<double>::max();
    }
  };
  auto consider = [&](const std::vector<Eigen::VectorXd>& ys, const std::vector<double>& g,
                      const std::vector<Measures>& m) {
    for (std::size_t c = 0; c < ys.size(); ++c)
      if (current.y.size() == 0 || g[c] < current.gamma)
        current = {penalty_box.project(ys[c]), g[c], m[c]};
  };
  auto checkpoint = [&](bool with_search) {
    if (s.checkpoint.empty())
      return;
    json cp = {
        {"version", 1}, {"settings", settings}, {"restart", restart}, {"evaluations", evals}};
    json log = json::array();
    for (const LogRow& r : result.log)
      log.push_back({r.restart, r.evaluation, r.best_gamma, r.best_success});
    cp["log"] = log;
    json done = json::array();
    for (const BestCandidate& b : result.restarts)
      done.push_back(toJson(b));
    cp["restarts"] = done;
    if (with_search) {
      cp["search"] = search.save();
      cp["current"] = toJson(current);
    }
    // the folder only now: a run stopped before its first checkpoint leaves no empty one
    const std::filesystem::path folder = std::filesystem::path(s.checkpoint).parent_path();
    if (!folder.empty())
      std::filesystem::create_directories(folder);
    util::writeFileAtomically(s.checkpoint, cp.dump());
  };

  std::size_t generations = 0;
  const double width = (box.upper - box.lower).maxCoeff();
  while (restart < s.restarts) {
    if (!search.cma && !search.mc) {
      // a fresh restart: the first parent uniform in the box (thesis chapter V)
      util::Rng rng(util::Rng::derive(s.seed ^ 0x5EED, restart));
      Eigen::VectorXd y0(n);
      for (Eigen::Index i = 0; i < n; ++i)
        y0[i] = rng.uniform(box.lower[i], box.upper[i]);
      std::vector<double> g;
      std::vector<Measures> m;
      current = BestCandidate{};
      if (s.optimizer == OptimizerKind::Cma) {
        evaluateBatch({y0}, 0, INFINITY, g, m);
        consider({y0}, g, m);
        evals = 1;
        search.cma = std::make_unique<ElitistCmaEs>(y0, g[0], s.sigma0 * width, s.lambda,
                                                    util::Rng::derive(s.seed, 1000 + restart));
      } else {
        search.mc = std::make_unique<MonteCarloSearch>(box.lower, box.upper, s.lambda,
                                                       util::Rng::derive(s.seed, 1000 + restart));
        evals = 0;
      }
      if (evals > 0)
        result.log.push_back({restart, evals, current.gamma, current.measures.s});
    }
    while (evals < s.evaluations) {
      if (s.stop_after_generations > 0 && generations >= s.stop_after_generations)
        return result;
      std::vector<Eigen::VectorXd> ys = search.ask();
      if (ys.size() > s.evaluations - evals) {
        // the last generation: the budget is exact, so the remaining candidates are not run;
        // the optimiser sees them as no better than its parent
        ys.resize(s.evaluations - evals);
      }
      std::vector<double> g;
      std::vector<Measures> m;
      // current.gamma is the parent's fitness (CMA: the best offspring replaces the parent
      // when not worse, and current when better, so their values stay equal) or the best so
      // far (MC)
      const bool cap = s.capping && current.y.size() > 0;
      evaluateBatch(ys, evals, cap ? current.gamma : INFINITY, g, m);
      consider(ys, g, m);
      std::vector<double> all = g;
      all.resize(static_cast<std::size_t>(s.lambda), INFINITY);
      search.tell(all);
      evals += ys.size();
      ++generations;
      result.log.push_back({restart, evals, current.gamma, current.measures.s});
      if (progress)
        progress({restart, evals, s.evaluations * s.restarts, current.gamma, current.measures.s});
      checkpoint(true);
    }
    result.restarts.push_back(current);
    search = Search{};
    ++restart;
    evals = 0;
    checkpoint(false);
  }
  result.finished = true;
  return result;
}

std::string logCsv(const TuningResult& r) {
  std::string out = "restart,evaluation,best_gamma,best_success\n";
  char line[128];
  for (const LogRow& row : r.log) {
    std::snprintf(line, sizeof line, "%zu,%zu,%.10g,%.6g\n", row.restart, row.evaluation,
                  row.best_gamma, row.best_success);
    out += line;
  }
  return out;
}

}  // namespace nidplan::tuning
