#include "nidplan/sim/finger_closing.h"

#include <algorithm>
#include <cmath>

#include "nidplan/util/error.h"

namespace nidplan::sim {
namespace {

struct FingerIndices {
  std::vector<int> dofs;
  std::vector<int> links;
};

std::vector<FingerIndices> resolve(const PhysicsWorld& world, const FingerClosingSettings& s) {
  const motion::RobotModel& robot = world.robot();
  std::vector<FingerIndices> out;
  for (const FingerSpec& f : s.fingers) {
    if (f.joints.empty() || f.links.empty())
      throw util::InputError("a finger needs at least one joint and one link");
    FingerIndices ix;
    for (const std::string& j : f.joints)
      ix.dofs.push_back(robot.dofIndex(j));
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
  return {
      {{"finger1_proximal_joint", "finger1_distal_joint"}, {"finger1_proximal", "finger1_distal"}},
      {{"finger2_proximal_joint", "finger2_distal_joint"}, {"finger2_proximal", "finger2_distal"}},
      {{"finger3_proximal_joint", "finger3_distal_joint"}, {"finger3_proximal", "finger3_distal"}}};
}

FingerClosingResult closeFingers(PhysicsWorld& world, const std::string& object,
                                 const FingerClosingSettings& settings) {
  if (!std::isfinite(settings.angle_step) || settings.angle_step <= 0.0 ||
      !std::isfinite(settings.squeeze_depth) || settings.squeeze_depth < 0.0 ||
      settings.max_increments < 0 || settings.max_increments > 100000 ||
      !std::isfinite(settings.touch_distance))
    throw util::InputError("bad finger closing settings");
  const int target = world.objectIndex(object);
  const std::vector<FingerIndices> fingers = resolve(world, settings);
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
  Eigen::VectorXd q = world.configuration();
  for (std::size_t f = 0; f < fingers.size(); ++f) {
    const double d = closest(fingers[f]);
    result.touching[f] = d <= settings.touch_distance;
    done[f] = d <= stop;
  }

  for (int k = 0; k < settings.max_increments; ++k) {
    if (std::all_of(done.begin(), done.end(), [](bool d) { return d; }))
      break;
    for (std::size_t f = 0; f < fingers.size(); ++f) {
      if (done[f])
        continue;
      bool turned = false;
      for (int d : fingers[f].dofs) {
        const double next = std::min(q[d] + settings.angle_step, upper[d]);
        turned = turned || next > q[d];
        q[d] = next;
      }
      if (!turned)
        done[f] = true;  // at its limits without touching
    }
    world.resetConfiguration(q);
    for (std::size_t f = 0; f < fingers.size(); ++f) {
      if (done[f])
        continue;
      const double d = closest(fingers[f]);
      result.touching[f] = d <= settings.touch_distance;
      done[f] = d <= stop;
    }
  }
  result.configuration = q;
  result.touching_fingers =
      static_cast<int>(std::count(result.touching.begin(), result.touching.end(), true));
  return result;
}

}  // namespace nidplan::sim
