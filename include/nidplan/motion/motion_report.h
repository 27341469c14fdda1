#pragma once
// What `nidplan motion` writes: the trajectory as CSV (one row a time step) and the plan's
// measures as JSON; and reading a precisions file (the tuned alpha of a primitive).

#include <string>

#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/robot_model.h"

namespace nidplan::motion {

/// Header "t,JOINT1,JOINT2,...", then one line per time step; full double precision.
std::string trajectoryCsv(const RobotModel& robot, const Eigen::MatrixXd& trajectory);

/// {"planner": ..., "success": ..., "d": ..., "c": ..., "m": ..., "l": ..., "i": ...,
///  "converged": ..., "collision_free": ..., "seconds": ..., "worst_pair": ...}
std::string measuresJson(const MotionPlan& plan);

/// A YAML map "TASK.FIELD: value" (as MotionPrimitive::tunables names them); sets each. A
/// tuned primitive file (one with `tasks:`, as tune writes) gives its tunable precisions, which
/// must be those of `primitive` (the same action and names; util::InputError otherwise).
/// util::IoError if unreadable; util::InputError (FILE:LINE:COL) for an unknown name or a
/// value outside its bounds.
void applyPrecisionsFile(MotionPrimitive& primitive, const std::string& path);

}  // namespace nidplan::motion
