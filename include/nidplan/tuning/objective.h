#pragma once
// What the tuner minimises over a candidate's mean measures. The thesis's gamma (eqs. 4.23,
// 4.24) multiplies the failure term f1(s) by the sum of the path terms, so that a candidate
// whose success rate is lower but whose paths are shorter can win; success-first orders by
// the success rate and uses gamma only between equal success rates. Each objective is
// declared once here, with its name and meaning (objectives()).

#include <cstddef>
#include <string>
#include <vector>

#include "nidplan/tuning/gamma.h"
#include "nidplan/tuning/measures.h"

namespace nidplan::tuning {

enum class Objective {
  Gamma,         // thesis eqs. 4.23 and 4.24
  SuccessFirst,  // (1 - s) + w gamma / (1 + gamma), w = kSuccessFirstTieWeight
};

/// The weight w of gamma / (1 + gamma), which lies in [0, 1): below 1 / 1000, so that one more
/// success in up to 1000 runs always outweighs any difference in the path terms.
inline constexpr double kSuccessFirstTieWeight = 1e-3;

struct ObjectiveInfo {
  Objective kind;
  const char* name;     // as `tune --objective` takes it
  const char* meaning;  // one line
};

/// Every objective, in declaration order: the one table the command line, the checkpoints'
/// settings and the documentation read.
const std::vector<ObjectiveInfo>& objectives();
/// util::InputError naming the choices (and the one meant, for a typo) for an unknown name.
Objective objectiveFromName(const std::string& name);
const char* objectiveName(Objective kind);

/// The objective of mean measures `b` (a success rate in b.s).
double objectiveValue(Objective kind, const Measures& b, const Thresholds& t, bool grasp,
                      const GammaConstants& k = {});

/// A lower bound on the objective of the mean over `scenarios` runs when only `done` of them
/// are known, `partial` their sum (gammaLowerBound's assumptions: the others succeed with
/// zero path terms). Both objectives fall as s rises and rise with gamma, so the bound holds.
double objectiveLowerBound(Objective kind, const Measures& partial, std::size_t done,
                           std::size_t scenarios, const Thresholds& t,
                           const GammaConstants& k = {});

}  // namespace nidplan::tuning
