#pragma once
// One interface for the motion planners (after OMPL's Planner: a name, declared parameters,
// one call that plans), made by name from one registry:
//   aico       kinematic AICO alone;
//   ompl       RRTConnect from the start to an inverse-kinematics solution of the primitive's
//              end tasks, through the ends of the task windows (via_points.h);
//   aico+ompl  AICO, with OMPL as the fallback: when AICO does not converge, its trajectory
//              collides (at the states or between them) or it converged short of success (a
//              local optimum, e.g. stopped by an obstacle before the target), RRTConnect plans
//              from the start to AICO's final configuration if that is free and reaches the
//              target, else as ompl alone does. OMPL's path then seeds AICO again, whose result
//              is kept if it converges, is free and succeeds.
// The result says which planner produced the trajectory.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "nidplan/motion/aico.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/ompl_planner.h"
#include "nidplan/motion/scene.h"
#include "nidplan/motion/trajectory_measures.h"
#include "nidplan/util/parameters.h"

namespace nidplan::motion {

struct MotionPlan {
  Eigen::MatrixXd trajectory;  // (T + 1) x n; empty if no planner produced one
  std::string planner;         // "aico", "ompl", "ompl+aico" (AICO seeded by OMPL) or "none"
  TrajectoryMeasures measures;
  bool collision_free = false;  // states and the segments between them
  AicoResult aico;              // if AICO ran (the seeded run, for "ompl+aico")
  OmplResult ompl;              // if OMPL ran
  double seconds = 0.0;
};

/// The joint step at which the motion planners check a trajectory between its states: no point
/// of the robot moves more than half the thinnest obstacle (ompl.thinnest_obstacle, or else the
/// world's thinnest body).
double collisionCheckStep(const KinematicWorld& world, const OmplOptions& ompl);

/// A trajectory judged as the motion planners judge theirs: plan.trajectory is `trajectory`,
/// plan.measures its measures (eq. 4.20, `iterations` the optimiser's), and plan.collision_free
/// whether it is free at its states and between them at joint steps of `step`.
void judgeTrajectory(KinematicWorld& world, const MeasureSettings& measures, double step,
                     const Eigen::MatrixXd& trajectory, int iterations, MotionPlan& plan);

/// What a motion planner is made with. Every planner reads both: ompl solves its goal and via
/// configurations with AICO's settings, and each judges a trajectory's segments at steps set by
/// ompl.thinnest_obstacle.
struct MotionPlannerSettings {
  AicoOptions aico;
  OmplOptions ompl;
};

class MotionPlanner {
 public:
  virtual ~MotionPlanner() = default;
  MotionPlanner(const MotionPlanner&) = delete;
  MotionPlanner& operator=(const MotionPlanner&) = delete;

  const std::string& name() const { return name_; }
  /// Plans `primitive` in `scene` with its arguments bound to objects. Keeps no state between
  /// calls (each builds its own world): one planner may plan on several threads at once, so
  /// long as its parameters are not set meanwhile. util::InputError as
  /// MotionPrimitive::instantiate.
  virtual MotionPlan plan(const MotionPrimitive& primitive, const Scene& scene,
                          const std::map<std::string, std::string>& bindings) const = 0;
  /// Its settings by name (AICO's, OMPL's, or both for aico+ompl), bound to settings():
  /// setting one changes the next plan.
  util::ParameterSet& parameters() { return params_; }
  const util::ParameterSet& parameters() const { return params_; }
  const MotionPlannerSettings& settings() const { return settings_; }

 protected:
  MotionPlanner(std::string name, const MotionPlannerSettings& settings)
      : name_(std::move(name)), settings_(settings) {}

  std::string name_;
  MotionPlannerSettings settings_;
  util::ParameterSet params_;
};

struct MotionPlannerEntry {
  std::string name;
  std::string summary;  // one line, for `nidplan planners`
  std::function<std::unique_ptr<MotionPlanner>(const MotionPlannerSettings&)> make;
};

/// aico, ompl and aico+ompl, in that order.
const std::vector<MotionPlannerEntry>& motionPlannerRegistry();
/// "aico, ompl, aico+ompl" with the given separator.
std::string motionPlannerNames(const char* separator = ", ");
/// The planner called `name`, made with `settings`; util::InputError naming the known planners
/// if there is none.
std::unique_ptr<MotionPlanner> makeMotionPlanner(const std::string& name,
                                                 const MotionPlannerSettings& settings = {});

}  // namespace nidplan::motion
