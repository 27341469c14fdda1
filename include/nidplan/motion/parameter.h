#pragma once
// A setting a tuner may change, declared with its range (a name, a default, min and max), so
// that CMA-ES or a command line can list and set it.

#include <string>
#include <utility>
#include <vector>

namespace nidplan::motion {

struct TunableParameter {
  std::string name;
  std::string doc;
  double value = 0.0;  // the default
  double min = 0.0;
  double max = 0.0;
  bool integer = false;
};

/// The declared parameter `name`, once `value` is checked against it: std::invalid_argument
/// naming `owner` ("AICO", "OMPL") if there is none of that name (the message lists the names)
/// or if the value is outside its range or not whole for an integer.
const TunableParameter& checkedParameter(const std::vector<TunableParameter>& declared,
                                         const std::string& owner, const std::string& name,
                                         double value);

/// A setting given as text, "NAME=VALUE", split into its name and number (the whole value must
/// be a number); std::invalid_argument otherwise, its message to follow the option's name:
/// "takes NAME=VALUE, got 'x'" or "tolerance=abc: 'abc' is not a number".
std::pair<std::string, double> parseSetting(const std::string& text);

}  // namespace nidplan::motion
