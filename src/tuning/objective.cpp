#include "nidplan/tuning/objective.h"

#include <cmath>

#include "nidplan/util/nearest_name.h"

namespace nidplan::tuning {

namespace {

// gamma / (1 + gamma): in [0, 1) and in the same order as gamma; an infinite gamma gives 1.
double squashed(double gamma) {
  return std::isinf(gamma) ? 1.0 : gamma / (1.0 + gamma);
}

double successFirst(double s, double gamma) {
  return (1.0 - s) + kSuccessFirstTieWeight * squashed(gamma);
}

}  // namespace

const std::vector<ObjectiveInfo>& objectives() {
  static const std::vector<ObjectiveInfo> all = {
      {Objective::Gamma, "gamma",
       "the thesis's gamma (eqs. 4.23, 4.24): the failure term times the path terms' sum"},
      {Objective::SuccessFirst, "success-first",
       "the failure rate 1 - s first; gamma / (1 + gamma), weighted 1/1000, between equal "
       "success rates"},
  };
  return all;
}

Objective objectiveFromName(const std::string& name) {
  std::vector<std::string> names;
  for (const ObjectiveInfo& o : objectives())
    names.emplace_back(o.name);
  return objectives()[util::choiceIndex("--objective", name, names)].kind;
}

const char* objectiveName(Objective kind) {
  for (const ObjectiveInfo& o : objectives())
    if (o.kind == kind)
      return o.name;
  return "gamma";
}

double objectiveValue(Objective kind, const Measures& b, const Thresholds& t, bool grasp,
                      const GammaConstants& k) {
  const double g = gamma(b, t, grasp, k);
  return kind == Objective::Gamma ? g : successFirst(b.s, g);
}

double objectiveLowerBound(Objective kind, const Measures& partial, std::size_t done,
                           std::size_t scenarios, const Thresholds& t, const GammaConstants& k) {
  const double g = gammaLowerBound(partial, done, scenarios, t, k);
  if (kind == Objective::Gamma)
    return g;
  const double best_s =
      (partial.s + static_cast<double>(scenarios - done)) / static_cast<double>(scenarios);
  return successFirst(best_s, g);
}

}  // namespace nidplan::tuning
