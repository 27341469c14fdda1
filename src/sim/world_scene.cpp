#include "nidplan/sim/world_scene.h"

#include "nidplan/util/error.h"

namespace nidplan::sim {

motion::Scene sceneOfWorld(const PhysicsWorld& world, const motion::Scene& built_from) {
  if (static_cast<int>(built_from.objects.size()) != world.objectCount())
    throw util::InputError("the world was not built from the scene " + built_from.file);
  motion::Scene scene = built_from;
  scene.start = world.configuration();
  for (int i = 0; i < world.objectCount(); ++i) {
    motion::SceneObject& o = scene.objects[i];
    if (o.name != world.object(i).name)
      throw util::InputError("the world was not built from the scene " + built_from.file);
    o.shape.origin = world.objectPose(i);
    if (world.isHeld(i)) {
      o.role = motion::ObjectRole::Held;
      o.held_by = world.object(i).held_by;
      o.held_offset = world.object(i).held_offset;
    } else if (o.role == motion::ObjectRole::Held) {
      o.role = motion::ObjectRole::Target;  // let go of: an object on its own again
      o.held_by = -1;
      o.held_offset = Eigen::Isometry3d::Identity();
    }
  }
  return scene;
}

}  // namespace nidplan::sim
