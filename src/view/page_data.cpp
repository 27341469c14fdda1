#include "page_data.h"

#include <algorithm>
#include <cmath>

namespace nidplan::view::detail {
namespace {

using nlohmann::json;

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
    case motion::CollisionShape::Kind::Mesh: {
      j["kind"] = "mesh";  // the triangles themselves, embedded: the page reads no file
      j["size"] = pointJson(s.size);
      json vertices = json::array(), triangles = json::array();
      for (const Eigen::Vector3d& v : s.mesh->mesh.vertices)
        for (int k = 0; k < 3; ++k)
          vertices.push_back(rounded(v[k]));
      for (const auto& t : s.mesh->mesh.triangles)
        for (int k = 0; k < 3; ++k)
          triangles.push_back(t[k]);
      j["vertices"] = vertices;
      j["triangles"] = triangles;
      break;
    }
  }
  return j;
}

}  // namespace

double rounded(double x) {
  const double r = std::round(x * 1e7) / 1e7;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

json pointJson(const Eigen::Vector3d& p) {
  return json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())});
}

PageFrames::PageFrames(const motion::Scene& scene, int hand_link, const Eigen::Vector3d& hand_point,
                       const std::vector<std::string>& dynamic, double time_step)
    : scene_(&scene),
      hand_link_(hand_link),
      hand_point_(hand_point),
      time_step_(time_step),
      physics_(!dynamic.empty()),
      kin_(*scene.robot, scene.robot_base) {
  const motion::RobotModel& robot = *scene.robot;
  for (int l = 0; l < robot.linkCount(); ++l)
    if (!robot.link(l).shapes.empty() || l == hand_link)
      posed_.push_back(l);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const motion::SceneObject& obj = scene.objects[o];
    const bool moves = physics_ ? std::count(dynamic.begin(), dynamic.end(), obj.name) > 0
                                : obj.role == motion::ObjectRole::Held && obj.held_by >= 0;
    if (moves)
      moving_.push_back(static_cast<int>(o));
  }
}

void PageFrames::addFrame(double t, int step, int row, const Eigen::VectorXd& q,
                          const std::vector<Eigen::Isometry3d>& moving,
                          const std::vector<sim::FrameContact>& contacts, int action) {
  kin_.update(q);
  json f;
  f["t"] = rounded(t);
  if (step >= 0)
    f["step"] = step;
  f["row"] = row;
  if (action >= 0)
    f["action"] = action;
  json links = json::array();
  for (int l : posed_)
    appendPose(links, kin_.linkPose(l));
  f["links"] = links;
  json objects = json::array();
  for (const Eigen::Isometry3d& p : moving)
    appendPose(objects, p);
  f["objects"] = objects;
  if (hand_link_ >= 0)
    f["hand"] = pointJson(kin_.pointPosition(hand_link_, hand_point_));
  if (!contacts.empty()) {
    json cs = json::array();
    for (const sim::FrameContact& c : contacts)
      cs.push_back({c.link, c.object, rounded(c.point.x()), rounded(c.point.y()),
                    rounded(c.point.z()), rounded(c.depth)});
    f["contacts"] = cs;
  }
  frames_.push_back(std::move(f));
}

void PageFrames::addExecution(const sim::ExecutionResult& ex, int action) {
  // each moving object's index in the execution's objects; -1: not there, it stays put
  std::vector<int> index;
  for (int o : moving_) {
    int k = -1;
    for (std::size_t e = 0; e < ex.objects.size(); ++e)
      if (ex.objects[e].name == scene_->objects[static_cast<std::size_t>(o)].name)
        k = static_cast<int>(e);
    index.push_back(k);
  }
  std::vector<int> scene_of(ex.objects.size(), -1);  // execution object -> scene object
  for (std::size_t e = 0; e < ex.objects.size(); ++e)
    for (std::size_t o = 0; o < scene_->objects.size(); ++o)
      if (scene_->objects[o].name == ex.objects[e].name)
        scene_of[e] = static_cast<int>(o);
  const double t0 = next_t_;
  for (const sim::ExecutionFrame& e : ex.frames) {
    std::vector<Eigen::Isometry3d> poses;
    for (std::size_t i = 0; i < moving_.size(); ++i)
      poses.push_back(index[i] >= 0 ? e.objects.at(static_cast<std::size_t>(index[i]))
                                    : scene_->objects[static_cast<std::size_t>(moving_[i])].pose());
    std::vector<sim::FrameContact> contacts;
    for (sim::FrameContact c : e.contacts) {
      c.object = scene_of.at(static_cast<std::size_t>(c.object));
      if (c.object >= 0)
        contacts.push_back(c);
    }
    const double t = t0 + e.step * time_step_;
    addFrame(t, e.step, e.row, e.configuration, poses, contacts, action);
    next_t_ = t + time_step_;
  }
}

void PageFrames::addTrajectory(const Eigen::MatrixXd& q, double duration, int action) {
  const int rows = static_cast<int>(q.rows());
  const double t0 = next_t_;
  for (int r = 0; r < std::max(rows, 1); ++r) {
    const Eigen::VectorXd c = rows > 0 ? Eigen::VectorXd(q.row(r).transpose()) : scene_->start;
    kin_.update(c);
    std::vector<Eigen::Isometry3d> poses;
    for (int o : moving_) {
      const motion::SceneObject& obj = scene_->objects[static_cast<std::size_t>(o)];
      poses.push_back(physics_ ? obj.pose() : kin_.linkPose(obj.held_by) * obj.held_offset);
    }
    const double t = t0 + (rows > 1 ? duration * r / (rows - 1) : 0.0);
    addFrame(t, -1, rows > 0 ? r : 0, c, poses, {}, action);
    next_t_ = t + time_step_;
  }
}

void PageFrames::writeTo(json& data) const {
  const motion::RobotModel& robot = *scene_->robot;
  data["physics"] = physics_;
  json links = json::array();
  for (const motion::Link& l : robot.links())
    links.push_back(l.name);
  json shapes = json::array();
  for (int l : posed_)
    for (const motion::CollisionShape& s : robot.link(l).shapes) {
      json j = shapeJson(s);
      j["link"] = l;
      j["origin"] = poseJson(s.origin);
      shapes.push_back(j);
    }
  data["robot"] = {{"name", robot.name()},
                   {"file", scene_->robot_file},
                   {"links", links},
                   {"posed", posed_},
                   {"shapes", shapes},
                   {"hand", hand_link_ >= 0 ? robot.link(hand_link_).name : std::string()}};
  json objects = json::array();
  for (std::size_t o = 0; o < scene_->objects.size(); ++o) {
    const motion::SceneObject& obj = scene_->objects[o];
    json j = shapeJson(obj.shape);
    j["name"] = obj.name;
    j["role"] = motion::roleName(obj.role);
    j["pose"] = poseJson(obj.pose());
    const auto m = std::find(moving_.begin(), moving_.end(), static_cast<int>(o));
    j["moving"] = m == moving_.end() ? -1 : static_cast<int>(m - moving_.begin());
    objects.push_back(j);
  }
  data["objects"] = objects;
  data["frames"] = frames_;
}

json targetsJson(const motion::Scene& scene, const motion::MotionPrimitive* primitive,
                 const std::map<std::string, std::string>& bindings,
                 const motion::MotionPlan& plan) {
  json targets = json::array();
  if (primitive != nullptr) {
    const motion::PrimitiveInstance instance = primitive->instantiate(scene, bindings);
    for (const motion::Task& task : instance.problem.tasks) {
      const auto spec =
          std::find_if(primitive->tasks().begin(), primitive->tasks().end(),
                       [&](const motion::TaskSpec& s) { return s.name == task.name; });
      if (spec == primitive->tasks().end() || spec->type != "position" ||
          task.targets.cols() != 3 || task.targets.rows() == 0)
        continue;
      const Eigen::Vector3d y = task.targets.row(task.targets.rows() - 1).transpose();
      targets.push_back({{"name", task.name}, {"link", spec->link}, {"position", pointJson(y)}});
    }
  }
  const motion::MeasureSettings& m = plan.measures.thresholds;
  if (m.distance_link >= 0)
    targets.push_back({{"name", "d"},
                       {"link", scene.robot->link(m.distance_link).name},
                       {"position", pointJson(m.target)}});
  return targets;
}

json executionJson(const sim::ExecutionResult& ex) {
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

}  // namespace nidplan::view::detail
