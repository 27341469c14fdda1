#include "nidplan/motion/parameter.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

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

}  // namespace nidplan::motion
