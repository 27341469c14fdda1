#include "nidplan/motion/motion_report.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <sstream>

#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "yaml_reader.h"

namespace nidplan::motion {
namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string trajectoryCsv(const RobotModel& robot, const Eigen::MatrixXd& trajectory) {
  std::ostringstream out;
  out << "t";
  for (const std::string& name : robot.dofNames())
    out << "," << name;
  out << "\n";
  for (int t = 0; t < trajectory.rows(); ++t) {
    out << t;
    for (int j = 0; j < trajectory.cols(); ++j)
      out << "," << number(trajectory(t, j));
    out << "\n";
  }
  return out.str();
}

std::string measuresJson(const MotionPlan& plan) {
  const TrajectoryMeasures& m = plan.measures;
  std::ostringstream out;
  out << "{\"planner\": " << jsonString(plan.planner)
      << ", \"success\": " << (m.s ? "true" : "false") << ", \"d\": " << number(m.d)
      << ", \"c\": " << number(m.c) << ", \"m\": " << number(m.m) << ", \"l\": " << number(m.l)
      << ", \"i\": " << m.i << ", \"converged\": " << (plan.aico.converged ? "true" : "false")
      << ", \"aico_breakdown\": " << jsonString(plan.aico.breakdown)
      << ", \"collision_free\": " << (plan.collision_free ? "true" : "false")
      << ", \"seconds\": " << number(plan.seconds)
      << ", \"worst_pair\": " << jsonString(m.worst_pair)
      << ", \"fallback_message\": " << jsonString(plan.ompl.message)
      << ", \"fallback_checks\": " << plan.ompl.checks << ", \"via_times\": [";
  for (std::size_t k = 0; k < plan.ompl.via_times.size(); ++k)
    out << (k ? ", " : "") << plan.ompl.via_times[k];
  out << "]}\n";
  return out.str();
}

namespace {

// A tuned primitive (what `tune` writes as OUT/PRIMITIVE.tuned.yaml) given where precisions
// were asked for: its tunable precisions, which must be the primitive's own.
void applyTunedPrimitive(MotionPrimitive& primitive, const std::string& path) {
  const MotionPrimitive tuned = MotionPrimitive::fromFile(path);
  if (tuned.action() != primitive.action())
    throw util::InputError(path + ": a primitive of " + tuned.action() + ", not of " +
                           primitive.action());
  for (const util::Parameter& t : primitive.tunables()) {
    bool found = false;
    for (const util::Parameter& u : tuned.tunables())
      if (u.name == t.name) {
        primitive.setPrecision(t.name, u.value());
        found = true;
      }
    if (!found)
      throw util::InputError(path + ": the tuned primitive has no precision " + t.name);
  }
}

}  // namespace

void applyPrecisionsFile(MotionPrimitive& primitive, const std::string& path) {
  const YAML::Node root = loadYamlMap(path, "a precisions file (TASK.FIELD: value)");
  if (root["tasks"]) {
    applyTunedPrimitive(primitive, path);
    return;
  }
  for (const auto& kv : root) {
    const util::SourceLocation at{path, kv.first.Mark().line + 1, kv.first.Mark().column + 1};
    double value = 0;
    try {
      value = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw util::InputError(at, "expected a number");
    }
    try {
      primitive.setPrecision(kv.first.Scalar(), value);
    } catch (const util::InputError& e) {
      throw util::InputError(at, e.message());
    }
  }
}

}  // namespace nidplan::motion
