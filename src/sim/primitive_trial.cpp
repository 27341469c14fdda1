#include "nidplan/sim/primitive_trial.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <utility>

#include "nidplan/relational/coverage.h"
#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/relational/io/outcome_text.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/error.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::sim {

namespace {

using relational::Literal;

std::string fmt(const char* format, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// A failure of the trial: its line, and its kind if it is the first.
void fail(TrialResult& out, const std::string& kind, const std::string& line) {
  if (out.failures.empty())
    out.failure_kind = kind;
  out.failures.push_back(line);
}

}  // namespace

bool TrialResult::unstable() const {
  return std::any_of(execution.objects.begin(), execution.objects.end(),
                     [](const ObjectOutcome& o) { return o.unstable; });
}

relational::Domain actionDomain(const motion::MotionPrimitive& primitive,
                                const std::string& folder) {
  if (!folder.empty())
    return relational::io::loadDomain(relational::io::DomainFiles::inFolder(folder));
  if (primitive.domainFolder().empty())
    throw util::InputError(util::SourceLocation{primitive.file(), 0, 0},
                           "a physics trial checks the action's outcome against its rule: name "
                           "the domain (domain: in the primitive file, or --domain DIR)");
  try {
    return relational::io::loadDomain(
        relational::io::DomainFiles::inFolder(primitive.domainFolder()));
  } catch (const util::IoError& e) {  // say whose domain it is
    throw util::InputError(primitive.domainWhere(), std::string("its domain: ") + e.what());
  }
}

std::vector<std::pair<std::size_t, std::vector<relational::Literal>>> desiredRules(
    const motion::MotionPrimitive& primitive, const relational::Domain& domain) {
  const auto symbol = domain.symbols.find(primitive.action());
  if (!symbol || !domain.symbols[*symbol].isAction())
    throw util::InputError(primitive.actionWhere(),
                           "the domain has no action '" + primitive.action() + "'");
  std::vector<std::pair<std::size_t, std::vector<relational::Literal>>> out;
  std::optional<util::InputError> parse_error;
  bool read_somewhere = false;
  for (std::size_t r = 0; r < domain.rules.rules.size(); ++r) {
    const relational::Rule& rule = domain.rules.rules[r];
    if (rule.is_default || rule.action.symbol != *symbol)
      continue;
    // deictic references may be named otherwise than in the rule (a learned rule's Z for the
    // primitive's R); a rule under which the text does not read is not the one
    std::optional<std::pair<std::size_t, std::vector<relational::Literal>>> match;
    try {
      match = relational::io::matchOutcome(rule, primitive.outcome(), domain.symbols);
      read_somewhere = true;
    } catch (const util::InputError& e) {
      if (!parse_error)
        parse_error = e;
      continue;
    }
    if (!match)
      continue;
    std::vector<relational::Literal> changes = std::move(match->second);
    for (const relational::Literal& l : changes)
      if (!l.isBinary())
        throw util::InputError(rule.where, "the outcome '" + primitive.outcome() +
                                               "' changes a function value: it cannot be "
                                               "observed in a physics trial");
    out.emplace_back(r, std::move(changes));
  }
  if (out.empty() && parse_error && !read_somewhere)  // the outcome text itself is broken
    throw util::InputError(primitive.outcomeWhere(),
                           "outcome '" + primitive.outcome() + "', column " +
                               std::to_string(parse_error->where().column) + ": " +
                               parse_error->message());
  if (out.empty()) {
    std::string rules = "the domain's rules";  // a generated default rule has no file
    for (const relational::Rule& rule : domain.rules.rules)
      if (!rule.where.file.empty()) {
        rules = rule.where.file;
        break;
      }
    throw util::InputError(primitive.outcomeWhere(), "no rule for " + primitive.action() + " in " +
                                                         rules + " has the primitive's outcome '" +
                                                         primitive.outcome() + "'");
  }
  return out;
}

relational::Domain sceneDomain(const relational::Domain& domain, const motion::Scene& scene,
                               const std::string& robot_object) {
  relational::Domain out;
  out.symbols = domain.symbols;
  out.rules = domain.rules;
  // The domain's own objects only matter to rules that name them.
  bool constants = false;
  auto named = [](const relational::Literal& l) {
    for (int i = 0; i < l.arity; ++i)
      if (!l.args[i].variable)
        return true;
    return false;
  };
  for (const relational::Rule& r : domain.rules.rules) {
    constants = constants || (!r.is_default && named(r.action));
    for (const relational::Literal& l : r.context)
      constants = constants || named(l);
    for (const relational::Outcome& o : r.outcomes)
      for (const relational::Literal& l : o.changes)
        constants = constants || named(l);
  }
  if (constants)
    out.objects = domain.objects;
  for (const motion::SceneObject& o : scene.objects)
    out.objects.intern(o.name);
  out.objects.intern(robot_object);
  return out;
}

std::string graspedObject(const motion::MotionPrimitive& primitive,
                          const std::map<std::string, std::string>& bindings) {
  // The outcome's first positive literal inhand(V): a whole word, not negated.
  const std::string& text = primitive.outcome();
  for (std::size_t at = text.find("inhand("); at != std::string::npos;
       at = text.find("inhand(", at + 1)) {
    if (at > 0 && !std::isspace(static_cast<unsigned char>(text[at - 1])))
      continue;  // -inhand(X), or a longer symbol's name
    const std::size_t open = at + 7, close = text.find(')', open);
    if (close == std::string::npos)
      return "";
    std::string v = text.substr(open, close - open);
    v.erase(0, v.find_first_not_of(' '));
    v.erase(v.find_last_not_of(' ') + 1);
    const auto b = bindings.find(v);
    return b == bindings.end() ? "" : b->second;
  }
  return "";
}

std::unique_ptr<motion::MotionPlanner> TrialSettings::motionPlanner(std::uint64_t seed) const {
  motion::MotionPlannerSettings s{aico, ompl};
  s.ompl.seed = seed;
  return motion::makeMotionPlanner(planner, s);
}

TrialSettings physicsVersion3(TrialSettings settings) {
  settings.world.polyhedral_object_contacts = true;
  settings.world.plane_support_contacts = true;
  return settings;
}

int physicsVersion(const TrialSettings& settings) {
  if (!settings.world.polyhedral_object_contacts)
    return 1;
  return settings.world.plane_support_contacts ? 3 : kPhysicsVersion;
}

TrialResult runTrial(const motion::MotionPrimitive& primitive, const motion::Scene& scene,
                     const std::map<std::string, std::string>& bindings,
                     const relational::Domain& domain, const TrialSettings& settings,
                     std::uint64_t seed) {
  // bad input fails before any planning; the motion layer alone needs no rule
  if (settings.physics)
    desiredRules(primitive, domain);
  return judgePlan(primitive, scene, bindings, domain, settings,
                   settings.motionPlanner(seed)->plan(primitive, scene, bindings));
}

TrialResult judgePlan(const motion::MotionPrimitive& primitive, const motion::Scene& scene,
                      const std::map<std::string, std::string>& bindings,
                      const relational::Domain& domain, const TrialSettings& settings,
                      motion::MotionPlan plan) {
  TrialResult out;
  std::vector<std::pair<std::size_t, std::vector<Literal>>> desired;
  if (settings.physics) {
    desired = desiredRules(primitive, domain);
    out.domain = sceneDomain(domain, scene, settings.observation.robot_object);
  }
  out.plan = std::move(plan);
  const motion::TrajectoryMeasures& m = out.plan.measures;
  out.motion_success = m.s;
  if (!m.s)
    fail(out, "eq. 4.20 (" + m.brokenLimits() + ")",
         "trajectory measures fail eq. 4.20: " + m.brokenText());
  if (!settings.physics) {
    out.success = out.motion_success;
    return out;
  }
  if (out.plan.trajectory.rows() == 0) {
    fail(out, "no trajectory", "no planner produced a trajectory");
    return out;
  }

  // The ground action: the rule's arguments by variable name (the primitive's arguments are
  // named as the rule's variables), bound to scene objects.
  const relational::Rule& rule = out.domain.rules.rules[desired.front().first];
  relational::GroundAction action;
  action.symbol = rule.action.symbol;
  action.arity = rule.action.arity;
  bool bound = true;
  for (int i = 0; i < rule.action.arity; ++i) {
    const relational::Term& t = rule.action.args[i];
    if (!t.variable) {
      action.args[i] = t.index;
      continue;
    }
    const std::string& name = rule.variable_names[t.index];
    const auto b = bindings.find(name);
    if (b == bindings.end() || !out.domain.objects.find(b->second)) {
      fail(out, "unbound argument",
           "the scenario binds no object to " + primitive.action() + "'s argument " + name);
      bound = false;
      continue;
    }
    action.args[i] = *out.domain.objects.find(b->second);
  }

  ObservationSettings observation = settings.observation;
  if (observation.home_posture.size() == 0)
    observation.home_posture = scene.home;
  util::Stopwatch clock;
  PhysicsWorld world(scene, settings.world);
  out.observed_start = observeState(world, out.domain, observation).state;
  out.grasp_object = graspedObject(primitive, bindings);
  out.execution = executeTrajectory(
      world, out.plan.trajectory,
      out.grasp_object.empty() ? settings.execution : settlingInFull(settings.execution));
  out.executed = true;
  out.execution_seconds = clock.seconds();
  if (!out.grasp_object.empty()) {
    clock.restart();
    out.grasp = GraspTest(settings.grasp).run(world, out.grasp_object);
    out.grasp_seconds = clock.seconds();
    if (out.grasp->g < settings.min_grasp_steps)
      fail(out, "grasp did not hold",
           "the grasp of " + out.grasp_object + " held " + std::to_string(out.grasp->g) +
               " steps of the jiggle test, " + std::to_string(settings.min_grasp_steps) +
               " needed");
  }
  out.observed_end = observeState(world, out.domain, observation).state;

  if (bound) {
    const relational::CoverageChecker coverage(out.domain.rules);
    const relational::Covering covering = coverage.cover(out.observed_start, action);
    const auto match = std::find_if(desired.begin(), desired.end(), [&](const auto& d) {
      return !covering.by_default && d.first == covering.rule;
    });
    if (match == desired.end()) {
      // the observed start state is its own line of a report (observed_start), not part of this
      fail(out, "start not covered by the rule",
           "no rule for " + primitive.action() + " with the outcome '" + primitive.outcome() +
               "' (as at " + rule.where.str() + ") covers " +
               relational::toString(action, out.domain.symbols, out.domain.objects) +
               " in the observed start state");
    } else {
      out.outcome_observed = true;
      for (const Literal& l : match->second) {
        const relational::GroundAtom atom = relational::groundAtom(l, covering.sub);
        if (out.observed_end.holds(atom) != l.positive()) {
          out.outcome_observed = false;
          Literal ground = l;
          for (int i = 0; i < l.arity; ++i)
            ground.args[i] = relational::Term::object(relational::resolve(l.args[i], covering.sub));
          fail(out, "outcome not observed",
               relational::io::format(ground, out.domain.symbols, out.domain.objects) +
                   " does not hold in the observed end state");
        }
      }
    }
  }

  out.undisturbed = true;
  for (const ObjectOutcome& o : out.execution.objects) {
    if (o.knocked_over || o.moved) {
      out.undisturbed = false;
      // the links that touched it: what made the action fail
      std::string by;
      for (const ContactRecord& c : out.execution.contacts)
        if (c.object == o.name)
          by += (by.empty() ? ", touched by " : ", ") + c.link;
      fail(out, o.knocked_over ? "knocked over" : "moved",
           (o.knocked_over ? "knocked over " : "moved ") + o.name +
               fmt(" (by %.3f m, tilted %.2f rad", o.max_displacement, o.max_tilt) + by + ")");
    }
  }
  out.success = out.motion_success && out.outcome_observed && out.undisturbed &&
                (!out.grasp || out.grasp->g >= settings.min_grasp_steps);
  return out;
}

}  // namespace nidplan::sim
