#pragma once
// The measures of one executed primitive, beta = {d, c, m, l, i, g, s} (thesis 4.3.1, eq. 4.22),
// the thresholds theta that decide success (eq. 4.20), and their mean over K scenarios
// (eq. 4.11).

#include <cstddef>
#include <vector>

namespace nidplan::tuning {

struct Measures {
  double d = 0.0;  // final distance of the grasp centre to the target (eq. 4.13)
  double c = 0.0;  // collision measure, max over pairs and time; >= 1 means contact (4.14-4.16)
  double m = 0.0;  // joint-limit measure, max over joints and time (4.17-4.19)
  double l = 0.0;  // length: sum of the joint-space steps
  double i = 0.0;  // iterations of the motion planner
  double g = 0.0;  // grasp test: steps the object stayed in the hand, at most g_m (grasps only)
  double s = 0.0;  // success: 1 or 0 for one scenario, the success rate for a mean
};

struct Thresholds {
  double d = 0.05, c = 1.0, m = 0.1, i = 100.0, g = 1000.0;
};

/// Eq. 4.20: every measure within its threshold. The thesis writes the grasp condition as
/// g < theta_g, but g counts the steps the grasp held, so success needs g >= theta_g.
bool successful(const Measures& b, const Thresholds& t, bool grasp);

/// Adds one scenario's measures to a running sum, field by field.
void add(Measures& sum, const Measures& run);
/// A sum of `count` scenarios' measures divided by `count`.
Measures meanOf(const Measures& sum, std::size_t count);
/// Eq. 4.11: the mean of the scenarios' measures (s becomes the success rate): add() in
/// scenario order, then meanOf().
Measures mean(const std::vector<Measures>& per_scenario);

}  // namespace nidplan::tuning
