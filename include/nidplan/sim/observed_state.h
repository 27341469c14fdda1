#pragma once
// The symbolic state read off the geometry of a physics world: on(A, B) as thesis
// eq. 2.1 with tolerances, inhand(X) from fingers touching X from opposite sides (or X held,
// attached to the hand), home(R) from the configuration near a home posture, and the static
// literals cylinder(X), table(T) and robot(R). The state is over a relational::Domain's objects;
// scene objects map to domain objects by name.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nidplan/motion/scene.h"
#include "nidplan/relational/domain.h"
#include "nidplan/sim/physics_world.h"

namespace nidplan::sim {

/// The links of each finger of the lwr_sdh hand, proximal first.
std::vector<std::vector<std::string>> sdhFingerLinks();

struct ObservationSettings {
  double xy_tolerance = 0.01;       // m: A's centre may lie this far beyond the edge of B's top
  double z_tolerance = 0.01;        // m: |A's bottom - B's top|
  double contact_distance = 0.002;  // m: a finger closer than this touches
  // each finger's links; empty: the robot's own (robotFingers: the lwr_sdh's for that robot)
  std::vector<std::vector<std::string>> fingers;
  Eigen::VectorXd home_posture;          // size dof; empty: home(R) never holds
  std::vector<std::string> home_joints;  // the joints compared; empty: all
  double home_tolerance = 0.05;          // rad (or m): the largest difference per joint
  std::string robot_object = "robot";    // the domain object standing for the robot
};

struct ObservedState {
  relational::State state;                    // derived symbols computed
  std::vector<std::string> unmapped_objects;  // scene objects the domain has no object for
};

/// Eq. 2.1 with tolerances: A.X ~ B.X and A.Y ~ B.Y (A's centre above B's top face, grown by
/// xy_tolerance) and A.Z ~ B.Z + B.H (A's lowest point at B's highest, within z_tolerance).
bool standsOn(const motion::CollisionShape& a, const Eigen::Isometry3d& a_pose,
              const motion::CollisionShape& b, const Eigen::Isometry3d& b_pose,
              const ObservationSettings& settings);

/// Whether finger links of two different fingers touch `object` from opposite sides (their
/// pushes on it point against each other). Uses the world's current contacts.
bool heldByFingers(const PhysicsWorld& world, int object, const ObservationSettings& settings);

/// Reads the state. on(X, Y) is false for an X held in the hand (the domain's grasp outcome is
/// inhand(X) -on(X Y)). Literals whose symbol the domain lacks are left out; util::InputError
/// for a symbol of the wrong arity, unknown finger links or home joints, or a home posture of
/// the wrong size. Refreshes the world's contacts.
ObservedState observeState(PhysicsWorld& world, const relational::Domain& domain,
                           const ObservationSettings& settings);

}  // namespace nidplan::sim
