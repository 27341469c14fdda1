#pragma once
// Planning one primitive in one scenario: AICO, OMPL, or AICO with OMPL as the fallback:
// when AICO does not converge, its trajectory collides (at the states or between
// them) or it converged short of success (a local optimum, e.g. stopped by an obstacle before
// the target), RRTConnect plans from the start to AICO's final configuration if that is free and
// reaches the target, else to an inverse-kinematics solution of the primitive's end tasks.
// OMPL's path then seeds AICO again, whose result is kept if it converges, is free and succeeds.
// The result says which planner produced the trajectory.

#include <Eigen/Core>
#include <map>
#include <string>

#include "nidplan/motion/aico.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/ompl_planner.h"
#include "nidplan/motion/scene.h"
#include "nidplan/motion/trajectory_measures.h"

namespace nidplan::motion {

enum class PlannerChoice { Aico, Ompl, AicoThenOmpl };

/// "aico", "ompl", "aico+ompl"; util::InputError for anything else.
PlannerChoice plannerChoiceFromName(const std::string& name);

struct MotionPlan {
  Eigen::MatrixXd trajectory;  // (T + 1) x n; empty if no planner produced one
  std::string planner;         // "aico", "ompl", "ompl+aico" (AICO seeded by OMPL) or "none"
  TrajectoryMeasures measures;
  bool collision_free = false;  // states and the segments between them
  AicoResult aico;              // if AICO ran (the seeded run, for "ompl+aico")
  OmplResult ompl;              // if OMPL ran
  double seconds = 0.0;
};

MotionPlan planPrimitive(const MotionPrimitive& primitive, const Scene& scene,
                         const std::map<std::string, std::string>& bindings, PlannerChoice choice,
                         const AicoOptions& aico_options, const OmplOptions& ompl_options);

}  // namespace nidplan::motion
