#include "nidplan/tuning/noise_handling.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include "nidplan/util/nearest_name.h"

namespace nidplan::tuning {

const std::vector<NoiseHandlingInfo>& noiseHandlings() {
  static const std::vector<NoiseHandlingInfo> all = {
      {NoiseHandling::None, "none", "each candidate measured once; the parent keeps its value"},
      {NoiseHandling::Reevaluate, "reevaluate",
       "the parent measured again on each generation's scenes; its newest value counts"},
      {NoiseHandling::ParentMean, "parent-mean",
       "the parent measured again on each generation's scenes; the mean of all its "
       "measurements counts"},
      {NoiseHandling::UhCmaEs, "uh-cma-es",
       "UH-CMA-ES (Hansen et al. 2009): some offspring measured twice, the measurements per "
       "candidate raised while the rank change shows noise; the parent pooled"},
      {NoiseHandling::Racing, "racing",
       "racing (Heidrich-Meisner & Igel 2009): offspring measured again while their "
       "confidence interval overlaps the parent's; the parent pooled; no capping"},
  };
  return all;
}

NoiseHandling noiseHandlingFromName(const std::string& name) {
  std::vector<std::string> names;
  for (const NoiseHandlingInfo& h : noiseHandlings())
    names.emplace_back(h.name);
  return noiseHandlings()[util::choiceIndex("--noise-handling", name, names)].kind;
}

const char* noiseHandlingName(NoiseHandling kind) {
  for (const NoiseHandlingInfo& h : noiseHandlings())
    if (h.kind == kind)
      return h.name;
  return "none";
}

bool pools(NoiseHandling kind) {
  return kind == NoiseHandling::ParentMean || kind == NoiseHandling::UhCmaEs ||
         kind == NoiseHandling::Racing;
}

util::ParameterSet NoiseHandlingSettings::parameters() {
  util::ParameterSet p("noise handling");
  p.declare("reevaluated_fraction",
            "uh-cma-es: share r_lambda of the offspring measured twice (at least one)",
            &reevaluated_fraction, 0.0, 1.0);
  p.declare("theta", "uh-cma-es: rank-change quantile of the uncertainty measure", &theta, 0.0,
            1.0);
  p.declare("smoothing", "uh-cma-es: c_s, the weight of a generation's s in its running mean",
            &smoothing, 0.0, 1.0);
  p.declare("alpha", "uh-cma-es: factor on the measurements per candidate", &alpha, 1.0, 10.0);
  p.declare("max_measurements", "uh-cma-es: measurements per candidate at most", &max_measurements,
            1, 1000);
  p.declare("race_measurements", "racing: measurements per offspring at most (t_max)",
            &race_measurements, 1, 1000);
  p.declare("race_delta", "racing: the race's total error probability", &race_delta, 1e-9, 1.0);
  p.declare("bernstein", "racing: empirical Bernstein bounds (off: Hoeffding)", &bernstein);
  return p;
}

namespace {

// The theta/2-quantile of |1 - R|, ..., |N - 1 - R|: the rank change a random reordering of
// N values gives a value of rank R (Hansen et al. 2009, Delta_lim).
double rankChangeLimit(double rank, std::size_t n, double theta) {
  std::vector<double> changes;
  for (std::size_t k = 1; k < n; ++k)
    changes.push_back(std::fabs(static_cast<double>(k) - rank));
  if (changes.empty())
    return 0.0;
  std::sort(changes.begin(), changes.end());
  const double at = theta / 2.0 * static_cast<double>(changes.size() - 1);
  return changes[static_cast<std::size_t>(std::lround(at))];
}

}  // namespace

double rankChangeMeasure(const std::vector<double>& first, const std::vector<double>& again,
                         const std::vector<double>& others, double theta) {
  if (first.size() != again.size() || first.empty())
    return 0.0;
  // every value with its place: re-measured first values, their again values, the others
  struct Entry {
    double value;
    int group;  // 0 first, 1 again, 2 others
    std::size_t index;
  };
  std::vector<Entry> all;
  for (std::size_t i = 0; i < first.size(); ++i)
    all.push_back({first[i], 0, i});
  for (std::size_t i = 0; i < again.size(); ++i)
    all.push_back({again[i], 1, i});
  for (std::size_t i = 0; i < others.size(); ++i)
    all.push_back({others[i], 2, i});
  std::vector<std::size_t> order(all.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (all[a].value != all[b].value)
      return all[a].value < all[b].value;
    return all[a].group != all[b].group ? all[a].group < all[b].group : all[a].index < all[b].index;
  });
  std::vector<double> rank_first(first.size()), rank_again(first.size());
  for (std::size_t r = 0; r < order.size(); ++r) {
    const Entry& e = all[order[r]];
    if (e.group == 0)
      rank_first[e.index] = static_cast<double>(r + 1);
    else if (e.group == 1)
      rank_again[e.index] = static_cast<double>(r + 1);
  }
  double s = 0.0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    const double change = rank_again[i] - rank_first[i];
    const double delta = change - (change > 0 ? 1.0 : change < 0 ? -1.0 : 0.0);
    // each rank without its own other value counted
    const double again_rank = rank_again[i] - (again[i] > first[i] ? 1.0 : 0.0);
    const double first_rank = rank_first[i] - (first[i] > again[i] ? 1.0 : 0.0);
    s += 2.0 * std::fabs(delta) - rankChangeLimit(again_rank, all.size(), theta) -
         rankChangeLimit(first_rank, all.size(), theta);
  }
  return s / static_cast<double>(first.size());
}

double raceRadius(bool bernstein, double range, double sd, std::size_t t, double delta,
                  std::size_t bounds) {
  if (t == 0)
    return INFINITY;
  const double n = static_cast<double>(t);
  const double b = static_cast<double>(std::max<std::size_t>(bounds, 1));
  if (!bernstein)
    return range * std::sqrt(std::log(2.0 * b / delta) / (2.0 * n));
  const double l = std::log(3.0 * b / delta);
  return sd * std::sqrt(2.0 * l / n) + 3.0 * range * l / n;
}

}  // namespace nidplan::tuning
