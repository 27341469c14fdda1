#include "nidplan/planning/parameters.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "nidplan/util/error.h"

namespace nidplan::planning {

void ParameterSet::declare(const std::string& name, const std::string& doc, double value,
                           double min, double max, bool integer) {
  params_.push_back({name, doc, value, min, max, integer});
}

const Parameter* ParameterSet::find(const std::string& name) const {
  for (const Parameter& p : params_)
    if (p.name == name)
      return &p;
  return nullptr;
}

bool ParameterSet::has(const std::string& name) const {
  return find(name) != nullptr;
}

double ParameterSet::get(const std::string& name) const {
  const Parameter* p = find(name);
  if (p == nullptr)
    throw std::out_of_range("no parameter '" + name + "'");
  return p->value;
}

void ParameterSet::set(const std::string& name, double value) {
  auto* p = const_cast<Parameter*>(find(name));
  if (p == nullptr) {
    std::string known;
    for (const Parameter& q : params_)
      known += (known.empty() ? "" : ", ") + q.name;
    throw util::InputError("unknown parameter '" + name +
                           "' (this planner has: " + (known.empty() ? "none" : known) + ")");
  }
  if (!(value >= p->min && value <= p->max)) {
    char range[120];  // %g: 1e+08, not 100000000.000000
    std::snprintf(range, sizeof range, "[%g, %g], got %g", p->min, p->max, value);
    throw util::InputError("parameter '" + name + "' must lie in " + range);
  }
  if (p->integer && value != std::floor(value))
    throw util::InputError("parameter '" + name + "' takes a whole number");
  p->value = value;
}

void ParameterSet::setFromString(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw util::InputError("expected NAME=VALUE, got '" + assignment + "'");
  const std::string name = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0')
    throw util::InputError("parameter '" + name + "': '" + text + "' is not a number");
  set(name, v);
}

}  // namespace nidplan::planning
