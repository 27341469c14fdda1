#pragma once
// The motion layer's view of a physics world as it is now (the integrated loop): the scene the
// world was built from, with the robot at its present configuration and every object at its present
// pose; an object the hand holds becomes a held object of its link at its present offset. The next
// primitive plans from there.

#include "nidplan/motion/scene.h"
#include "nidplan/sim/physics_world.h"

namespace nidplan::sim {

/// `built_from` is the scene `world` was built from (its file, robot, base and home carry
/// over). util::InputError if the two do not have the same objects in the same order.
motion::Scene sceneOfWorld(const PhysicsWorld& world, const motion::Scene& built_from);

}  // namespace nidplan::sim
