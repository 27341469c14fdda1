#include "nidplan/sim/execution.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "nidplan/sim/robot_hand.h"
#include "nidplan/util/error.h"

namespace nidplan::sim {
namespace {

constexpr long kMaxSteps = 1000000;

double tiltAngle(const Eigen::Isometry3d& start, const Eigen::Isometry3d& now) {
  const double c = start.linear().col(2).dot(now.linear().col(2));
  return std::acos(std::clamp(c, -1.0, 1.0));
}

void checkInput(const PhysicsWorld& world, const Eigen::MatrixXd& trajectory,
                const ExecutionSettings& s) {
  if (trajectory.rows() < 1 || trajectory.cols() != world.robot().dof())
    throw util::InputError("a trajectory needs at least one row of " +
                           std::to_string(world.robot().dof()) + " values, got " +
                           std::to_string(trajectory.rows()) + " x " +
                           std::to_string(trajectory.cols()));
  if (!trajectory.allFinite())
    throw util::InputError("the trajectory has values that are not finite");
  if (!std::isfinite(s.duration) || s.duration < 0.0 || !std::isfinite(s.move_tolerance) ||
      s.move_tolerance < 0.0 || !std::isfinite(s.tilt_threshold) || s.tilt_threshold < 0.0 ||
      !std::isfinite(s.contact_distance) || s.settle_steps < 0 || s.release_steps < 1 ||
      s.record_every < 0 || !(s.unstable_speed > 0.0) || s.rest_steps < 0 ||
      !(s.rest_speed > 0.0) || !(s.rest_turn > 0.0) || !std::isfinite(s.rest_speed) ||
      !std::isfinite(s.rest_turn))
    throw util::InputError("bad execution settings");
  const double steps = s.duration / world.settings().time_step;
  if (steps + s.settle_steps + s.release_steps + static_cast<double>(trajectory.rows()) > kMaxSteps)
    throw util::InputError("the execution would take more than 10^6 physics steps");
}

/// Whether every dynamic object that is not held moves slower than the settings' rest speeds.
bool allAtRest(const PhysicsWorld& world, const std::vector<int>& dynamic,
               const ExecutionSettings& s) {
  return std::all_of(dynamic.begin(), dynamic.end(), [&](int o) {
    return world.isHeld(o) || (world.objectLinearVelocity(o).norm() < s.rest_speed &&
                               world.objectAngularVelocity(o).norm() < s.rest_turn);
  });
}

// The settings' release posture, or, when it names none of the robot's joints (another
// robot's hand), its fingers opened from where they are.
std::map<std::string, double> releasePosture(const PhysicsWorld& world,
                                             const ExecutionSettings& s) {
  const std::vector<std::string> joints = world.robot().dofNames();
  for (const auto& entry : s.release_posture)
    if (std::find(joints.begin(), joints.end(), entry.first) != joints.end())
      return s.release_posture;
  return openedFingers(world.robot(), world.configuration());
}

}  // namespace

std::map<std::string, double> sdhOpenHand() {
  std::map<std::string, double> q;
  for (const char* f : {"finger1", "finger2", "finger3"}) {
    q[std::string(f) + "_proximal_joint"] = -0.5;
    q[std::string(f) + "_distal_joint"] = 0.5;
  }
  return q;
}

void movePosture(PhysicsWorld& world, const std::map<std::string, double>& posture, int steps,
                 const std::function<void()>& after_step) {
  if (steps < 1)
    throw util::InputError("a posture change needs at least one step");
  const Eigen::VectorXd from = world.configuration();
  Eigen::VectorXd to = from;
  const std::vector<std::string> joints = world.robot().dofNames();
  for (const auto& [joint, angle] : posture) {
    if (std::find(joints.begin(), joints.end(), joint) == joints.end())
      continue;  // another robot's hand: it stays as it is
    const int i = world.robot().dofIndex(joint);
    const motion::Joint& j = world.robot().dofJoint(i);
    to[i] = std::clamp(angle, j.lower, j.upper);
  }
  for (int k = 1; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    world.setConfiguration((1.0 - f) * from + f * to);
    world.step();
    if (after_step)
      after_step();
  }
}

ExecutionSettings settlingInFull(ExecutionSettings settings) {
  settings.rest_steps = 0;
  return settings;
}

Eigen::VectorXd interpolateTrajectory(const Eigen::MatrixXd& trajectory, double u) {
  const int last = static_cast<int>(trajectory.rows()) - 1;
  if (last < 0)
    throw util::InputError("an empty trajectory has no configuration");
  u = std::clamp(u, 0.0, static_cast<double>(last));
  const int i = std::min(static_cast<int>(std::floor(u)), std::max(last - 1, 0));
  if (last == 0)
    return trajectory.row(0).transpose();
  const double f = u - i;
  return ((1.0 - f) * trajectory.row(i) + f * trajectory.row(i + 1)).transpose();
}

ExecutionResult executeTrajectory(PhysicsWorld& world, const Eigen::MatrixXd& trajectory,
                                  const ExecutionSettings& settings) {
  checkInput(world, trajectory, settings);
  const int segments = static_cast<int>(trajectory.rows()) - 1;
  const int motion_steps = std::max(
      segments, static_cast<int>(std::lround(settings.duration / world.settings().time_step)));

  ExecutionResult result;
  std::vector<int> dynamic;
  for (int o = 0; o < world.objectCount(); ++o) {
    if (world.isStatic(o))
      continue;
    dynamic.push_back(o);
    ObjectOutcome out;
    out.name = world.object(o).name;
    out.start = world.objectPose(o);
    out.held = world.isHeld(o);
    result.objects.push_back(out);
  }
  // where each object's displacement and tilt count from: its start, or where it was let go
  std::vector<Eigen::Isometry3d> released;
  for (const ObjectOutcome& o : result.objects)
    released.push_back(o.start);
  std::vector<Eigen::Vector3d> last;  // each object's centre at the step before
  for (const ObjectOutcome& o : result.objects)
    last.push_back(o.start.translation());
  const double dt = world.settings().time_step;
  std::map<std::pair<int, int>, ContactRecord> records;
  std::map<int, int> dynamic_index;  // world object -> index into result.objects
  for (std::size_t k = 0; k < dynamic.size(); ++k)
    dynamic_index[dynamic[k]] = static_cast<int>(k);
  const bool recording = settings.record_every > 0;
  std::map<std::pair<int, int>, FrameContact> pending;  // contacts since the last frame
  auto record = [&](int step, int row) {
    ExecutionFrame f;
    f.step = step;
    f.row = row;
    f.configuration = world.configuration();
    for (int o : dynamic)
      f.objects.push_back(world.objectPose(o));
    for (const auto& [pair, c] : pending)
      f.contacts.push_back(c);
    pending.clear();
    result.frames.push_back(std::move(f));
  };
  auto observe = [&](int step) {
    std::map<std::pair<int, int>, std::pair<double, double>> now;  // depth, impulse
    for (const LinkObjectContact& c : world.linkObjectContacts(settings.contact_distance)) {
      auto& v = now[{c.link, c.object}];
      v.first = std::max(v.first, c.depth);
      v.second = std::max(v.second, c.impulse);
      const auto d = dynamic_index.find(c.object);
      if (!recording || d == dynamic_index.end())
        continue;
      FrameContact& p = pending[{c.link, d->second}];
      if (p.link < 0 || c.depth > p.depth)
        p = {c.link, d->second, c.depth, c.point};
    }
    for (const auto& [pair, v] : now) {
      ContactRecord& r = records[pair];
      if (r.steps == 0) {
        r.link = world.robot().link(pair.first).name;
        r.object = world.object(pair.second).name;
        r.first_step = step;
      }
      ++r.steps;
      r.max_depth = std::max(r.max_depth, v.first);
      r.max_impulse = std::max(r.max_impulse, v.second);
    }
    for (std::size_t k = 0; k < dynamic.size(); ++k) {
      ObjectOutcome& out = result.objects[k];
      const Eigen::Isometry3d pose = world.objectPose(dynamic[k]), &from = released[k];
      const double speed = (pose.translation() - last[k]).norm() / dt;
      last[k] = pose.translation();
      if (out.held && world.isHeld(dynamic[k]))
        continue;  // carried by the hand
      out.max_speed = std::max(out.max_speed, speed);
      out.max_displacement =
          std::max(out.max_displacement, (pose.translation() - from.translation()).norm());
      out.max_tilt = std::max(out.max_tilt, tiltAngle(from, pose));
    }
  };

  world.resetConfiguration(trajectory.row(0).transpose());
  int step = 0;
  if (recording)
    record(0, 0);
  int next_row = 1;  // the row whose frame comes next
  for (int k = 1; k <= motion_steps; ++k) {
    const double u = static_cast<double>(k) * segments / motion_steps;
    world.setConfiguration(interpolateTrajectory(trajectory, u));
    world.step();
    observe(++step);
    // at most one row a step: there are at least as many steps as segments
    if (recording && next_row <= segments && u >= next_row)
      record(step, next_row++);
  }
  const int motion_end = step;
  auto observeAndRecord = [&] {
    observe(++step);
    if (recording && (step - motion_end) % settings.record_every == 0)
      record(step, -1);
  };
  std::vector<int> held;
  for (int o : dynamic)
    if (world.isHeld(o))
      held.push_back(o);
  if (!held.empty() && settings.release_held) {
    // open the hand, still holding, then let go
    movePosture(world, releasePosture(world, settings), settings.release_steps, observeAndRecord);
    // from now on a released object's displacement and tilt count from where it was let go
    for (int o : held)
      world.release(o);
    for (std::size_t k = 0; k < dynamic.size(); ++k)
      if (result.objects[k].held) {
        released[k] = world.objectPose(dynamic[k]);
        result.objects[k].max_displacement = result.objects[k].max_tilt = 0.0;
      }
  }
  int at_rest = 0;  // steps in a row with every object at rest
  while (result.settle_steps < settings.settle_steps) {
    world.step();
    ++result.settle_steps;
    observeAndRecord();
    at_rest = allAtRest(world, dynamic, settings) ? at_rest + 1 : 0;
    if (settings.rest_steps > 0 && at_rest >= settings.rest_steps)
      break;
  }
  if (recording && result.frames.back().step != step)
    record(step, -1);

  result.steps = step;
  result.final_configuration = world.configuration();
  for (auto& [pair, r] : records)
    result.contacts.push_back(r);
  std::sort(result.contacts.begin(), result.contacts.end(),
            [](const ContactRecord& a, const ContactRecord& b) {
              return std::tie(a.link, a.object) < std::tie(b.link, b.object);
            });
  for (std::size_t k = 0; k < dynamic.size(); ++k) {
    ObjectOutcome& out = result.objects[k];
    out.final = world.objectPose(dynamic[k]);
    out.moved = !out.held && out.max_displacement > settings.move_tolerance;
    out.knocked_over = out.max_tilt > settings.tilt_threshold;
    out.unstable = out.max_speed > settings.unstable_speed;
  }
  return result;
}

bool ExecutionResult::anyMoved() const {
  return std::any_of(objects.begin(), objects.end(), [](const auto& o) { return o.moved; });
}

bool ExecutionResult::unstable() const {
  return std::any_of(objects.begin(), objects.end(), [](const auto& o) { return o.unstable; });
}

bool ExecutionResult::anyKnockedOver() const {
  return std::any_of(objects.begin(), objects.end(), [](const auto& o) { return o.knocked_over; });
}

const ObjectOutcome& ExecutionResult::object(const std::string& name) const {
  for (const ObjectOutcome& o : objects)
    if (o.name == name)
      return o;
  throw util::InputError("the execution has no dynamic object '" + name + "'");
}

std::vector<std::string> ExecutionResult::reportLines() const {
  std::vector<std::string> lines;
  for (const ObjectOutcome& o : objects) {
    if (!o.unstable)
      continue;
    std::ostringstream s;
    s << "warning: the physics is unstable: " << o.name << " reached " << o.max_speed
      << " m/s, faster than any push (a blow-up of the contact solver; the outcome below is "
         "the simulator's, not the motion's)";
    lines.push_back(s.str());
  }
  for (const ContactRecord& c : contacts) {
    std::ostringstream s;
    s << "contact " << c.link << " - " << c.object << ": depth " << c.max_depth << " m, impulse "
      << c.max_impulse << " N s, " << c.steps << " steps from step " << c.first_step;
    lines.push_back(s.str());
  }
  for (const ObjectOutcome& o : objects) {
    if (!o.moved && !o.knocked_over)
      continue;
    std::ostringstream s;
    s << (o.knocked_over ? "knocked over " : "moved ") << o.name << ": displaced "
      << o.max_displacement << " m, tilted " << o.max_tilt << " rad";
    lines.push_back(s.str());
  }
  return lines;
}

}  // namespace nidplan::sim
