#include "motion_settings.h"

#include <stdexcept>

#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/parameter.h"
#include "nidplan/util/error.h"

namespace nidplan::cli {

namespace {

template <typename Options>
void applyAll(const std::string& option, const std::vector<std::string>& settings, Options& o) {
  for (const std::string& s : settings) {
    std::pair<std::string, double> setting;
    try {
      setting = motion::parseSetting(s);
    } catch (const std::invalid_argument& e) {
      throw util::InputError(option + " " + e.what());
    }
    try {
      o.set(setting.first, setting.second);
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
