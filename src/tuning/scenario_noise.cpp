#include "nidplan/tuning/scenario_noise.h"

#include <cmath>

#include "nidplan/motion/scene_contacts.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"

namespace nidplan::tuning {

namespace {

// Half the extent of the object's footprint along the table's x and y axes (a box turned
// about z relative to the table spans |cos| a + |sin| b).
Eigen::Vector2d halfExtents(const motion::SceneObject& o, const motion::SceneObject& table) {
  const Eigen::Vector3d& s = o.shape.size;
  if (o.shape.kind != motion::CollisionShape::Kind::Box)
    return Eigen::Vector2d(s.x(), s.x());
  const Eigen::Matrix3d r = table.pose().linear().transpose() * o.pose().linear();
  const Eigen::Vector3d half = 0.5 * s;
  return Eigen::Vector2d(
      std::abs(r(0, 0)) * half.x() + std::abs(r(0, 1)) * half.y() + std::abs(r(0, 2)) * half.z(),
      std::abs(r(1, 0)) * half.x() + std::abs(r(1, 1)) * half.y() + std::abs(r(1, 2)) * half.z());
}

}  // namespace

motion::Scene perturbScene(const motion::Scene& scene, double delta, std::uint64_t seed,
                           int attempts) {
  if (delta <= 0.0)
    return scene;
  const motion::SceneObject* table = nullptr;
  for (const auto& o : scene.objects)
    if (o.role == motion::ObjectRole::Support)
      table = &o;
  auto moved = [](const motion::SceneObject& o) {
    return o.role != motion::ObjectRole::Support && o.role != motion::ObjectRole::Held;
  };
  auto onTable = [&](const motion::SceneObject& o) {
    if (table == nullptr)
      return true;
    const Eigen::Vector3d c = table->pose().inverse() * o.pose().translation();
    const Eigen::Vector2d h = halfExtents(o, *table);
    return std::fabs(c.x()) + h.x() <= 0.5 * table->shape.size.x() &&
           std::fabs(c.y()) + h.y() <= 0.5 * table->shape.size.y();
  };
  util::Rng rng(seed);
  for (int attempt = 0; attempt < attempts; ++attempt) {
    motion::Scene s = scene;
    // Each object is redrawn until it stands on the table, then the whole arrangement until
    // nothing touches: the constraint on the table is the object's own, so this samples the same
    // distribution as redrawing everything, with far fewer draws at large delta (where the
    // chance that all of four objects land on the table is the product of theirs).
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      if (!moved(s.objects[i]))
        continue;  // the table stays, and a held object is where the hand is
      motion::SceneObject& o = s.objects[i];
      int draws = 0;
      do {
        if (++draws > attempts)
          throw util::InputError(
              scene.file + ": no arrangement with noise " + std::to_string(delta) + ": " + o.name +
              " does not land on the table in " + std::to_string(attempts) + " draws");
        o.shape.origin.translation().x() =
            scene.objects[i].pose().translation().x() + rng.uniform(-delta, delta);
        o.shape.origin.translation().y() =
            scene.objects[i].pose().translation().y() + rng.uniform(-delta, delta);
      } while (!onTable(o));
    }
    // Objects apart by their shapes (circles about their footprints would keep a box from ever
    // standing near a wall), and clear of the robot: an object drawn into the hand at its start
    // configuration makes a trial of Bullet pushing it out, not of the primitive. The robot's
    // check, the dearest, comes last.
    bool ok = true;
    for (std::size_t i = 0; ok && i < s.objects.size(); ++i)
      for (std::size_t j = i + 1; ok && j < s.objects.size(); ++j)
        ok = !moved(s.objects[i]) || !moved(s.objects[j]) ||
             !motion::objectsTouch(s.objects[i], s.objects[j]);
    if (ok && motion::objectTouchingRobot(s).empty())
      return s;
  }
  throw util::InputError(scene.file + ": no arrangement with noise " + std::to_string(delta) +
                         " keeps the objects apart, on the table and clear of the robot");
}

}  // namespace nidplan::tuning
