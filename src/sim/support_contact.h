#pragma once
// The contact of an object's polyhedron with the top face of a box (the table, a box object),
// found without the separating axis test (physics version 3,
// PhysicsSettings::plane_support_contacts). Version 2 gives objects polyhedra so that the
// contact of two faces is the whole clipped polygon at once (docs/physics.md). Where the
// object's hull lies within the top face's rectangle and above it, that polygon is the hull's
// vertices within the contact threshold of the face's plane: one transform a vertex instead of
// the test of every face and edge direction. Anywhere else (near the box's edges, against its
// sides, under it) the pair goes to the configuration's own convex algorithm.
// Bullet-facing; private to the sim module.

#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>

class btCollisionDispatcher;
class btCollisionConfiguration;

namespace nidplan::sim {

/// The create functions of the hull-box pairs, registered with a dispatcher; they must live as
/// long as the dispatcher makes algorithms.
class SupportContacts {
 public:
  SupportContacts(btCollisionDispatcher& dispatcher, btCollisionConfiguration& configuration);

  struct CreateFunc : btCollisionAlgorithmCreateFunc {
    btCollisionAlgorithmCreateFunc* fallback = nullptr;  // the configuration's for the pair
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  CreateFunc hull_box_, box_hull_;
};

}  // namespace nidplan::sim
