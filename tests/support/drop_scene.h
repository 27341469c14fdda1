#pragma once
// The drop tests' scene: tests/data/sim/drop_scene.yaml (a cylinder and a box standing on the
// table) with both raised 5 cm, to fall when the world steps. Raised here, as a scenario file
// with objects floating above the table is refused at load.

#include "nidplan/motion/scene.h"

namespace nidplan::testing {

inline motion::Scene dropScene() {
  motion::Scene scene = motion::Scene::fromFile(NIDPLAN_TEST_DATA "/sim/drop_scene.yaml");
  for (motion::SceneObject& o : scene.objects)
    if (o.role != motion::ObjectRole::Support)
      o.shape.origin.translation().z() += 0.05;
  return scene;
}

}  // namespace nidplan::testing
