#pragma once
// One trial of a motion primitive in a scenario, the unit that tuning, evaluation and rule
// export count (thesis 3.1 and 4.3.1): plan the motion (AICO, OMPL fallback), execute it in
// Bullet, test the grasp if the action promises an object in the hand, and read the symbolic
// state off the geometry before and after. The action succeeds only if
//   - the trajectory's measures are within the primitive's thresholds (eq. 4.20),
//   - a grasp held for at least min_grasp_steps of the jiggle test (eq. 4.20's g),
//   - the rule the domain has for the action covers the observed start state, and its desired
//     outcome (the primitive's `outcome`, deictic references bound in the start state as NID
//     rules bind them) holds in the observed end state,
//   - and no object was moved or knocked over on the way (thesis 3.1: what the symbolic level
//     would not see), except those the action moves by design (an object held in the hand).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nidplan/motion/motion_planner.h"
#include "nidplan/relational/domain.h"
#include "nidplan/sim/execution.h"
#include "nidplan/sim/grasp_test.h"
#include "nidplan/sim/observed_state.h"
#include "nidplan/sim/physics_world.h"

namespace nidplan::sim {

struct TrialSettings {
  std::string planner = "aico";  // a motion planner's name (motion::motionPlannerRegistry())
  motion::AicoOptions aico;
  motion::OmplOptions ompl;  // its seed is replaced by the trial's seed
  /// false: the motion layer alone decides (eq. 4.20 without g), no physics is run.
  bool physics = true;
  PhysicsSettings world;
  ExecutionSettings execution;
  GraspTestSettings grasp;
  ObservationSettings observation;  // its home posture is the scene's when the scene has one
  int min_grasp_steps = 1000;       // theta_g: the grasp must hold to the end of the test

  /// The motion planner of a trial seeded `seed` (one per trial: trials run on several
  /// threads); util::InputError for an unknown planner name.
  std::unique_ptr<motion::MotionPlanner> motionPlanner(std::uint64_t seed) const;
};

/// Physics version 3, made for speed beside version 2 (docs/physics.md): `settings` with an
/// object's contact with a box's top face found from the object's face vertices, without the
/// separating axis test (PhysicsSettings::plane_support_contacts). Judged against version 2 by
/// its statistics (tuning/physics_agreement.h), not by identical runs.
TrialSettings physicsVersion3(TrialSettings settings);

/// The physics version trials under `settings` run: 1 (Bullet's own object shapes), 2 (the
/// default, kPhysicsVersion) or 3.
int physicsVersion(const TrialSettings& settings);

struct TrialResult {
  motion::MotionPlan plan;
  bool motion_success = false;  // eq. 4.20 on the trajectory's measures
  bool executed = false;        // physics ran
  ExecutionResult execution;
  std::optional<GraspTestResult> grasp;  // for an action whose outcome puts X in the hand
  std::string grasp_object;
  relational::Domain domain;  // the domain's symbols and rules over the scene's objects
  relational::State observed_start, observed_end;
  bool outcome_observed = false;
  bool undisturbed = false;
  bool success = false;
  /// Why the trial failed, one line each ("knocked over cyl2", "inhand(cyl1) does not hold").
  std::vector<std::string> failures;
  /// The kind of the first failure, without its particulars (objects, values), so that runs can
  /// be counted by it: "eq. 4.20 (max_collision)", "no trajectory", "unbound argument", "grasp
  /// did not hold", "start not covered by the rule", "outcome not observed", "knocked over",
  /// "moved"; empty for a success.
  std::string failure_kind;
  // Where the time went (s): the motion plan is plan.seconds.
  double execution_seconds = 0.0;  // building the world, observing, executing
  double grasp_seconds = 0.0;      // the grasp test

  /// Whether an object left the simulation's bounds of speed (ObjectOutcome::unstable): the
  /// physics, not the motion, may be what failed.
  bool unstable() const;
  /// g for the tuning objective: the grasp test's steps, 0 when there was none.
  int g() const { return grasp ? grasp->g : 0; }
};

/// The domain objects the trial's states are over: the domain's own if a rule names one (so
/// rule constants keep their meaning), then every scene object and the robot.
relational::Domain sceneDomain(const relational::Domain& domain, const motion::Scene& scene,
                               const std::string& robot_object);

/// The object the action's outcome promises in the hand: the first positive inhand(V) with V
/// bound by `bindings`; empty if none.
std::string graspedObject(const motion::MotionPrimitive& primitive,
                          const std::map<std::string, std::string>& bindings);

/// The domain whose rule judges the action: the folder `folder` if given, else the primitive's
/// own (`domain:`). util::InputError if there is none, and at the primitive's `domain:` line if
/// its own folder does not read.
relational::Domain actionDomain(const motion::MotionPrimitive& primitive,
                                const std::string& folder);

/// The rules of the primitive's action that have the primitive's outcome (rule index, and that
/// outcome read in the rule's variables). util::InputError, at the primitive's file, if the
/// domain lacks the action or no rule of it has the outcome, or the outcome does not read.
std::vector<std::pair<std::size_t, std::vector<relational::Literal>>> desiredRules(
    const motion::MotionPrimitive& primitive, const relational::Domain& domain);

/// Runs one trial. `domain` gives the symbols and the rule of the primitive's action (its
/// objects are not used). Deterministic for a given seed. util::InputError when the domain has
/// no rule for the action with the primitive's outcome, or when an action argument is bound to
/// no scene object.
TrialResult runTrial(const motion::MotionPrimitive& primitive, const motion::Scene& scene,
                     const std::map<std::string, std::string>& bindings,
                     const relational::Domain& domain, const TrialSettings& settings,
                     std::uint64_t seed);

/// What runTrial does once it has planned: judges `plan` (of the primitive in the scene, as
/// settings.motionPlanner made it) by its measures and, with settings.physics, in Bullet. The
/// same plan judged twice gives the same result, so physics settings can be compared on one
/// plan. util::InputError as runTrial.
TrialResult judgePlan(const motion::MotionPrimitive& primitive, const motion::Scene& scene,
                      const std::map<std::string, std::string>& bindings,
                      const relational::Domain& domain, const TrialSettings& settings,
                      motion::MotionPlan plan);

}  // namespace nidplan::sim
