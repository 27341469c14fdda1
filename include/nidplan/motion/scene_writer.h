#pragma once
// A scene as the scenario YAML that Scene::fromFile reads (scene.h): what the integrated loop
// met at a step, kept as a scenario, so that the primitives are tuned and their success rates
// measured in the situations the robot is in.

#include <Eigen/Geometry>
#include <string>

#include "nidplan/motion/scene.h"

namespace nidplan::motion {

/// Roll, pitch and yaw of a rotation, as the scenario format and URDF take them
/// (R = Rz(yaw) Ry(pitch) Rx(roll)); at pitch +-pi/2, roll 0.
Eigen::Vector3d rpyOf(const Eigen::Matrix3d& rotation);

/// The scenario text of `scene`, to be written to `file` (the robot file's path is made
/// relative to its folder; with no file, absolute). Numbers are written exactly (the shortest text
/// of each double), so that fromFile gives back the same poses to rounding; joint values past a
/// limit by rounding are put on it. The table (the support named "table") goes under `table:`, any
/// other support in the list.
std::string sceneYaml(const Scene& scene, const std::string& file);

}  // namespace nidplan::motion
