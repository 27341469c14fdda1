#include "nidplan/view/trajectory_page.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

namespace nidplan::view {
namespace {

using nlohmann::json;

// To 1e-7 (m, or of a unit quaternion): far finer than the eye or the page's self-check
// (1e-6) needs, and the shortest round-trip printing then writes at most 7 decimals.
double rounded(double x) {
  const double r = std::round(x * 1e7) / 1e7;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

void appendPose(json& a, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  Eigen::Quaterniond q(pose.rotation());
  q.normalize();
  if (q.w() < 0.0)
    q.coeffs() *= -1.0;
  for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()})
    a.push_back(rounded(v));
}

json poseJson(const Eigen::Isometry3d& pose) {
  json a = json::array();
  appendPose(a, pose);
  return a;
}

json pointJson(const Eigen::Vector3d& p) {
  return json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())});
}

json shapeJson(const motion::CollisionShape& s) {
  json j;
  switch (s.kind) {
    case motion::CollisionShape::Kind::Box:
      j["kind"] = "box";
      j["size"] = pointJson(s.size);
      break;
    case motion::CollisionShape::Kind::Cylinder:
      j["kind"] = "cylinder";  // radius, length; its axis along the local z
      j["size"] = json::array({rounded(s.size[0]), rounded(s.size[1])});
      break;
    case motion::CollisionShape::Kind::Sphere:
      j["kind"] = "sphere";
      j["size"] = json::array({rounded(s.size[0])});
      break;
  }
  return j;
}

// One moment the page shows: the robot's configuration, the poses of the objects that move
// (in the order of `moving`), and the contacts since the frame before.
struct Frame {
  double t = 0.0;
  int step = -1;  // physics step; -1 without physics
  int row = -1;   // trajectory row; -1 after the trajectory
  Eigen::VectorXd q;
  std::vector<Eigen::Isometry3d> moving;
  std::vector<sim::FrameContact> contacts;  // object: an index into the scene's objects
};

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

// The scene objects whose pose changes, and every frame.
std::vector<Frame> makeFrames(const TrajectoryPageInput& in, std::vector<int>& moving) {
  const motion::Scene& scene = *in.scene;
  std::vector<Frame> frames;
  moving.clear();
  if (hasPhysicsFrames(in)) {
    const sim::ExecutionResult& ex = in.trial->execution;
    std::vector<int> scene_of(ex.objects.size(), -1);  // execution object -> scene object
    for (std::size_t k = 0; k < ex.objects.size(); ++k)
      for (std::size_t o = 0; o < scene.objects.size(); ++o)
        if (scene.objects[o].name == ex.objects[k].name)
          scene_of[k] = static_cast<int>(o);
    std::vector<std::size_t> order;  // execution objects in scene order
    for (std::size_t o = 0; o < scene.objects.size(); ++o)
      for (std::size_t k = 0; k < ex.objects.size(); ++k)
        if (scene_of[k] == static_cast<int>(o)) {
          moving.push_back(static_cast<int>(o));
          order.push_back(k);
        }
    for (const sim::ExecutionFrame& e : ex.frames) {
      Frame f;
      f.t = e.step * in.time_step;
      f.step = e.step;
      f.row = e.row;
      f.q = e.configuration;
      for (std::size_t k : order)
        f.moving.push_back(e.objects.at(k));
      for (sim::FrameContact c : e.contacts) {
        c.object = scene_of.at(static_cast<std::size_t>(c.object));
        if (c.object >= 0)
          f.contacts.push_back(c);
      }
      frames.push_back(std::move(f));
    }
    return frames;
  }
  // without physics: the trajectory's rows, a held object carried by its link
  for (std::size_t o = 0; o < scene.objects.size(); ++o)
    if (scene.objects[o].role == motion::ObjectRole::Held && scene.objects[o].held_by >= 0)
      moving.push_back(static_cast<int>(o));
  const Eigen::MatrixXd& q = in.plan->trajectory;
  const int rows = static_cast<int>(q.rows());
  motion::Kinematics kin(*scene.robot, scene.robot_base);
  for (int r = 0; r < std::max(rows, 1); ++r) {
    Frame f;
    f.row = rows > 0 ? r : 0;
    f.t = rows > 1 ? in.duration * r / (rows - 1) : 0.0;
    f.q = rows > 0 ? Eigen::VectorXd(q.row(r).transpose()) : scene.start;
    kin.update(f.q);
    for (int o : moving) {
      const motion::SceneObject& obj = scene.objects[static_cast<std::size_t>(o)];
      f.moving.push_back(kin.linkPose(obj.held_by) * obj.held_offset);
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

json targetsJson(const TrajectoryPageInput& in) {
  json targets = json::array();
  if (in.primitive != nullptr) {
    const motion::PrimitiveInstance instance = in.primitive->instantiate(*in.scene, in.bindings);
    for (const motion::Task& task : instance.problem.tasks) {
      const auto spec =
          std::find_if(in.primitive->tasks().begin(), in.primitive->tasks().end(),
                       [&](const motion::TaskSpec& s) { return s.name == task.name; });
      if (spec == in.primitive->tasks().end() || spec->type != "position" ||
          task.targets.cols() != 3 || task.targets.rows() == 0)
        continue;
      const Eigen::Vector3d y = task.targets.row(task.targets.rows() - 1).transpose();
      targets.push_back({{"name", task.name}, {"link", spec->link}, {"position", pointJson(y)}});
    }
  }
  const motion::MeasureSettings& m = in.plan->measures.thresholds;
  if (m.distance_link >= 0)
    targets.push_back({{"name", "d"},
                       {"link", in.scene->robot->link(m.distance_link).name},
                       {"position", pointJson(m.target)}});
  return targets;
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
  } else {
    v["success"] = m.s;
    v["text"] = m.s ? "eq. 4.20 holds (not executed)" : "eq. 4.20 fails (not executed)";
    v["failures"] = m.brokenThresholds();
    v["report"] = json::array();
  }
  return v;
}

json executionJson(const TrajectoryPageInput& in) {
  const sim::ExecutionResult& ex = in.trial->execution;
  json contacts = json::array();
  for (const sim::ContactRecord& c : ex.contacts)
    contacts.push_back({{"link", c.link},
                        {"object", c.object},
                        {"first_step", c.first_step},
                        {"steps", c.steps},
                        {"max_depth", c.max_depth},
                        {"max_impulse", c.max_impulse}});
  json objects = json::array();
  for (const sim::ObjectOutcome& o : ex.objects)
    objects.push_back({{"name", o.name},
                       {"held", o.held},
                       {"moved", o.moved},
                       {"knocked_over", o.knocked_over},
                       {"unstable", o.unstable},
                       {"max_displacement", rounded(o.max_displacement)},
                       {"max_tilt", rounded(o.max_tilt)}});
  return {{"steps", ex.steps}, {"contacts", contacts}, {"objects", objects}};
}

}  // namespace

std::string trajectoryPageData(const TrajectoryPageInput& in) {
  checkInput(in);
  const motion::Scene& scene = *in.scene;
  const motion::RobotModel& robot = *scene.robot;
  const motion::MeasureSettings& measure = in.plan->measures.thresholds;

  // the links drawn (those with shapes) and the grasp centre's
  std::vector<int> posed;
  for (int l = 0; l < robot.linkCount(); ++l)
    if (!robot.link(l).shapes.empty() || l == measure.distance_link)
      posed.push_back(l);

  json data;
  data["schema"] = kPageSchema;
  data["title"] = in.title;
  data["scene"] = scene.file;
  data["physics"] = hasPhysicsFrames(in);
  json links = json::array();
  for (const motion::Link& l : robot.links())
    links.push_back(l.name);
  json shapes = json::array();
  for (int l : posed)
    for (const motion::CollisionShape& s : robot.link(l).shapes) {
      json j = shapeJson(s);
      j["link"] = l;
      j["origin"] = poseJson(s.origin);
      shapes.push_back(j);
    }
  data["robot"] = {{"name", robot.name()},
                   {"file", scene.robot_file},
                   {"links", links},
                   {"posed", posed},
                   {"shapes", shapes},
                   {"hand", measure.distance_link >= 0 ? robot.link(measure.distance_link).name
                                                       : std::string()}};

  std::vector<int> moving;
  const std::vector<Frame> frames = makeFrames(in, moving);
  json objects = json::array();
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const motion::SceneObject& obj = scene.objects[o];
    json j = shapeJson(obj.shape);
    j["name"] = obj.name;
    j["role"] = motion::roleName(obj.role);
    j["pose"] = poseJson(obj.pose());
    const auto m = std::find(moving.begin(), moving.end(), static_cast<int>(o));
    j["moving"] = m == moving.end() ? -1 : static_cast<int>(m - moving.begin());
    objects.push_back(j);
  }
  data["objects"] = objects;

  motion::Kinematics kin(robot, scene.robot_base);
  json frames_json = json::array();
  for (const Frame& f : frames) {
    kin.update(f.q);
    json fj;
    fj["t"] = rounded(f.t);
    if (f.step >= 0)
      fj["step"] = f.step;
    fj["row"] = f.row;
    json link_poses = json::array();
    for (int l : posed)
      appendPose(link_poses, kin.linkPose(l));
    fj["links"] = link_poses;
    json object_poses = json::array();
    for (const Eigen::Isometry3d& p : f.moving)
      appendPose(object_poses, p);
    fj["objects"] = object_poses;
    if (measure.distance_link >= 0)
      fj["hand"] = pointJson(kin.pointPosition(measure.distance_link, measure.distance_point));
    if (!f.contacts.empty()) {
      json cs = json::array();
      for (const sim::FrameContact& c : f.contacts)
        cs.push_back({c.link, c.object, rounded(c.point.x()), rounded(c.point.y()),
                      rounded(c.point.z()), rounded(c.depth)});
      fj["contacts"] = cs;
    }
    frames_json.push_back(fj);
  }
  data["frames"] = frames_json;
  data["targets"] = targetsJson(in);
  data["measures"] = json::parse(motion::measuresJson(*in.plan));
  data["verdict"] = verdictJson(in);
  if (in.trial != nullptr && in.trial->executed)
    data["execution"] = executionJson(in);
  return data.dump();
}

std::string trajectoryPage(const TrajectoryPageInput& input) {
  return pageAround(input.title, trajectoryPageData(input));
}

void writeTrajectoryPage(const std::string& path, const TrajectoryPageInput& input) {
  util::writeFileAtomically(path, trajectoryPage(input));
}

}  // namespace nidplan::view
