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

#include "candidate_runs.h"
#include "checkpoint_consistency.h"
#include "checkpoint_file.h"
#include "measurement_pool.h"
#include "nidplan/tuning/elitist_cma_es.h"
#include "nidplan/tuning/monte_carlo_search.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/key_difference.h"
#include "nidplan/util/random.h"
#include "nidplan/util/stop_request.h"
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
json toJson(const detail::Pool& p) {
  return {{"sum", toJson(p.sum)},
          {"runs", p.runs},
          {"gamma_sum", p.gamma_sum},
          {"gamma_squares", p.gamma_squares},
          {"measurements", p.measurements}};
}
detail::Pool poolFrom(const json& j) {
  detail::Pool p{measuresFrom(j.at("sum")), j.at("runs").get<std::size_t>(),
                 j.at("gamma_sum").get<double>(), j.at("gamma_squares").get<double>(),
                 j.at("measurements").get<std::size_t>()};
  if (p.runs == 0 || p.measurements == 0)
    throw std::runtime_error("an incumbent without measurements");
  return p;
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
  // absent when off, as for checkpoints written before they existed
  if (s.noise_handling == NoiseHandling::Reevaluate)
    j["reevaluate"] = true;
  else if (s.noise_handling != NoiseHandling::None) {
    j["noise_handling"] = noiseHandlingName(s.noise_handling);
    NoiseHandlingSettings h = s.handling;
    for (const util::Parameter& p : h.parameters())
      j["noise_settings"][p.name] = p.value();
  }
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
  /// What the next candidates must beat: CMA's parent, MC's best so far.
  const Eigen::VectorXd& incumbent() const { return cma ? cma->parent() : mc->best(); }
  void rescore(double f) { cma ? cma->rescoreParent(f) : mc->rescoreBest(f); }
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

// The file tune() checkpoints to.
detail::CheckpointFile checkpointFile(const TuningSettings& s) {
  return {s.checkpoint, "tune", "a run stopped before its first checkpoint leaves none"};
}

// The checkpoint of a run with these settings, read and checked.
json resumableCheckpoint(const TuningSettings& s, const SearchBox& box) {
  if (s.checkpoint.empty())
    throw util::InputError("--resume needs a checkpoint file");
  const detail::CheckpointFile file = checkpointFile(s);
  const json cp = file.read();
  const json now = settingsJson(s, box);
  if (cp["version"].get<int>() != 1 || !cp.contains("settings") || cp["settings"] != now)
    throw file.error("the checkpoint belongs to a run with other settings" +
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
  detail::Pool incumbent;         // with a pooling noise handling
  detail::Uncertainty uncertain;  // UH-CMA-ES's state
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
      if (pools(s.noise_handling))
        r.incumbent = poolFrom(cp.at("incumbent"));
      if (s.noise_handling == NoiseHandling::UhCmaEs)
        r.uncertain = {cp.at("uncertainty").at("s").get<double>(),
                       cp.at("uncertainty").at("level").get<double>()};
    }
    detail::checkConsistent(
        {r.log, r.restarts, r.restart, r.evals, cp.contains("current") ? &r.current : nullptr,
         search_fitness, generations},
        s, box);
  } catch (const util::InputError&) {
    throw;
  } catch (const std::exception& e) {  // right settings, but a damaged body
    throw checkpointFile(s).error(std::string("damaged checkpoint: ") + e.what());
  }
  return r;
}

}  // namespace

void checkResumable(const TuningSettings& settings, const SearchBox& box) {
  resumedRun(settings, box);
}

namespace {

// A tuning run's restarts, generation by generation, with a checkpoint after each.
class TuningRun {
 public:
  TuningRun(const ScenarioEvaluation& evaluate, const SearchBox& box, const TuningSettings& s,
            const std::function<void(const TuningProgress&)>& progress)
      : box_(box),
        s_(s),
        progress_(progress),
        penalty_box_{box.lower, box.upper, s.box_penalty},
        settings_(settingsJson(s, box)),
        runs_(evaluate, s, penalty_box_, result_) {}

  void resumeFrom(Resumed r) {
    result_.log = std::move(r.log);
    result_.restarts = std::move(r.restarts);
    restart_ = r.restart;
    evals_ = r.evals;
    current_ = std::move(r.current);
    search_ = std::move(r.search);
    incumbent_ = r.incumbent;
    uncertain_ = r.uncertain;
  }

  TuningResult run() {
    std::size_t generations = 0;
    while (restart_ < s_.restarts) {
      if (!search_.cma && !search_.mc)
        startRestart();
      while (evals_ < s_.evaluations) {
        if (s_.stop_after_generations > 0 && generations >= s_.stop_after_generations)
          return result_;
        runGeneration();
        ++generations;
      }
      finishRestart();
    }
    result_.finished = true;
    return result_;
  }

 private:
  using Job = detail::CandidateRuns::Job;

  // A fresh restart: the first parent uniform in the box (thesis chapter V).
  void startRestart() {
    const auto n = box_.lower.size();
    util::Rng rng(util::Rng::derive(s_.seed ^ 0x5EED, restart_));
    Eigen::VectorXd y0(n);
    for (Eigen::Index i = 0; i < n; ++i)
      y0[i] = rng.uniform(box_.lower[i], box_.upper[i]);
    current_ = BestCandidate{};
    incumbent_ = detail::Pool{};
    uncertain_ = detail::Uncertainty{};
    const std::uint64_t search_seed = util::Rng::derive(s_.seed, 1000 + restart_);
    if (s_.optimizer == OptimizerKind::Cma) {
      const detail::CandidateRuns::Scores first = runs_.score({y0}, restart_, 0, INFINITY);
      consider({y0}, first);
      incumbent_.add(first.sums[0], s_.scenarios, first.gammas[0]);
      evals_ = 1;
      const double width = (box_.upper - box_.lower).maxCoeff();
      search_.cma = std::make_unique<ElitistCmaEs>(y0, first.gammas[0], s_.sigma0 * width,
                                                   s_.lambda, search_seed);
      result_.log.push_back({restart_, evals_, current_.gamma, current_.measures.s});
    } else {
      search_.mc =
          std::make_unique<MonteCarloSearch>(box_.lower, box_.upper, s_.lambda, search_seed);
      evals_ = 0;
    }
  }

  void runGeneration() {
    std::vector<Eigen::VectorXd> ys = search_.ask();
    // the last generation: the budget is exact, so the remaining candidates are not run; the
    // optimiser sees them as no better than its parent
    if (ys.size() > s_.evaluations - evals_)
      ys.resize(s_.evaluations - evals_);
    if (s_.noise_handling == NoiseHandling::UhCmaEs)
      measureUncertain(ys);
    else if (s_.noise_handling == NoiseHandling::Racing)
      race(ys);
    else
      measureOnce(ys);
    evals_ += ys.size();
    result_.log.push_back({restart_, evals_, current_.gamma, current_.measures.s});
    if (progress_)
      progress_(
          {restart_, evals_, s_.evaluations * s_.restarts, current_.gamma, current_.measures.s});
    writeCheckpoint(true);
  }

  bool hasIncumbent() const { return current_.y.size() > 0; }

  // Each offspring measured once, with capping (none, reevaluate, parent-mean).
  void measureOnce(const std::vector<Eigen::VectorXd>& ys) {
    if (commonSeeds(s_.noise_handling) && hasIncumbent())
      measureIncumbentAgain();
    // current.gamma is the parent's fitness (CMA: the best offspring replaces the parent when
    // not worse, and current when better, so their values stay equal) or the best so far (MC)
    const bool cap = s_.capping && hasIncumbent();
    const detail::CandidateRuns::Scores scores =
        runs_.score(ys, restart_, evals_, cap ? current_.gamma : INFINITY);
    if (!pools(s_.noise_handling)) {
      consider(ys, scores);
      tellSearch(scores.gammas);
      return;
    }
    std::vector<detail::Pool> pooled(ys.size());
    for (std::size_t c = 0; c < ys.size(); ++c)
      pooled[c].add(scores.sums[c], s_.scenarios, scores.gammas[c]);
    adopt(ys, pooled, scores.gammas);
  }

  // The incumbent on this generation's scenes (common random numbers), before its offspring:
  // its gamma there (reevaluate) or over all its measurements (parent-mean) is what they must
  // beat, and the best of the restart as now measured.
  void measureIncumbentAgain() {
    const Eigen::VectorXd incumbent = search_.incumbent();
    const detail::CandidateRuns::Scores again =
        runs_.score({incumbent}, restart_, evals_, INFINITY, /*counted=*/false);
    if (pools(s_.noise_handling)) {
      incumbent_.add(again.sums[0], s_.scenarios, again.gammas[0]);
      rescoreIncumbent();
      return;
    }
    search_.rescore(again.gammas[0]);
    current_ = {penalty_box_.project(incumbent), again.gammas[0], again.means[0]};
  }

  // A pool's fitness: gamma of its mean measures (eq. 4.11 over all its runs) and the box's
  // penalty, an overflow as the largest finite value.
  double fitness(const detail::Pool& p, const Eigen::VectorXd& y) const {
    const double g =
        gamma(p.mean(), s_.thresholds, s_.grasp, s_.constants) + penalty_box_.penaltyOf(y);
    return std::isfinite(g) ? g : std::numeric_limits<double>::max();
  }

  // The search's incumbent gets its pooled fitness, and is the restart's best as now measured.
  void rescoreIncumbent() {
    const Eigen::VectorXd& y = search_.incumbent();
    const double f = fitness(incumbent_, y);
    search_.rescore(f);
    current_ = {penalty_box_.project(y), f, incumbent_.mean()};
  }

  // The search told the offspring's fitness; an offspring that became its incumbent brings its
  // measurements along.
  void adopt(const std::vector<Eigen::VectorXd>& ys, const std::vector<detail::Pool>& pooled,
             const std::vector<double>& fitness_of) {
    const Eigen::VectorXd before = hasIncumbent() ? search_.incumbent() : Eigen::VectorXd();
    tellSearch(fitness_of);
    const Eigen::VectorXd& now = search_.incumbent();
    if (before.size() == 0 || now != before)
      for (std::size_t c = 0; c < ys.size(); ++c)
        if (ys[c] == now) {
          incumbent_ = pooled[c];
          break;
        }
    rescoreIncumbent();
  }

  void tellSearch(std::vector<double> fitness_of) {
    fitness_of.resize(static_cast<std::size_t>(s_.lambda), INFINITY);
    search_.tell(fitness_of);
  }

  // UH-CMA-ES adapted to the elitist form (Hansen, Niederberger, Guzzella & Koumoutsakos, IEEE
  // TEC 13(1), 2009, section III): every offspring measured `level` times and lambda_reev of
  // them as often again, the parent as often as an offspring (its fitness the pool of all its
  // measurements); the rank change s of the re-measured ones (rankChangeMeasure), smoothed,
  // raises the measurements per candidate by alpha when above 0 and lowers them by
  // alpha^(1/4) otherwise.
  void measureUncertain(const std::vector<Eigen::VectorXd>& ys) {
    const NoiseHandlingSettings& h = s_.handling;
    const std::size_t level = static_cast<std::size_t>(std::lround(uncertain_.level));
    const std::size_t again =
        std::min(ys.size(),
                 std::max<std::size_t>(
                     1, static_cast<std::size_t>(std::lround(h.reevaluated_fraction * ys.size()))));
    std::vector<Job> jobs;
    for (std::size_t c = 0; c < ys.size(); ++c)
      for (std::size_t r = 0; r < level; ++r)
        jobs.push_back({ys[c], r, r == 0});
    for (std::size_t c = 0; c < again; ++c)
      for (std::size_t r = level; r < 2 * level; ++r)
        jobs.push_back({ys[c], r, false});
    if (hasIncumbent())
      for (std::size_t r = 0; r < level; ++r)
        jobs.push_back({search_.incumbent(), r, false});
    const detail::CandidateRuns::Scores scores = runs_.score(jobs, restart_, evals_, INFINITY);
    std::vector<detail::Pool> first(ys.size()), second(again);
    std::size_t j = 0;
    for (std::size_t c = 0; c < ys.size(); ++c)
      for (std::size_t r = 0; r < level; ++r, ++j)
        first[c].add(scores.sums[j], s_.scenarios, scores.gammas[j]);
    for (std::size_t c = 0; c < again; ++c)
      for (std::size_t r = 0; r < level; ++r, ++j)
        second[c].add(scores.sums[j], s_.scenarios, scores.gammas[j]);
    for (; j < jobs.size(); ++j)
      incumbent_.add(scores.sums[j], s_.scenarios, scores.gammas[j]);
    std::vector<double> before, after, others;
    for (std::size_t c = 0; c < ys.size(); ++c)
      (c < again ? before : others).push_back(fitness(first[c], ys[c]));
    for (std::size_t c = 0; c < again; ++c)
      after.push_back(fitness(second[c], ys[c]));
    const double s = rankChangeMeasure(before, after, others, h.theta);
    uncertain_.s = (1.0 - h.smoothing) * uncertain_.s + h.smoothing * s;
    uncertain_.level =
        uncertain_.s > 0.0
            ? std::min(uncertain_.level * h.alpha, static_cast<double>(h.max_measurements))
            : std::max(uncertain_.level / std::pow(h.alpha, 0.25), 1.0);
    std::vector<double> fitness_of(ys.size());
    for (std::size_t c = 0; c < ys.size(); ++c) {
      if (c < again)
        first[c].add(second[c]);
      fitness_of[c] = fitness(first[c], ys[c]);
    }
    if (hasIncumbent())
      rescoreIncumbent();
    adopt(ys, first, fitness_of);
  }

  // Racing adapted to the elitist form (Heidrich-Meisner & Igel, ICML 2009, section 4): each
  // round measures the offspring still racing and the incumbent once more on the round's
  // common scenes; an offspring leaves the race once its confidence interval (raceRadius, over
  // the range of the generation's measurements) and the incumbent's are apart, or at
  // race_measurements. Its fitness is the pool of its measurements, the incumbent's of all
  // of its own.
  void race(const std::vector<Eigen::VectorXd>& ys) {
    const NoiseHandlingSettings& h = s_.handling;
    const std::size_t rounds = static_cast<std::size_t>(h.race_measurements);
    const std::size_t bounds = (ys.size() + 1) * rounds;
    std::vector<detail::Pool> pooled(ys.size());
    std::vector<std::size_t> racing(ys.size());
    std::iota(racing.begin(), racing.end(), 0);
    double low = INFINITY, high = -INFINITY;
    for (std::size_t r = 0; r < rounds && !racing.empty(); ++r) {
      std::vector<Job> jobs;
      for (std::size_t c : racing)
        jobs.push_back({ys[c], r, r == 0});
      if (hasIncumbent())
        jobs.push_back({search_.incumbent(), r, false});
      const detail::CandidateRuns::Scores scores = runs_.score(jobs, restart_, evals_, INFINITY);
      for (std::size_t j = 0; j < jobs.size(); ++j) {
        detail::Pool& p = j < racing.size() ? pooled[racing[j]] : incumbent_;
        p.add(scores.sums[j], s_.scenarios, scores.gammas[j]);
        low = std::min(low, scores.gammas[j]);
        high = std::max(high, scores.gammas[j]);
      }
      if (!hasIncumbent() || !(high > low))
        break;  // nothing to race against, or nothing told apart by any measurement
      const double range = high - low;
      auto interval = [&](const detail::Pool& p) {
        const double radius =
            raceRadius(h.bernstein, range, p.sdGamma(), p.measurements, h.race_delta, bounds);
        return std::pair<double, double>(p.meanGamma() - radius, p.meanGamma() + radius);
      };
      const auto parent = interval(incumbent_);
      std::vector<std::size_t> still;
      for (std::size_t c : racing) {
        const auto own = interval(pooled[c]);
        if (own.first <= parent.second && own.second >= parent.first)
          still.push_back(c);
      }
      racing = std::move(still);
    }
    std::vector<double> fitness_of(ys.size());
    for (std::size_t c = 0; c < ys.size(); ++c)
      fitness_of[c] = fitness(pooled[c], ys[c]);
    if (hasIncumbent())
      rescoreIncumbent();
    adopt(ys, pooled, fitness_of);
  }

  void finishRestart() {
    result_.restarts.push_back(current_);
    search_ = Search{};
    ++restart_;
    evals_ = 0;
    writeCheckpoint(false);
  }

  void consider(const std::vector<Eigen::VectorXd>& ys,
                const detail::CandidateRuns::Scores& scores) {
    for (std::size_t c = 0; c < ys.size(); ++c)
      if (current_.y.size() == 0 || scores.gammas[c] < current_.gamma)
        current_ = {penalty_box_.project(ys[c]), scores.gammas[c], scores.means[c]};
  }

  // Mid-restart, with the search and its best so far.
  void writeCheckpoint(bool with_search) const {
    if (s_.checkpoint.empty())
      return;
    json cp = {
        {"version", 1}, {"settings", settings_}, {"restart", restart_}, {"evaluations", evals_}};
    json log = json::array();
    for (const LogRow& r : result_.log)
      log.push_back({r.restart, r.evaluation, r.best_gamma, r.best_success});
    cp["log"] = log;
    json done = json::array();
    for (const BestCandidate& b : result_.restarts)
      done.push_back(toJson(b));
    cp["restarts"] = done;
    if (with_search) {
      cp["search"] = search_.save();
      cp["current"] = toJson(current_);
      if (pools(s_.noise_handling))
        cp["incumbent"] = toJson(incumbent_);
      if (s_.noise_handling == NoiseHandling::UhCmaEs)
        cp["uncertainty"] = {{"s", uncertain_.s}, {"level", uncertain_.level}};
    }
    checkpointFile(s_).write(cp);
    util::stopIfAsked(s_.checkpoint + " holds the run so far: the same command with --resume " +
                      "continues it");
  }

  const SearchBox& box_;
  const TuningSettings& s_;
  const std::function<void(const TuningProgress&)>& progress_;
  const Box penalty_box_;
  const json settings_;
  TuningResult result_;
  detail::CandidateRuns runs_;
  std::size_t restart_ = 0, evals_ = 0;
  Search search_;
  BestCandidate current_;          // best of the running restart
  detail::Pool incumbent_;         // the search's incumbent's measurements (pooling handlings)
  detail::Uncertainty uncertain_;  // UH-CMA-ES's, in this restart
};

}  // namespace

TuningResult tune(const ScenarioEvaluation& evaluate, const SearchBox& box, const TuningSettings& s,
                  bool resume, const std::function<void(const TuningProgress&)>& progress) {
  const auto n = box.lower.size();
  if (n == 0 || box.upper.size() != n || (box.upper - box.lower).minCoeff() <= 0.0)
    throw util::InputError("the search box is empty");
  if (s.scenarios == 0)
    throw util::InputError("tuning needs at least one scenario");
  TuningRun run(evaluate, box, s, progress);
  if (resume)
    run.resumeFrom(resumedRun(s, box));
  return run.run();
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
