#include "nidplan/motion/trajectory_measures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nidplan::motion {

double limitMeasure(const Joint& joint, double q, double margin) {
  if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper))
    return 0.0;
  const double mr = margin * (joint.upper - joint.lower);
  return std::max({0.0, (joint.lower + mr - q) / mr, (q - joint.upper + mr) / mr});
}

double finalDistance(const KinematicWorld& world, const MeasureSettings& settings) {
  if (settings.distance_link < 0)
    return 0.0;
  return (world.kinematics().pointPosition(settings.distance_link, settings.distance_point) -
          settings.target)
      .norm();
}

TrajectoryMeasures measureTrajectory(KinematicWorld& world, const Eigen::MatrixXd& trajectory,
                                     int iterations, const MeasureSettings& settings) {
  TrajectoryMeasures out;
  out.i = iterations;
  const RobotModel& robot = world.robot();
  const int T = static_cast<int>(trajectory.rows()) - 1;
  for (int t = 0; t <= T; ++t) {
    const Eigen::VectorXd q = trajectory.row(t).transpose();
    if (t > 0)
      out.l += (trajectory.row(t) - trajectory.row(t - 1)).norm();
    for (int j = 0; j < robot.dof(); ++j)
      out.m = std::max(out.m, limitMeasure(robot.dofJoint(j), q[j], settings.limit_margin));
    world.setConfiguration(q);
    const CollisionWorld& cw = world.collisions();
    for (const auto& [pair, p] : cw.closePairs(settings.collision_margin)) {
      const double c = 1.0 - p.distance / settings.collision_margin;
      if (c > out.c) {
        out.c = c;
        out.worst_pair = cw.body(pair.a).name + " - " + cw.body(pair.b).name;
      }
    }
    if (t == T)
      out.d = finalDistance(world, settings);
  }
  out.thresholds = settings;
  out.s = out.c < settings.max_collision && out.m < settings.max_limits &&
          out.d < settings.max_distance && out.i < settings.max_iterations;
  return out;
}

namespace {

// A limit of eq. 4.20: the measure must stay below it.
struct Limit {
  const char* name;
  const char* format;  // the broken limit's text, of (value, limit)
  double value, limit;
  bool broken() const { return !(value < limit); }
};

std::vector<Limit> limitsOf(const TrajectoryMeasures& t) {
  const MeasureSettings& th = t.thresholds;
  return {{"max_distance", "d = %.4f m >= max_distance %g", t.d, th.max_distance},
          {"max_collision", "c = %.3f >= max_collision %g", t.c, th.max_collision},
          {"max_limits", "m = %.3f >= max_limits %g", t.m, th.max_limits},
          {"max_iterations", "i = %.0f >= max_iterations %g", static_cast<double>(t.i),
           static_cast<double>(th.max_iterations)}};
}

}  // namespace

std::vector<std::string> TrajectoryMeasures::brokenThresholds() const {
  std::vector<std::string> out;
  for (const Limit& limit : limitsOf(*this))
    if (limit.broken()) {
      char line[96];
      std::snprintf(line, sizeof line, limit.format, limit.value, limit.limit);
      out.push_back(line);
    }
  return out;
}

std::string TrajectoryMeasures::brokenLimits() const {
  std::string text;
  for (const Limit& limit : limitsOf(*this))
    if (limit.broken())
      text += (text.empty() ? "" : ", ") + std::string(limit.name);
  return text;
}

std::string TrajectoryMeasures::brokenText() const {
  std::string text;
  for (const std::string& b : brokenThresholds())
    text += (text.empty() ? "" : ", ") + b;
  return text;
}

}  // namespace nidplan::motion
