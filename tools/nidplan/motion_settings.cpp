#include "motion_settings.h"

#include "nidplan/motion/mesh_file.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/util/error.h"

namespace nidplan::cli {

namespace {

void applyAll(const std::string& option, const std::vector<std::string>& settings,
              util::ParameterSet parameters) {
  for (const std::string& s : settings) {
    try {
      parameters.setFromString(s);
    } catch (const util::InputError& e) {
      throw util::InputError(option + " " + s + ": " + e.what());
    }
  }
}

}  // namespace

void addPackagePathOption(CLI::App* sub) {
  sub->add_option_function<std::vector<std::string>>(
         "--package-path",
         [](const std::vector<std::string>& folders) {
           std::vector<std::string> path = motion::packagePath(false);
           path.insert(path.end(), folders.begin(), folders.end());
           motion::setPackagePath(path);
         },
         "a folder to find a robot's package://NAME/... meshes in (NAME or a package.xml naming "
         "it, a few levels down), searched before ROS_PACKAGE_PATH's (docs/robots.md)")
      ->check(CLI::ExistingDirectory);
}

void MotionSettings::addTo(CLI::App* sub) {
  addPackagePathOption(sub);
  sub->add_option("--aico", aico,
                  "an AICO setting, NAME=VALUE, e.g. max_relocations=0 (see `nidplan planners`)");
  sub->add_option("--ompl", ompl,
                  "an OMPL fallback setting, NAME=VALUE, e.g. time_limit=5 (see `nidplan "
                  "planners`)");
}

void MotionSettings::applyTo(motion::AicoOptions& aico_options,
                             motion::OmplOptions& ompl_options) const {
  applyAll("--aico", aico, aico_options.parameters());
  applyAll("--ompl", ompl, ompl_options.parameters());
}

sim::TrialSettings MotionSettings::trialSettings(const std::string& planner,
                                                 bool motion_only) const {
  sim::TrialSettings trial;
  motion::makeMotionPlanner(planner);  // an unknown name fails here, before any trial
  trial.planner = planner;
  trial.physics = !motion_only;
  applyTo(trial.aico, trial.ompl);
  return trial;
}

}  // namespace nidplan::cli
