#pragma once
// What every viewer page's data holds (docs/viewer.md): the robot, the objects and the frames,
// posed by motion's kinematics and, where there is one, by the physics execution.

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/scene.h"
#include "nidplan/sim/execution.h"

namespace nidplan::view::detail {

/// To 1e-7 (m, or of a unit quaternion): far finer than the eye or the page's self-check
/// (1e-6) needs, and the shortest round-trip printing then writes at most 7 decimals.
double rounded(double x);
nlohmann::json pointJson(const Eigen::Vector3d& p);

class PageFrames {
 public:
  /// `dynamic`: the objects a physics execution moves, by name (ExecutionResult::objects);
  /// empty without physics: then an object in the hand (role held) moves with its link.
  /// `hand_link` (-1: none) and `hand_point` give the grasp centre whose path is drawn.
  PageFrames(const motion::Scene& scene, int hand_link, const Eigen::Vector3d& hand_point,
             const std::vector<std::string>& dynamic, double time_step);

  /// The frames an execution recorded (sim::ExecutionSettings::record_every), after those
  /// before; `action` (-1: none) is written into each.
  void addExecution(const sim::ExecutionResult& execution, int action);
  /// One frame per trajectory row over `duration` s (at least one: the scene's start).
  void addTrajectory(const Eigen::MatrixXd& trajectory, double duration, int action);
  int frameCount() const { return static_cast<int>(frames_.size()); }

  /// "physics", "robot", "objects" and "frames" into `data`.
  void writeTo(nlohmann::json& data) const;

 private:
  void addFrame(double t, int step, int row, const Eigen::VectorXd& q,
                const std::vector<Eigen::Isometry3d>& moving,
                const std::vector<sim::FrameContact>& contacts, int action);

  const motion::Scene* scene_;
  int hand_link_;
  Eigen::Vector3d hand_point_;
  double time_step_;
  std::vector<int> posed_;   // the links whose poses the frames give
  std::vector<int> moving_;  // the scene objects whose poses the frames give
  bool physics_;
  motion::Kinematics kin_;
  double next_t_ = 0.0;  // where the next execution's times start
  nlohmann::json frames_ = nlohmann::json::array();
};

/// The final targets of the primitive's position tasks, and the point d is measured to.
nlohmann::json targetsJson(const motion::Scene& scene, const motion::MotionPrimitive* primitive,
                           const std::map<std::string, std::string>& bindings,
                           const motion::MotionPlan& plan);
/// The contacts and the objects' outcomes of an execution.
nlohmann::json executionJson(const sim::ExecutionResult& execution);

}  // namespace nidplan::view::detail
