#pragma once
// Which things of a scene touch: two objects, or an object and the robot at its start
// configuration. The generalisation experiment's perturbed scenes must have neither (thesis
// chapter V: objects must not touch; an object inside the hand at the start is no scene).

#include <string>

#include "nidplan/motion/scene.h"

namespace nidplan::motion {

/// Whether the shapes of two objects, at their poses, touch or overlap (FCL's narrow phase).
bool objectsTouch(const SceneObject& a, const SceneObject& b);

/// A target or obstacle object that touches a link of the robot, or the object the robot
/// holds, at the scene's start configuration; empty if none does.
std::string objectTouchingRobot(const Scene& scene);

}  // namespace nidplan::motion
