#include "nidplan/agent/integrated_loop.h"

#include "nidplan/agent/step_scenario.h"
#include "nidplan/motion/scene_writer.h"
#include "nidplan/relational/coverage.h"
#include "nidplan/relational/io/outcome_text.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/sim/world_scene.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::agent {

const char* toString(LoopStatus s) {
  switch (s) {
    case LoopStatus::GoalReached:
      return "goal reached";
    case LoopStatus::OutOfSteps:
      return "out of steps";
    case LoopStatus::PlannerStopped:
      return "planner stopped";
  }
  return "?";
}

namespace {

// The outcome of the covering rule whose successor is the observed state, and the rule's
// outcome that is the primitive's (`desired`: the rules of the action that have it).
void identifyOutcome(
    const planning::PlanningTask& task,
    const std::vector<std::pair<std::size_t, std::vector<relational::Literal>>>& desired,
    LoopStep& step) {
  const relational::Domain& domain = task.domain();
  const relational::Covering covering = task.coverage().cover(step.before, step.action);
  if (covering.by_default)
    return;
  const relational::Rule& rule = domain.rules.rules[covering.rule];
  for (std::size_t k = 0; k < rule.outcomes.size() && step.observed_outcome < 0; ++k)
    if (relational::applyOutcome(step.before, rule.outcomes[k], covering.sub, domain.symbols) ==
        step.after)
      step.observed_outcome = static_cast<int>(k);
  for (const auto& [index, changes] : desired)
    if (index == covering.rule)
      if (const auto k = relational::io::findOutcome(rule, changes)) {
        step.desired_outcome = static_cast<int>(*k);
        step.predicted_probability = rule.outcomes[*k].probability;
      }
}

// For a domain object the world lacks (renamed?): the world's objects that the domain's start
// state does not name, as "; the world has 'cc', not in the domain's state".
std::string worldOnlyObjects(const relational::Domain& domain, const motion::Scene& world) {
  std::vector<bool> named(domain.objects.size(), false);
  for (const relational::GroundAtom a : domain.state.facts())
    for (int k = 0; k < domain.symbols[relational::atomSymbol(a)].arity; ++k)
      if (relational::atomArg(a, k) < named.size())
        named[relational::atomArg(a, k)] = true;
  std::string list;
  std::size_t n = 0;
  for (const motion::SceneObject& o : world.objects) {
    const auto i = domain.objects.find(o.name);
    if (!i || !named[*i]) {
      list += (list.empty() ? "'" : ", '") + o.name + "'";
      ++n;
    }
  }
  return n == 0 ? std::string() : "; the world has " + list + ", not in the domain's state";
}

}  // namespace

void checkLoopInputs(const relational::Domain& domain, const ActionPrimitives& primitives,
                     const motion::Scene& world, const LoopSettings& settings) {
  if (!settings.trial.physics)
    throw util::InputError("the integrated loop needs the physics world");
  if (settings.max_steps < 0)
    throw util::InputError("max_steps must not be negative");
  const std::string& robot = settings.trial.observation.robot_object;
  for (std::size_t i = 0; i < domain.objects.size(); ++i) {
    const std::string& name = domain.objects.name(static_cast<relational::ObjectIndex>(i));
    if (name != robot && !world.hasObject(name))
      throw util::InputError(util::SourceLocation{world.file, 0, 0},
                             "the domain's object '" + name + "' is not in the world" +
                                 worldOnlyObjects(domain, world));
  }
  const std::vector<std::string> missing = primitives.withoutPrimitive(domain);
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing)
      list += (list.empty() ? "" : ", ") + m;
    throw util::InputError("no primitive executes the action" +
                           std::string(missing.size() > 1 ? "s " : " ") + list);
  }
}

LoopResult runIntegratedLoop(planning::Planner& planner, const ActionPrimitives& primitives,
                             const motion::Scene& world_scene, const LoopSettings& settings,
                             const std::function<void(const LoopStep&)>& on_step) {
  const planning::PlanningTask& task = planner.task();
  const relational::Domain& domain = task.domain();
  checkLoopInputs(domain, primitives, world_scene, settings);
  const sim::TrialSettings& trial = settings.trial;
  sim::ObservationSettings observation = trial.observation;
  if (observation.home_posture.size() == 0)
    observation.home_posture = world_scene.home;
  const int hold_link = world_scene.robot->linkIndex(settings.hold_link);

  sim::PhysicsWorld world(world_scene, trial.world);
  auto observe = [&](std::vector<std::string>* unmapped = nullptr) {
    sim::ObservedState o = sim::observeState(world, domain, observation);
    if (unmapped)
      *unmapped = o.unmapped_objects;
    return o.state;
  };
  LoopResult result;
  result.start = observe(&result.unmapped_objects);
  result.start_difference =
      relational::io::writeStateChange(domain.state, result.start, domain.symbols, domain.objects);
  planner.seed(util::Rng::derive(settings.seed, 0));
  relational::State state = result.start;
  for (int s = 0;; ++s) {
    if (task.isGoal(state)) {
      result.status = LoopStatus::GoalReached;
      break;
    }
    if (s == settings.max_steps) {
      result.status = LoopStatus::OutOfSteps;
      break;
    }
    LoopStep step;
    step.before = state;
    util::Stopwatch clock;
    step.decision = planner.decide(state, settings.budget);
    step.decision_seconds = clock.seconds();
    if (step.decision.status != planning::DecisionStatus::Chosen || !step.decision.action) {
      result.status = LoopStatus::PlannerStopped;
      result.reason = std::string(planning::toString(step.decision.status)) +
                      (step.decision.reason.empty() ? "" : ": " + step.decision.reason);
      break;
    }
    step.action = *step.decision.action;
    step.action_text = task.actionName(step.action);
    // every action of the rules has a primitive (checkLoopInputs)
    const std::size_t which = *primitives.indexOf(domain.symbols[step.action.symbol].name);
    const motion::MotionPrimitive& primitive = primitives.all()[which];
    step.primitive_file = primitive.file();
    step.bindings = primitives.bind(which, step.action, domain);

    const auto motion_planner =
        trial.motionPlanner(util::Rng::derive(settings.seed, static_cast<std::uint64_t>(s) + 1));
    const motion::Scene scene = sim::sceneOfWorld(world, world_scene);
    step.scenario = motion::sceneYaml(stepScenario(scene, primitive, step.bindings), "");
    try {
      step.plan = motion_planner->plan(primitive, scene, step.bindings);
    } catch (const util::InputError& e) {
      throw util::InputError("step " + std::to_string(s + 1) + ", " + step.action_text + ": " +
                             e.what());
    }
    step.motion_success = step.plan.measures.s;
    if (!step.motion_success)
      step.notes.push_back("the trajectory's measures fail eq. 4.20: " +
                           step.plan.measures.brokenText());

    clock.restart();
    if (step.plan.trajectory.rows() == 0) {
      step.notes.push_back("no planner produced a trajectory: the robot did not move");
    } else {
      // the world goes on to the next action, whose grasp test turns on its exact state
      sim::ExecutionSettings execution = sim::settlingInFull(trial.execution);
      execution.release_held = !primitive.heldArgument().empty();
      step.execution = sim::executeTrajectory(world, step.plan.trajectory, execution);
      step.executed = true;
      for (const sim::ObjectOutcome& o : step.execution.objects) {
        if (o.knocked_over)
          step.notes.push_back("knocked over " + o.name);
        else if (o.moved)
          step.notes.push_back("moved " + o.name);
      }
      step.grasp_object = sim::graspedObject(primitive, step.bindings);
      if (!step.grasp_object.empty()) {
        step.grasp = sim::GraspTest(trial.grasp).run(world, step.grasp_object);
        if (step.grasp->g >= trial.min_grasp_steps) {
          world.hold(world.objectIndex(step.grasp_object), hold_link);
          step.took_hold = true;
        } else {
          step.notes.push_back("the grasp of " + step.grasp_object + " held " +
                               std::to_string(step.grasp->g) + " steps of the jiggle test, " +
                               std::to_string(trial.min_grasp_steps) + " needed: the hand opens");
          sim::movePosture(world, execution.release_posture, execution.release_steps);
          world.step(execution.settle_steps);
        }
      }
    }
    step.physics_seconds = clock.seconds();
    step.after = observe();
    step.observed_change =
        relational::io::writeStateChange(step.before, step.after, domain.symbols, domain.objects);
    identifyOutcome(task, primitives.desiredRules(which), step);
    state = step.after;
    result.steps.push_back(std::move(step));
    if (on_step)
      on_step(result.steps.back());
  }
  result.final_state = state;
  return result;
}

}  // namespace nidplan::agent
