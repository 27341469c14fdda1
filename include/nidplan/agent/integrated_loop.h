#pragma once
// The integrated loop (thesis 3.1, figure 3.1): read the symbolic state off
// the physics world, let the relational planner choose an action, plan its motion primitive
// with the action's objects bound (AICO, OMPL fallback) from where the robot and the objects
// are now, execute the trajectory in the same Bullet world, and read the state again: the
// planner replans from what happened, not from what the rule promised.
//
// Grasping: after a primitive whose outcome puts an object in the hand the grasp test runs
// (sim::GraspTest: the fingers close in the world, the jiggle runs in a copy). If the grasp
// holds for theta_g steps, the hand takes hold of the object (sim::PhysicsWorld::hold, as the
// place scenarios hold their cylinder); if not, the hand opens again and the object stays where
// it is. A primitive that starts with an object in the hand (`held:`) lets go of it at the end.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nidplan/agent/action_primitives.h"
#include "nidplan/motion/scene.h"
#include "nidplan/planning/planner.h"
#include "nidplan/sim/primitive_trial.h"

namespace nidplan::agent {

struct LoopSettings {
  /// The motion planner and its options, the physics, execution, grasp test and observation
  /// settings, theta_g: as in a physics trial. `trial.physics` must be true.
  sim::TrialSettings trial;
  int max_steps = 20;                      // actions before the run counts as failed
  planning::Budget budget;                 // for each decision
  std::string hold_link = "grasp_center";  // the link a held grasp attaches the object to
  std::uint64_t seed = 1;                  // the planner's and each step's OMPL seed derive from it
};

/// One action of the loop, what was planned and what the world showed.
struct LoopStep {
  relational::State before, after;  // observed
  relational::GroundAction action;
  std::string action_text;  // "graspCylinder(a)"
  planning::Decision decision;
  std::string primitive_file;
  std::map<std::string, std::string> bindings;
  motion::MotionPlan plan;      // empty trajectory if no planner found one
  bool motion_success = false;  // eq. 4.20 on the trajectory's measures
  bool executed = false;
  sim::ExecutionResult execution;
  std::string grasp_object;  // the object the outcome puts in the hand, if any
  std::optional<sim::GraspTestResult> grasp;
  bool took_hold = false;       // the grasp held: the hand carries the object now
  std::string observed_change;  // "inhand(a) -on(a table) -home(robot)"
  /// The covering rule's outcome the change matches (0-based), -1 for none (noise) or when
  /// no rule covers the action in `before`.
  int observed_outcome = -1;
  int desired_outcome = -1;  // the primitive's outcome in that rule, -1 if none
  /// What the rules predicted: the covering rule's probability of the desired outcome (0 when
  /// the default rule covers the action or the rule lacks that outcome).
  double predicted_probability = 0.0;
  std::vector<std::string> notes;  // what went wrong: knocked over objects, failed grasps
  /// The scene the primitive was planned in, as a scenario for it (stepScenario; the robot's
  /// path absolute): what `run --scenes` writes.
  std::string scenario;
  double decision_seconds = 0.0, physics_seconds = 0.0;  // the motion plan: plan.seconds

  bool succeeded() const { return observed_outcome >= 0 && observed_outcome == desired_outcome; }
};

enum class LoopStatus {
  GoalReached,     // the observed state satisfies the goal
  OutOfSteps,      // max_steps actions were taken
  PlannerStopped,  // the planner chose no action (see `reason`)
};

const char* toString(LoopStatus s);

struct LoopResult {
  LoopStatus status = LoopStatus::OutOfSteps;
  std::string reason;                    // for PlannerStopped: the planner's status and reason
  relational::State start, final_state;  // observed
  std::vector<LoopStep> steps;
  /// Scene objects the domain has no object for (they are in the physics, not in the states).
  std::vector<std::string> unmapped_objects;
  /// How the observed start state differs from the domain's state file ("<no-change>": not).
  std::string start_difference;
};

/// The checks runIntegratedLoop makes before any action (below), for callers that want to know
/// before they start: util::InputError as described there.
void checkLoopInputs(const relational::Domain& domain, const ActionPrimitives& primitives,
                     const motion::Scene& world, const LoopSettings& settings);

/// Runs the loop on `world` (its objects named as the domain's; the robot is the domain's
/// object `trial.observation.robot_object`). `planner` plans over `planner.task()`, whose
/// domain gives the symbols, rules, objects and goal. `on_step` is called after each action.
/// util::InputError before any action when a domain object (other than the robot) is not in
/// the world, when an action of the rules has no primitive, or for bad settings; and, naming
/// the step, when a primitive cannot be instantiated in the world as it is then.
LoopResult runIntegratedLoop(planning::Planner& planner, const ActionPrimitives& primitives,
                             const motion::Scene& world, const LoopSettings& settings,
                             const std::function<void(const LoopStep&)>& on_step = {});

}  // namespace nidplan::agent
