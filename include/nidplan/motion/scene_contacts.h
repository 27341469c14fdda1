#pragma once
// Which things of a scene touch: two objects, or an object and the robot at its start
// configuration. The generalisation experiment's perturbed scenes must have neither (thesis
// chapter V: objects must not touch; an object inside the hand at the start is no scene).

#include <string>
#include <utility>

#include "nidplan/motion/scene.h"

namespace nidplan::motion {

/// Whether the shapes of two objects, at their poses, touch or overlap (FCL's narrow phase).
bool objectsTouch(const SceneObject& a, const SceneObject& b);

/// How deep the shapes of two objects overlap at their poses (FCL's contact depth); 0 when
/// they are apart or only touch (a cylinder standing on the table).
double objectOverlap(const SceneObject& a, const SceneObject& b);

/// What a free object stands on: `below`, the index of the nearest object beneath it (one whose
/// centre is lower and whose horizontal extent overlaps this one's; a held object is none), and
/// `gap`, the least distance to such an object (0 when they touch). {-1, 0}: nothing is beneath
/// it.
struct Resting {
  int below = -1;
  double gap = 0.0;
};
Resting restingOn(const Scene& scene, std::size_t object);

/// The deepest overlap of a target or obstacle object with a link of the robot at the
/// scene's start: the object's index and the depth; {-1, 0} if none overlaps.
std::pair<int, double> deepestRobotOverlap(const Scene& scene);

/// A target or obstacle object that touches a link of the robot, or the object the robot
/// holds, at the scene's start configuration; empty if none does.
std::string objectTouchingRobot(const Scene& scene);

}  // namespace nidplan::motion
