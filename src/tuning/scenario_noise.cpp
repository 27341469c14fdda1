#include "nidplan/tuning/scenario_noise.h"

#include <cmath>

#include "nidplan/util/error.h"
#include "nidplan/util/random.h"

namespace nidplan::tuning {

namespace {

// The radius of the object's footprint on the table (a box's circumscribed circle).
double footprint(const motion::SceneObject& o) {
  const Eigen::Vector3d& s = o.shape.size;
  switch (o.shape.kind) {
    case motion::CollisionShape::Kind::Cylinder:
      return s.x();
    case motion::CollisionShape::Kind::Sphere:
      return s.x();
    case motion::CollisionShape::Kind::Box:
      return 0.5 * std::hypot(s.x(), s.y());
  }
  return 0.0;
}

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
  util::Rng rng(seed);
  for (int attempt = 0; attempt < attempts; ++attempt) {
    motion::Scene s = scene;
    bool ok = true;
    for (auto& o : s.objects) {
      if (o.role == motion::ObjectRole::Support || o.role == motion::ObjectRole::Held)
        continue;  // the table stays, and a held object is where the hand is
      o.shape.origin.translation().x() += rng.uniform(-delta, delta);
      o.shape.origin.translation().y() += rng.uniform(-delta, delta);
      if (table != nullptr) {
        const Eigen::Vector3d c = table->pose().inverse() * o.pose().translation();
        const Eigen::Vector2d h = halfExtents(o, *table);
        ok = ok && std::fabs(c.x()) + h.x() <= 0.5 * table->shape.size.x() &&
             std::fabs(c.y()) + h.y() <= 0.5 * table->shape.size.y();
      }
    }
    for (std::size_t i = 0; ok && i < s.objects.size(); ++i)
      for (std::size_t j = i + 1; ok && j < s.objects.size(); ++j) {
        const auto &a = s.objects[i], &b = s.objects[j];
        if (a.role == motion::ObjectRole::Support || b.role == motion::ObjectRole::Support ||
            a.role == motion::ObjectRole::Held || b.role == motion::ObjectRole::Held)
          continue;
        const Eigen::Vector2d d = (a.pose().translation() - b.pose().translation()).head<2>();
        ok = d.norm() > footprint(a) + footprint(b);
      }
    if (ok)
      return s;
  }
  throw util::InputError(scene.file + ": no arrangement with noise " + std::to_string(delta) +
                         " keeps the objects apart and on the table");
}

}  // namespace nidplan::tuning
