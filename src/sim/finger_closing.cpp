#include "nidplan/sim/finger_closing.h"

#include <algorithm>
#include <cmath>

#include "nidplan/sim/robot_hand.h"
#include "nidplan/util/error.h"

namespace nidplan::sim {
namespace {

struct FingerIndices {
  std::vector<int> dofs;
  std::vector<double> rates;
  std::vector<int> links;
  bool sliding = true;  // all its joints prismatic: a step moves it by as much
};

std::vector<FingerIndices> resolve(const PhysicsWorld& world, const FingerClosingSettings& s) {
  const motion::RobotModel& robot = world.robot();
  std::vector<FingerIndices> out;
  const std::vector<FingerSpec> specs = s.fingers.empty() ? robotFingers(robot) : s.fingers;
  for (const FingerSpec& f : specs) {
    if (f.joints.empty() || f.links.empty())
      throw util::InputError("a finger needs at least one joint and one link");
    if (!f.rates.empty() && f.rates.size() != f.joints.size())
      throw util::InputError("a finger needs one closing rate per joint, or none");
    FingerIndices ix;
    for (std::size_t k = 0; k < f.joints.size(); ++k) {
      ix.dofs.push_back(robot.dofIndex(f.joints[k]));
      ix.sliding =
          ix.sliding && robot.dofJoint(ix.dofs.back()).type == motion::JointType::Prismatic;
      ix.rates.push_back(f.rates.empty() ? 1.0 : f.rates[k]);
      if (!std::isfinite(ix.rates.back()))
        throw util::InputError("finger closing rates must be finite");
    }
    for (const std::string& l : f.links) {
      ix.links.push_back(robot.linkIndex(l));
      const auto& bodies = world.bodyLinks();
      if (std::find(bodies.begin(), bodies.end(), ix.links.back()) == bodies.end())
        throw util::InputError("finger link '" + l + "' has no collision shape");
    }
    out.push_back(ix);
  }
  return out;
}

}  // namespace

std::vector<FingerSpec> sdhFingers() {
  std::vector<FingerSpec> out;
  for (const std::string f : {"finger1", "finger2", "finger3"})
    out.push_back({{f + "_proximal_joint", f + "_distal_joint"},
                   {f + "_proximal", f + "_distal"},
                   {1.0, -1.0}});
  return out;
}

FingerClosingResult closeFingers(PhysicsWorld& world, const std::string& object,
                                 const FingerClosingSettings& settings) {
  if (!std::isfinite(settings.angle_step) || settings.angle_step <= 0.0 ||
      !std::isfinite(settings.squeeze_depth) || settings.squeeze_depth < 0.0 ||
      settings.max_increments < 0 || settings.max_increments > 100000 ||
      !std::isfinite(settings.touch_distance) || !std::isfinite(settings.finger_reach) ||
      settings.finger_reach <= 0.0)
    throw util::InputError("bad finger closing settings");
  const int target = world.objectIndex(object);
  const std::vector<FingerIndices> fingers = resolve(world, settings);
  const Eigen::VectorXd lower = world.robot().lowerLimits();
  const Eigen::VectorXd upper = world.robot().upperLimits();

  auto closest = [&](const FingerIndices& f) {
    double d = 1.0;
    for (int l : f.links)
      d = std::min(d, world.linkObjectDistance(l, target));
    return d;
  };
  // squeezing: a finger stops once it presses this deep into the object
  const double stop = settings.touch_distance - settings.squeeze_depth;
  FingerClosingResult result;
  result.touching.assign(fingers.size(), false);
  std::vector<bool> done(fingers.size(), false);
  std::vector<double> distance(fingers.size(), 0.0);
  Eigen::VectorXd q = world.configuration();
  auto observe = [&](std::size_t f) {
    distance[f] = closest(fingers[f]);
    result.touching[f] = distance[f] <= settings.touch_distance;
    done[f] = distance[f] <= stop;
  };
  for (std::size_t f = 0; f < fingers.size(); ++f)
    observe(f);

  for (int k = 0; k < settings.max_increments; ++k) {
    if (std::all_of(done.begin(), done.end(), [](bool d) { return d; }))
      break;
    for (std::size_t f = 0; f < fingers.size(); ++f) {
      if (done[f])
        continue;
      // Far from the object a finger may turn by as much as brings its farthest point to the
      // touch distance (few increments); near it, by angle_step (a precise squeeze). A sliding
      // finger moves by the gap, near it by as far as angle_step turns a finger's tip.
      const double gap = distance[f] - settings.touch_distance;
      const double scale = fingers[f].sliding ? settings.finger_reach : 1.0;
      double step = scale * std::max(settings.angle_step, gap / settings.finger_reach);
      // the finger stops as a whole once one of its joints is at a limit
      for (std::size_t j = 0; j < fingers[f].dofs.size(); ++j) {
        const int d = fingers[f].dofs[j];
        const double rate = fingers[f].rates[j];
        if (rate > 0.0)
          step = std::min(step, (upper[d] - q[d]) / rate);
        else if (rate < 0.0)
          step = std::min(step, (lower[d] - q[d]) / rate);
      }
      if (step <= 1e-9) {
        done[f] = true;  // at its limits without touching
        continue;
      }
      for (std::size_t j = 0; j < fingers[f].dofs.size(); ++j)
        q[fingers[f].dofs[j]] += step * fingers[f].rates[j];
    }
    world.resetConfiguration(q);
    for (std::size_t f = 0; f < fingers.size(); ++f)
      if (!done[f])
        observe(f);
  }
  result.configuration = q;
  result.touching_fingers =
      static_cast<int>(std::count(result.touching.begin(), result.touching.end(), true));
  return result;
}

}  // namespace nidplan::sim
