#pragma once
// The motion planners' own settings on the command line, shared by the subcommands that plan
// motions (motion, tune, evaluate, export-rules, run): --aico NAME=VALUE and --ompl NAME=VALUE,
// any setting AICO or the OMPL fallback declares (listed by `nidplan planners`), and where a
// robot's package:// meshes are (--package-path DIR, also on view).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "nidplan/motion/aico.h"
#include "nidplan/motion/ompl_planner.h"
#include "nidplan/sim/primitive_trial.h"

namespace nidplan::cli {

/// --package-path DIR (repeatable): each folder is added to motion's package path as the
/// option is read, so before the command reads a robot.
void addPackagePathOption(CLI::App* sub);

struct MotionSettings {
  std::vector<std::string> aico, ompl;  // NAME=VALUE each

  /// Registers the options on a subcommand.
  void addTo(CLI::App* sub);
  /// Sets them on the options; util::InputError for a malformed pair, an unknown name or a
  /// value outside its declared range.
  void applyTo(motion::AicoOptions& aico_options, motion::OmplOptions& ompl_options) const;
  /// The trials of tune, evaluate and export-rules: `planner` by name (util::InputError if
  /// unknown), physics unless `motion_only`, these settings applied.
  sim::TrialSettings trialSettings(const std::string& planner, bool motion_only) const;
};

}  // namespace nidplan::cli
