#include "motion_settings.h"

#include <stdexcept>

#include "nidplan/motion/motion_planner.h"
#include "nidplan/util/error.h"

namespace nidplan::cli {

namespace {

// NAME=VALUE into its parts; util::InputError naming the option if it is not that.
std::pair<std::string, double> nameValue(const std::string& option, const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw util::InputError(option + " takes NAME=VALUE, got '" + text + "'");
  const std::string value = text.substr(eq + 1);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size())
    throw util::InputError(option + " " + text + ": '" + value + "' is not a number");
  return {text.substr(0, eq), v};
}

template <typename Options>
void applyAll(const std::string& option, const std::vector<std::string>& settings, Options& o) {
  for (const std::string& s : settings) {
    const auto [name, value] = nameValue(option, s);
    try {
      o.set(name, value);
    } catch (const std::invalid_argument& e) {
      throw util::InputError(option + " " + s + ": " + e.what());
    }
  }
}

}  // namespace

void MotionSettings::addTo(CLI::App* sub) {
  sub->add_option("--aico", aico,
                  "an AICO setting, NAME=VALUE, e.g. max_relocations=0 (see `nidplan planners`)");
  sub->add_option("--ompl", ompl,
                  "an OMPL fallback setting, NAME=VALUE, e.g. time_limit=5 (see `nidplan "
                  "planners`)");
}

void MotionSettings::applyTo(motion::AicoOptions& aico_options,
                             motion::OmplOptions& ompl_options) const {
  applyAll("--aico", aico, aico_options);
  applyAll("--ompl", ompl, ompl_options);
}

sim::TrialSettings MotionSettings::trialSettings(const std::string& planner,
                                                 bool motion_only) const {
  sim::TrialSettings trial;
  trial.planner = motion::plannerChoiceFromName(planner);
  trial.physics = !motion_only;
  applyTo(trial.aico, trial.ompl);
  return trial;
}

}  // namespace nidplan::cli
