#pragma once
// A setting a tuner may change, declared with its range (a name, a default, min and max), so
// that CMA-ES or a command line can list and set it.

#include <string>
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

}  // namespace nidplan::motion
