#include "checkpoint_consistency.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "nidplan/tuning/objective.h"

namespace nidplan::tuning::detail {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

// The evaluation counts of a whole restart's log rows, as tune() writes them: the CMA-ES's
// first parent, then a row per generation of lambda (the last one cut to the budget); Monte
// Carlo has no first parent.
std::vector<std::size_t> restartRows(const TuningSettings& s) {
  std::vector<std::size_t> rows;
  std::size_t e = 0;
  if (s.optimizer == OptimizerKind::Cma)
    rows.push_back(e = 1);
  const auto lambda = static_cast<std::size_t>(s.lambda);
  while (e < s.evaluations)
    rows.push_back(e = std::min(e + lambda, s.evaluations));
  return rows;
}

// A best candidate is the mean of scenario runs that each succeeded or not, and its gamma is
// the objective of those means plus the box's penalty, which is 0 inside the box.
void checkCandidate(const BestCandidate& b, const std::string& name, const TuningSettings& s,
                    const SearchBox& box) {
  const Measures& m = b.measures;
  for (double v : {m.d, m.c, m.m, m.l, m.i, m.g})
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::runtime_error(name + " has a measure " + number(v) +
                               " that is not finite and non-negative");
  const double k = static_cast<double>(s.scenarios);
  // pooled over several measurements, a success rate is a multiple of 1 / (its runs)
  const bool whole = pools(s.noise_handling) || std::fabs(m.s * k - std::round(m.s * k)) <= 1e-9;
  if (!(m.s >= 0.0 && m.s <= 1.0) || !whole)
    throw std::runtime_error(name + " has a success rate " + number(m.s) + " that " +
                             std::to_string(s.scenarios) + " scenarios cannot give");
  if (((b.y.array() < box.lower.array()) || (b.y.array() > box.upper.array())).any())
    throw std::runtime_error(name + " lies outside the search box");
  if (std::isnan(b.gamma) || b.gamma < 0.0)
    throw std::runtime_error(name + ".gamma " + number(b.gamma) + " is not a gamma (negative)");
  const double objective = objectiveValue(s.objective, m, s.thresholds, s.grasp, s.constants);
  if (!std::isfinite(objective) || b.gamma == std::numeric_limits<double>::max())
    return;  // the run stores an overflow as the largest finite value
  // the margin covers pow(), which need not round alike on another machine
  const double margin = 1e-9 * std::max(1.0, objective);
  const bool inside =
      ((b.y.array() > box.lower.array()) && (b.y.array() < box.upper.array())).all();
  if (b.gamma < objective - margin || (inside && b.gamma > objective + margin))
    throw std::runtime_error(name + ".gamma " + number(b.gamma) + " is not the " +
                             objectiveName(s.objective) + " of its " + "measures (" +
                             number(objective) + ")");
}

}  // namespace

void checkConsistent(const CheckpointBody& c, const TuningSettings& s, const SearchBox& box) {
  if (c.restart == s.restarts && c.current)
    throw std::runtime_error("a finished run with a running restart");
  if (!c.current && c.evaluations != 0)
    throw std::runtime_error(std::to_string(c.evaluations) +
                             " evaluations between restarts, where a run writes 0");
  const std::vector<std::size_t> whole = restartRows(s);
  // the rows a run with this restart and evaluation count has written
  std::vector<LogRow> expected;
  for (std::size_t r = c.first; r < c.restart; ++r)
    for (std::size_t e : whole)
      expected.push_back({r, e, 0.0, 0.0});
  if (c.current) {
    std::size_t rows = 0;
    while (rows < whole.size() && whole[rows] < c.evaluations)
      ++rows;
    // a checkpoint is written after a generation, so the running restart has had one
    const std::size_t first = s.optimizer == OptimizerKind::Cma ? 1 : 0;
    if (rows == whole.size() || whole[rows] != c.evaluations || rows < first)
      throw std::runtime_error(std::to_string(c.evaluations) +
                               " evaluations, a count no generation of lambda " +
                               std::to_string(s.lambda) + " ends at");
    for (std::size_t i = 0; i <= rows; ++i)
      expected.push_back({c.restart, whole[i], 0.0, 0.0});
  }
  if (c.log.size() != expected.size())
    throw std::runtime_error("the log has " + std::to_string(c.log.size()) + " rows, where " +
                             std::to_string(c.restart - c.first) + " finished restarts and " +
                             std::to_string(c.evaluations) + " evaluations write " +
                             std::to_string(expected.size()));
  if (c.current && c.generations) {
    // the running restart's rows: the CMA-ES's first parent, then one per generation
    const std::size_t rows = static_cast<std::size_t>(std::count_if(
        c.log.begin(), c.log.end(), [&](const LogRow& row) { return row.restart == c.restart; }));
    if (*c.generations + 1 != rows)
      throw std::runtime_error("the CMA-ES state is at generation " +
                               std::to_string(*c.generations) + ", the log at " +
                               std::to_string(rows - 1));
  }
  for (std::size_t i = 0; i < c.log.size(); ++i) {
    const LogRow& row = c.log[i];
    const std::string at = "log row " + std::to_string(i + 1);
    if (row.restart != expected[i].restart || row.evaluation != expected[i].evaluation)
      throw std::runtime_error(at + " is at restart " + std::to_string(row.restart) +
                               ", evaluation " + std::to_string(row.evaluation) +
                               ", where the run writes restart " +
                               std::to_string(expected[i].restart) + ", evaluation " +
                               std::to_string(expected[i].evaluation));
    if (std::isnan(row.best_gamma) || row.best_gamma < 0.0 || !(row.best_success >= 0.0) ||
        row.best_success > 1.0)
      throw std::runtime_error(at + " has a best gamma or success rate out of range");
    // the best so far of a restart only improves, unless the incumbent is measured again
    if (s.noise_handling == NoiseHandling::None && i > 0 && c.log[i - 1].restart == row.restart &&
        row.best_gamma > c.log[i - 1].best_gamma)
      throw std::runtime_error(at + "'s best gamma is worse than the row before");
  }
  // each restart's best is its last log row's
  auto last = [&](std::size_t restart) {
    const LogRow* l = nullptr;
    for (const LogRow& row : c.log)
      if (row.restart == restart)
        l = &row;
    return l;
  };
  auto agrees = [&](const BestCandidate& b, const std::string& name, std::size_t restart) {
    checkCandidate(b, name, s, box);
    const LogRow* l = last(restart);
    if (l && (l->best_gamma != b.gamma || l->best_success != b.measures.s))
      throw std::runtime_error(name + " (gamma " + number(b.gamma) + ", s " + number(b.measures.s) +
                               ") is not the log's last of restart " + std::to_string(restart) +
                               " (gamma " + number(l->best_gamma) + ", s " +
                               number(l->best_success) + ")");
  };
  for (std::size_t r = 0; r < c.restarts.size(); ++r)
    agrees(c.restarts[r], "restart " + std::to_string(c.first + r + 1) + "'s best", c.first + r);
  if (c.current) {
    agrees(*c.current, "current", c.restart);
    if (c.search_fitness && *c.search_fitness != c.current->gamma)
      throw std::runtime_error("the search's fitness " + number(*c.search_fitness) +
                               " is not current.gamma " + number(c.current->gamma));
  }
}

}  // namespace nidplan::tuning::detail
