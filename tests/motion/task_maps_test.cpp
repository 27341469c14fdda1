// Every task map: exact values at known configurations, and Jacobians against central finite
// differences at random configurations of both robots.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "nidplan/motion/alignment_task.h"
#include "nidplan/motion/joint_limit_task.h"
#include "nidplan/motion/kinematic_world.h"
#include "nidplan/motion/position_task.h"
#include "nidplan/motion/posture_task.h"
#include "nidplan/motion/proximity_task.h"
#include "nidplan/motion/scene.h"
#include "nidplan/util/random.h"
#include "support/random_configuration.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";

using testing::randomConfiguration;

// Central differences; returns the largest entry-wise error against the analytic Jacobian.
double jacobianError(KinematicWorld& world, const TaskMap& map, const Eigen::VectorXd& q,
                     double h) {
  Eigen::VectorXd y, yp, ym;
  Eigen::MatrixXd J, unused;
  world.setConfiguration(q);
  map.evaluate(world, y, J);
  EXPECT_EQ(y.size(), map.dimension());
  EXPECT_EQ(J.rows(), map.dimension());
  EXPECT_EQ(J.cols(), q.size());
  double err = 0;
  for (int k = 0; k < q.size(); ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    world.setConfiguration(qp);
    map.evaluate(world, yp, unused);
    world.setConfiguration(qm);
    map.evaluate(world, ym, unused);
    err = std::max(err, ((yp - ym) / (2 * h) - J.col(k)).cwiseAbs().maxCoeff());
  }
  world.setConfiguration(q);
  return err;
}

struct Worlds : ::testing::Test {
  Scene planar = Scene::fromFile(kScenes + "planar_objects.yaml");
  Scene arm = Scene::fromFile(kScenes + "table_scene.yaml");
};

TEST_F(Worlds, PositionTaskValueAndJacobian) {
  KinematicWorld w(arm);
  const int hand = arm.robot->linkIndex("palm");
  PositionTask task(hand, Eigen::Vector3d(0.01, 0.02, 0.16));
  Eigen::VectorXd y;
  Eigen::MatrixXd J;
  w.setConfiguration(Eigen::VectorXd::Zero(14));
  task.evaluate(w, y, J);
  EXPECT_LT((y - Eigen::Vector3d(0.01, 0.02, 1.338)).norm(), 1e-12);
  util::Rng rng(1);
  for (int i = 0; i < 5; ++i)
    EXPECT_LT(jacobianError(w, task, randomConfiguration(*arm.robot, rng, 1.0), 1e-6), 1e-7);
}

TEST_F(Worlds, AlignmentTaskValueAndJacobian) {
  KinematicWorld w(arm);
  const int palm = arm.robot->linkIndex("palm");
  AlignmentTask up(palm, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ());
  AlignmentTask side(palm, Eigen::Vector3d::UnitY(), arm.object("cyl1").axis());
  Eigen::VectorXd y;
  Eigen::MatrixXd J;
  w.setConfiguration(Eigen::VectorXd::Zero(14));
  up.evaluate(w, y, J);
  EXPECT_NEAR(y[0], 1.0, 1e-12);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
  q[1] = M_PI / 2;  // the hand points along +x: its z is horizontal
  w.setConfiguration(q);
  up.evaluate(w, y, J);
  EXPECT_NEAR(y[0], 0.0, 1e-12);
  util::Rng rng(2);
  for (int i = 0; i < 5; ++i) {
    Eigen::VectorXd qr = randomConfiguration(*arm.robot, rng, 1.0);
    EXPECT_LT(jacobianError(w, up, qr, 1e-6), 1e-7);
    EXPECT_LT(jacobianError(w, side, qr, 1e-6), 1e-7);
  }
}

TEST_F(Worlds, PostureTaskSubsetValueAndJacobian) {
  KinematicWorld w(arm);
  PostureTask fingers({9, 11, 13}, 14);
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(14, 0.0, 1.3);
  Eigen::VectorXd y;
  Eigen::MatrixXd J;
  w.setConfiguration(q);
  fingers.evaluate(w, y, J);
  EXPECT_EQ(y, Eigen::Vector3d(q[9], q[11], q[13]));
  EXPECT_DOUBLE_EQ(J(1, 11), 1.0);
  EXPECT_DOUBLE_EQ(J.sum(), 3.0);
  EXPECT_LT(jacobianError(w, PostureTask(14), q, 1e-6), 1e-8);
  EXPECT_THROW(PostureTask({14}, 14), std::invalid_argument);
}

TEST_F(Worlds, JointLimitTaskValueAndJacobian) {
  KinematicWorld w(planar);
  JointLimitTask limits(0.1);
  Eigen::VectorXd y;
  Eigen::MatrixXd J;
  const double deg = M_PI / 180;
  w.setConfiguration(Eigen::Vector3d(0, 0, 0));
  limits.evaluate(w, y, J);
  EXPECT_DOUBLE_EQ(y[0], 0.0);
  // j1 in [lo, hi] (about +-170 degrees): m = 0.1 (hi - lo); at 165 degrees the upper hinge
  // is (q - hi + m) / m. j3 (about +-150 degrees) at -140: the lower hinge (lo + m - q) / m.
  const Joint& j1 = planar.robot->dofJoint(0);
  const Joint& j3 = planar.robot->dofJoint(2);
  const double m1 = 0.1 * (j1.upper - j1.lower), m3 = 0.1 * (j3.upper - j3.lower);
  w.setConfiguration(Eigen::Vector3d(165 * deg, 0, -140 * deg));
  limits.evaluate(w, y, J);
  EXPECT_NEAR(y[0], (165 * deg - j1.upper + m1) / m1 + (j3.lower + m3 + 140 * deg) / m3, 1e-12);
  EXPECT_NEAR(y[0], 29.0 / 34.0 + 20.0 / 30.0, 1e-3);  // the degrees in the file are rounded
  EXPECT_NEAR(J(0, 0), 1.0 / m1, 1e-12);
  EXPECT_NEAR(J(0, 2), -1.0 / m3, 1e-12);
  EXPECT_LT(jacobianError(w, limits, Eigen::Vector3d(165 * deg, 0.1, -140 * deg), 1e-6), 1e-6);
  KinematicWorld big(arm);
  util::Rng rng(3);
  for (int i = 0; i < 5; ++i)
    EXPECT_LT(jacobianError(big, limits, randomConfiguration(*arm.robot, rng, 1.0), 1e-6), 1e-6);
}

TEST_F(Worlds, ProximityTaskKnownValue) {
  KinematicWorld w(planar);
  ProximityTask near(0.14);
  Eigen::VectorXd y;
  Eigen::MatrixXd J;
  w.setConfiguration(Eigen::Vector3d::Zero());
  near.evaluate(w, y, J);
  EXPECT_NEAR(y[0], 1.0 - 0.12 / 0.14, 1e-9);
  // Only the tip-ball pair is close: turning j1 moves the tip along +y, perpendicular to the
  // normal, so that column is 0; the arm has no other way to approach the ball along x.
  EXPECT_NEAR(J(0, 0), 0.0, 1e-9);
  ProximityTask link_link_only(0.14, false, true);
  link_link_only.evaluate(w, y, J);
  EXPECT_DOUBLE_EQ(y[0], 0.0);
}

// Random configurations at which the set of close pairs is the same at q and at q +- h, with
// no penetration, so that the hinge is smooth there.
// `spheres` > 0: in the sphere-covered geometry of that error.
void checkProximityJacobian(const Scene& scene, const ProximityTask& task, std::uint64_t seed,
                            double shrink, int wanted, double h, double tolerance,
                            double spheres = 0.0) {
  KinematicWorld w(scene);
  w.collisions().setDistanceTolerance(1e-9);  // GJK's noise would swamp the differences
  w.setProximitySpheres(spheres);
  util::Rng rng(seed);
  std::vector<std::pair<BodyPair, Proximity>> close;
  auto signature = [&](const Eigen::VectorXd& q, bool* penetrating) {
    w.setConfiguration(q);
    std::vector<std::pair<int, int>> s;
    w.closePairs(task.margin(), close);
    for (const auto& [pair, p] : close) {
      s.emplace_back(pair.a, pair.b);
      if (p.distance < 1e-3 && spheres == 0.0)  // the closed forms hold inside too
        *penetrating = true;
    }
    return s;
  };
  int checked = 0;
  for (int trial = 0; trial < 2000 && checked < wanted; ++trial) {
    Eigen::VectorXd q = randomConfiguration(*scene.robot, rng, shrink);
    bool penetrating = false;
    auto s = signature(q, &penetrating);
    if (s.empty() || penetrating)
      continue;
    bool stable = true;
    for (int k = 0; k < q.size() && stable; ++k)
      for (double sign : {-1.0, 1.0}) {
        Eigen::VectorXd qk = q;
        qk[k] += sign * h;
        stable = stable && signature(qk, &penetrating) == s;
      }
    if (!stable)
      continue;
    ++checked;
    EXPECT_LT(jacobianError(w, task, q, h), tolerance) << "pairs " << s.size();
  }
  EXPECT_EQ(checked, wanted);
}

TEST_F(Worlds, ProximityTaskJacobianPlanar) {
  checkProximityJacobian(planar, ProximityTask(0.2), 11, 1.0, 10, 1e-5, 1e-4);
}

TEST_F(Worlds, ProximityTaskJacobianArmAndHand) {
  // FCL's GJK between cylinders jumps by about 1e-6 m between nearby configurations (seen at
  // rim-to-side contacts), so the step is larger here; J's entries are up to about 1 / margin.
  checkProximityJacobian(arm, ProximityTask(0.1), 12, 0.6, 10, 1e-3, 1e-2);
}

// The closed forms have no GJK noise: the sphere-covered geometry's Jacobian holds to a tight
// tolerance at a small step (where the nearest sphere of each pair stays the same).
TEST_F(Worlds, ProximityTaskJacobianArmAndHandSphereCover) {
  checkProximityJacobian(arm, ProximityTask(0.1), 12, 0.6, 10, 1e-6, 1e-5, 0.003);
}

TEST_F(Worlds, ProximityTaskJacobianPlanarSphereCover) {
  checkProximityJacobian(planar, ProximityTask(0.2), 11, 1.0, 10, 1e-6, 1e-6, 0.002);
}

}  // namespace
}  // namespace nidplan::motion
