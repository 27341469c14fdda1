#include "restart_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "nidplan/util/random.h"

namespace nidplan::tuning::detail {

RestartSearch::RestartSearch(const ScenarioEvaluation& evaluate, const TuningSettings& s,
                             const SearchBox& box, const Box& penalty_box,
                             util::TrialExecutor& executor, std::size_t restart)
    : s_(s),
      box_(box),
      penalty_box_(penalty_box),
      restart_(restart),
      runs_(evaluate, s, penalty_box, counts_, executor) {}

void RestartSearch::resume(const RestartState& state) {
  const auto n = box_.lower.size();
  if (s_.optimizer == OptimizerKind::Cma)
    search_.cma = std::make_unique<ElitistCmaEs>(
        ElitistCmaEs::restore(state.search, static_cast<int>(n), s_.lambda));
  else
    search_.mc = std::make_unique<MonteCarloSearch>(
        MonteCarloSearch::restore(state.search, box_.lower, box_.upper, s_.lambda));
  log_ = state.log;
  evals_ = state.evaluations;
  current_ = state.best;
  incumbent_ = state.incumbent;
  uncertain_ = state.uncertain;
}

RestartState RestartSearch::state() const {
  RestartState r;
  r.log = log_;
  r.best = current_;
  if (finished()) {
    r.phase = RestartState::Phase::Finished;
    return r;
  }
  r.phase = RestartState::Phase::Running;
  r.evaluations = evals_;
  r.search = search_.save();
  r.incumbent = incumbent_;
  r.uncertain = uncertain_;
  return r;
}

void RestartSearch::start() {
  const auto n = box_.lower.size();
  util::Rng rng(util::Rng::derive(s_.seed ^ 0x5EED, restart_));
  Eigen::VectorXd y0(n);
  for (Eigen::Index i = 0; i < n; ++i)
    y0[i] = rng.uniform(box_.lower[i], box_.upper[i]);
  const std::uint64_t search_seed = util::Rng::derive(s_.seed, 1000 + restart_);
  if (s_.optimizer == OptimizerKind::Cma) {
    const CandidateRuns::Scores first = runs_.score({y0}, restart_, 0, INFINITY);
    consider({y0}, first);
    incumbent_.add(first.sums[0], s_.scenarios, first.gammas[0]);
    evals_ = 1;
    const double width = (box_.upper - box_.lower).maxCoeff();
    search_.cma = std::make_unique<ElitistCmaEs>(y0, first.gammas[0], s_.sigma0 * width, s_.lambda,
                                                 search_seed);
    log_.push_back({restart_, evals_, current_.gamma, current_.measures.s});
  } else {
    search_.mc = std::make_unique<MonteCarloSearch>(box_.lower, box_.upper, s_.lambda, search_seed);
    evals_ = 0;
  }
}

void RestartSearch::generation() {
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
  log_.push_back({restart_, evals_, current_.gamma, current_.measures.s});
}

// Each offspring measured once, with capping (none, reevaluate, parent-mean).
void RestartSearch::measureOnce(const std::vector<Eigen::VectorXd>& ys) {
  if (commonSeeds(s_.noise_handling) && hasIncumbent())
    measureIncumbentAgain();
  // current.gamma is the parent's fitness (CMA: the best offspring replaces the parent when
  // not worse, and current when better, so their values stay equal) or the best so far (MC)
  const bool cap = s_.capping && hasIncumbent();
  const CandidateRuns::Scores scores =
      runs_.score(ys, restart_, evals_, cap ? current_.gamma : INFINITY);
  if (!pools(s_.noise_handling)) {
    consider(ys, scores);
    tellSearch(scores.gammas);
    return;
  }
  std::vector<Pool> pooled(ys.size());
  for (std::size_t c = 0; c < ys.size(); ++c)
    pooled[c].add(scores.sums[c], s_.scenarios, scores.gammas[c]);
  adopt(ys, pooled, scores.gammas);
}

// The incumbent on this generation's scenes (common random numbers), before its offspring:
// its gamma there (reevaluate) or over all its measurements (parent-mean) is what they must
// beat, and the best of the restart as now measured.
void RestartSearch::measureIncumbentAgain() {
  const Eigen::VectorXd incumbent = search_.incumbent();
  const CandidateRuns::Scores again =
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
double RestartSearch::fitness(const Pool& p, const Eigen::VectorXd& y) const {
  const double g = objectiveValue(s_.objective, p.mean(), s_.thresholds, s_.grasp, s_.constants) +
                   penalty_box_.penaltyOf(y);
  return std::isfinite(g) ? g : std::numeric_limits<double>::max();
}

// The search's incumbent gets its pooled fitness, and is the restart's best as now measured.
void RestartSearch::rescoreIncumbent() {
  const Eigen::VectorXd& y = search_.incumbent();
  const double f = fitness(incumbent_, y);
  search_.rescore(f);
  current_ = {penalty_box_.project(y), f, incumbent_.mean()};
}

// The search told the offspring's fitness; an offspring that became its incumbent brings its
// measurements along.
void RestartSearch::adopt(const std::vector<Eigen::VectorXd>& ys, const std::vector<Pool>& pooled,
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

void RestartSearch::tellSearch(std::vector<double> fitness_of) {
  fitness_of.resize(static_cast<std::size_t>(s_.lambda), INFINITY);
  search_.tell(fitness_of);
}

// UH-CMA-ES adapted to the elitist form (Hansen, Niederberger, Guzzella & Koumoutsakos, IEEE
// TEC 13(1), 2009, section III): every offspring measured `level` times and lambda_reev of
// them as often again, the parent as often as an offspring (its fitness the pool of all its
// measurements); the rank change s of the re-measured ones (rankChangeMeasure), smoothed,
// raises the measurements per candidate by alpha when above 0 and lowers them by
// alpha^(1/4) otherwise.
void RestartSearch::measureUncertain(const std::vector<Eigen::VectorXd>& ys) {
  const NoiseHandlingSettings& h = s_.handling;
  const std::size_t level = static_cast<std::size_t>(std::lround(uncertain_.level));
  const std::size_t again = std::min(
      ys.size(), std::max<std::size_t>(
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
  const CandidateRuns::Scores scores = runs_.score(jobs, restart_, evals_, INFINITY);
  std::vector<Pool> first(ys.size()), second(again);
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
  uncertain_.level = uncertain_.s > 0.0 ? std::min(uncertain_.level * h.alpha,
                                                   static_cast<double>(h.max_measurements))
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
void RestartSearch::race(const std::vector<Eigen::VectorXd>& ys) {
  const NoiseHandlingSettings& h = s_.handling;
  const std::size_t rounds = static_cast<std::size_t>(h.race_measurements);
  const std::size_t bounds = (ys.size() + 1) * rounds;
  std::vector<Pool> pooled(ys.size());
  std::vector<std::size_t> racing(ys.size());
  std::iota(racing.begin(), racing.end(), 0);
  double low = INFINITY, high = -INFINITY;
  for (std::size_t r = 0; r < rounds && !racing.empty(); ++r) {
    std::vector<Job> jobs;
    for (std::size_t c : racing)
      jobs.push_back({ys[c], r, r == 0});
    if (hasIncumbent())
      jobs.push_back({search_.incumbent(), r, false});
    const CandidateRuns::Scores scores = runs_.score(jobs, restart_, evals_, INFINITY);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      Pool& p = j < racing.size() ? pooled[racing[j]] : incumbent_;
      p.add(scores.sums[j], s_.scenarios, scores.gammas[j]);
      low = std::min(low, scores.gammas[j]);
      high = std::max(high, scores.gammas[j]);
    }
    if (!hasIncumbent() || !(high > low))
      break;  // nothing to race against, or nothing told apart by any measurement
    const double range = high - low;
    auto interval = [&](const Pool& p) {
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

void RestartSearch::consider(const std::vector<Eigen::VectorXd>& ys,
                             const CandidateRuns::Scores& scores) {
  for (std::size_t c = 0; c < ys.size(); ++c)
    if (current_.y.size() == 0 || scores.gammas[c] < current_.gamma)
      current_ = {penalty_box_.project(ys[c]), scores.gammas[c], scores.means[c]};
}

}  // namespace nidplan::tuning::detail
