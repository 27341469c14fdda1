#include "nidplan/view/trajectory_page.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "nidplan/motion/motion_report.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "page_data.h"

namespace nidplan::view {
namespace {

using nlohmann::json;

bool hasPhysicsFrames(const TrajectoryPageInput& in) {
  return in.trial != nullptr && in.trial->executed && !in.trial->execution.frames.empty();
}

void checkInput(const TrajectoryPageInput& in) {
  if (in.scene == nullptr || in.scene->robot == nullptr || in.plan == nullptr)
    throw std::invalid_argument("a trajectory page needs a scene with its robot and a plan");
  const motion::RobotModel& robot = *in.scene->robot;
  const Eigen::MatrixXd& q = in.plan->trajectory;
  if (q.rows() > 0 && q.cols() != robot.dof())
    throw util::InputError("the trajectory has " + std::to_string(q.cols()) +
                           " columns, and the robot " + robot.name() + " of " + in.scene->file +
                           " has " + std::to_string(robot.dof()) + " joints");
  if (!q.allFinite())
    throw util::InputError("the trajectory has values that are not finite");
}

json verdictJson(const TrajectoryPageInput& in) {
  json v;
  const motion::TrajectoryMeasures& m = in.plan->measures;
  if (in.trial != nullptr && in.trial->executed) {
    const sim::TrialResult& t = *in.trial;
    v["success"] = t.success;
    v["text"] = t.success ? "action succeeded" : "action failed";
    v["failures"] = t.failures;
    v["failure_kind"] = t.failure_kind;
    v["report"] = t.execution.reportLines();
    if (t.grasp)
      v["grasp"] = {{"object", t.grasp_object}, {"g", t.grasp->g}, {"held", t.grasp->held}};
  } else if (in.measured) {
    v["success"] = m.s;
    v["text"] = m.s ? "eq. 4.20 holds (not executed)" : "eq. 4.20 fails (not executed)";
    v["failures"] = m.brokenThresholds();
    v["report"] = json::array();
  } else {
    v["success"] = nullptr;  // neither judged nor executed
    v["text"] = "not judged";
    v["failures"] = json::array();
    v["report"] = json::array();
  }
  if (!in.verdict.empty())
    v["text"] = in.verdict;
  return v;
}

}  // namespace

std::string trajectoryPageData(const TrajectoryPageInput& in) {
  checkInput(in);
  const motion::Scene& scene = *in.scene;
  const motion::MeasureSettings& measure = in.plan->measures.thresholds;
  std::vector<std::string> dynamic;
  if (hasPhysicsFrames(in))
    for (const sim::ObjectOutcome& o : in.trial->execution.objects)
      dynamic.push_back(o.name);
  detail::PageFrames frames(scene, measure.distance_link, measure.distance_point, dynamic,
                            in.time_step);
  if (hasPhysicsFrames(in))
    frames.addExecution(in.trial->execution, -1);
  else
    frames.addTrajectory(in.plan->trajectory, in.duration, -1);

  json data;
  data["schema"] = kPageSchema;
  data["title"] = in.title;
  data["scene"] = scene.file;
  frames.writeTo(data);
  data["targets"] = detail::targetsJson(scene, in.primitive, in.bindings, *in.plan);
  if (in.measured)
    data["measures"] = json::parse(motion::measuresJson(*in.plan));
  data["verdict"] = verdictJson(in);
  if (in.trial != nullptr && in.trial->executed)
    data["execution"] = detail::executionJson(in.trial->execution);
  return data.dump();
}

std::string trajectoryPage(const TrajectoryPageInput& input) {
  return pageAround(input.title, trajectoryPageData(input));
}

void writeTrajectoryPage(const std::string& path, const TrajectoryPageInput& input) {
  util::writeFileAtomically(path, trajectoryPage(input));
}

}  // namespace nidplan::view
