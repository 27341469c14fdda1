#include "nidplan/motion/parameter.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace nidplan::motion {

const TunableParameter& checkedParameter(const std::vector<TunableParameter>& declared,
                                         const std::string& owner, const std::string& name,
                                         double value) {
  for (const TunableParameter& p : declared) {
    if (p.name != name)
      continue;
    if (!(value >= p.min && value <= p.max) || (p.integer && value != std::floor(value))) {
      std::ostringstream m;
      m << owner << " option " << name << " must be " << (p.integer ? "a whole number " : "")
        << "in [" << p.min << ", " << p.max << "], not " << value;
      throw std::invalid_argument(m.str());
    }
    return p;
  }
  std::string names;
  for (const TunableParameter& p : declared)
    names += (names.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument("unknown " + owner + " option '" + name + "' (" + names + ")");
}

std::pair<std::string, double> parseSetting(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("takes NAME=VALUE, got '" + text + "'");
  const std::string value = text.substr(eq + 1);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size())
    throw std::invalid_argument(text + ": '" + value + "' is not a number");
  return {text.substr(0, eq), v};
}

}  // namespace nidplan::motion
