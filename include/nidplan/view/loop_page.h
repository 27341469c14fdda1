#pragma once
// The integrated loop as a page to look at (`nidplan run --html`): the actions one after
// another in the same world, each captioned with the action, the change observed and which
// outcome of its rule that was; the robot and the objects as the physics moved them (the
// executions' recorded frames, sim::ExecutionSettings::record_every). The same page and data
// as trajectory_page.h, with the key `actions` (docs/viewer.md).

#include <string>

#include "nidplan/agent/loop_trials.h"
#include "nidplan/relational/domain.h"

namespace nidplan::view {

struct LoopPageInput {
  std::string title;
  const agent::LoopTrial* trial = nullptr;     // required: its world and its steps
  const relational::Domain* domain = nullptr;  // required: the symbols and objects of the states
  std::string hand_link = "grasp_center";      // whose path is drawn (if the robot has it)
  double time_step = 0.01;                     // s of a physics step
};

/// The page's data (JSON, docs/viewer.md).
std::string loopPageData(const LoopPageInput& input);
/// The whole page.
std::string loopPage(const LoopPageInput& input);

}  // namespace nidplan::view
