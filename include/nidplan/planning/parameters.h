#pragma once
// Declared parameters with ranges (as OMPL's ParamSet): a planner lists what can be set, with
// a default, bounds and a line of documentation, so the CLI and a tuner can read them.

#include <string>
#include <vector>

namespace nidplan::planning {

struct Parameter {
  std::string name;
  std::string doc;
  double value = 0.0;
  double min = 0.0;
  double max = 0.0;
  bool integer = false;
};

class ParameterSet {
 public:
  /// Declares a parameter; its default is `value`.
  void declare(const std::string& name, const std::string& doc, double value, double min,
               double max, bool integer = false);
  bool has(const std::string& name) const;
  double get(const std::string& name) const;  // std::out_of_range if not declared
  /// Sets a value; util::InputError if the name is unknown, the value is out of range, or not
  /// a whole number for an integer parameter.
  void set(const std::string& name, double value);
  /// Parses "name=value".
  void setFromString(const std::string& assignment);
  const std::vector<Parameter>& all() const { return params_; }

 private:
  const Parameter* find(const std::string& name) const;
  std::vector<Parameter> params_;
};

}  // namespace nidplan::planning
