// Forward kinematics against hand-computed poses, and both Jacobians against central finite
// differences at random configurations of every test robot.

#include "nidplan/motion/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "nidplan/motion/robot_model.h"
#include "nidplan/util/random.h"

namespace nidplan::motion {
namespace {

const std::string kRobots = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/robots/";
const std::string kData = std::string(NIDPLAN_TEST_DATA) + "/robots/";

Eigen::VectorXd randomConfiguration(const RobotModel& robot, util::Rng& rng) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    double lo = std::isfinite(robot.dofJoint(i).lower) ? robot.dofJoint(i).lower : -M_PI;
    double hi = std::isfinite(robot.dofJoint(i).upper) ? robot.dofJoint(i).upper : M_PI;
    q[i] = rng.uniform(lo, hi);
  }
  return q;
}

TEST(RobotModel, ReadsTheArmWithItsHand) {
  RobotModel robot = RobotModel::fromFile(kRobots + "lwr_sdh.urdf");
  EXPECT_EQ(robot.dof(), 14);
  EXPECT_EQ(robot.dofJoint(0).name, "a1");
  EXPECT_NEAR(robot.dofJoint(1).upper, 120.0 * M_PI / 180.0, 1e-4);
  EXPECT_NEAR(robot.dofJoint(0).lower, -170.0 * M_PI / 180.0, 1e-4);
  EXPECT_TRUE(robot.hasLink("grasp_center"));
  // q follows the file: the arm, then the knuckle, then fingers 1, 2, 3.
  std::vector<std::string> expected = {"a1",
                                       "a2",
                                       "a3",
                                       "a4",
                                       "a5",
                                       "a6",
                                       "a7",
                                       "knuckle",
                                       "finger1_proximal_joint",
                                       "finger1_distal_joint",
                                       "finger2_proximal_joint",
                                       "finger2_distal_joint",
                                       "finger3_proximal_joint",
                                       "finger3_distal_joint"};
  EXPECT_EQ(robot.dofNames(), expected);
  EXPECT_EQ(robot.link(robot.linkIndex("palm")).shapes.size(), 1u);
  // Parents come first.
  for (int i = 0; i < robot.linkCount(); ++i)
    EXPECT_LT(robot.link(i).parent_link, i);
}

TEST(Kinematics, ArmStretchedUpwardHasTheLwrOffsets) {
  RobotModel robot = RobotModel::fromFile(kRobots + "lwr_sdh.urdf");
  Kinematics kin(robot);
  kin.update(Eigen::VectorXd::Zero(14));
  // 0.31 + 0.40 + 0.39 + 0.078 up to the flange, the palm is 0.07 high, the grasp centre 0.16
  // in front of the palm's base.
  EXPECT_NEAR(kin.linkPose(robot.linkIndex("link7")).translation().z(), 1.178, 1e-12);
  EXPECT_NEAR(kin.linkPose(robot.linkIndex("grasp_center")).translation().z(), 1.338, 1e-12);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
  q[1] = M_PI / 2;  // shoulder pitch: the arm lies along +x
  kin.update(q);
  Eigen::Vector3d flange = kin.linkPose(robot.linkIndex("link7")).translation();
  EXPECT_NEAR(flange.x(), 0.868, 1e-12);
  EXPECT_NEAR(flange.z(), 0.31, 1e-12);
}

TEST(Kinematics, PlanarArmPosesAreExact) {
  RobotModel robot = RobotModel::fromFile(kRobots + "planar3.urdf");
  ASSERT_EQ(robot.dof(), 3);
  Kinematics kin(robot);
  const int tip = robot.linkIndex("tip");
  kin.update(Eigen::Vector3d(0, 0, 0));
  EXPECT_TRUE(kin.linkPose(tip).translation().isApprox(Eigen::Vector3d(1.2, 0, 0.1), 1e-12));
  kin.update(Eigen::Vector3d(M_PI / 2, -M_PI / 2, 0));
  EXPECT_LT((kin.linkPose(tip).translation() - Eigen::Vector3d(0.7, 0.5, 0.1)).norm(), 1e-12);
  kin.update(Eigen::Vector3d(0.3, 0.2, 0.1));
  EXPECT_NEAR(Eigen::AngleAxisd(kin.linkPose(tip).linear()).angle(), 0.6, 1e-12);
  // Base placement moves everything.
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(1, 2, 3);
  Kinematics moved(robot, base);
  moved.update(Eigen::Vector3d(0, 0, 0));
  EXPECT_TRUE(moved.linkPose(tip).translation().isApprox(Eigen::Vector3d(2.2, 2, 3.1), 1e-12));
}

TEST(Kinematics, MixedJointTypes) {
  RobotModel robot = RobotModel::fromFile(kData + "mixed_joints.urdf");
  ASSERT_EQ(robot.dof(), 4);
  EXPECT_EQ(robot.dofJoint(1).type, JointType::Prismatic);
  EXPECT_EQ(robot.dofJoint(2).type, JointType::Continuous);
  EXPECT_TRUE(std::isinf(robot.dofJoint(2).upper));
  EXPECT_EQ(robot.dofIndex("j_rev2"), 3);
  Kinematics kin(robot);
  // Only the prismatic joint moves: l2 shifts along x by 0.25.
  kin.update(Eigen::Vector4d(0, 0.25, 0, 0));
  Eigen::Vector3d expected(0.1 + 0.25, 0.1, 0.4);
  EXPECT_LT((kin.linkPose(robot.linkIndex("l2")).translation() - expected).norm(), 1e-12);
}

// Central differences of the position of `local` on `link`, and of its orientation (the
// rotation vector of R(q+h) R(q-h)^T over 2h is the angular velocity column).
void expectJacobiansMatchFiniteDifferences(const RobotModel& robot, Kinematics& kin,
                                           const Eigen::VectorXd& q) {
  const double h = 1e-6;
  util::Rng rng(7);
  for (int link = 0; link < robot.linkCount(); ++link) {
    Eigen::Vector3d local(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
    kin.update(q);
    const Eigen::Vector3d world_point = kin.pointPosition(link, local);
    Eigen::MatrixXd Jp = kin.positionJacobian(link, world_point);
    Eigen::MatrixXd Jw = kin.angularJacobian(link);
    // The allocation-free rows are u^T J for any direction u, added with their scale.
    const Eigen::Vector3d u(rng.normal(), rng.normal(), rng.normal());
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Ones(robot.dof());
    kin.addDirectionalJacobian(link, world_point, u, -2.0, row);
    EXPECT_LT((row - (Eigen::RowVectorXd::Ones(robot.dof()) - 2.0 * u.transpose() * Jp))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12);
    row.setZero();
    kin.addAngularJacobian(link, u, 0.5, row);
    EXPECT_LT((row - 0.5 * u.transpose() * Jw).cwiseAbs().maxCoeff(), 1e-12);
    for (int k = 0; k < robot.dof(); ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      kin.update(qp);
      Eigen::Vector3d pp = kin.pointPosition(link, local);
      Eigen::Matrix3d Rp = kin.linkPose(link).linear();
      kin.update(qm);
      Eigen::Vector3d pm = kin.pointPosition(link, local);
      Eigen::Matrix3d Rm = kin.linkPose(link).linear();
      Eigen::Vector3d dp = (pp - pm) / (2 * h);
      Eigen::AngleAxisd aa(Rp * Rm.transpose());
      Eigen::Vector3d w = aa.axis() * aa.angle() / (2 * h);
      EXPECT_LT((dp - Jp.col(k)).norm(), 1e-7) << robot.link(link).name << " dof " << k;
      EXPECT_LT((w - Jw.col(k)).norm(), 1e-7) << robot.link(link).name << " dof " << k;
    }
  }
}

class JacobianFiniteDifferences : public ::testing::TestWithParam<std::string> {};

TEST_P(JacobianFiniteDifferences, AtRandomConfigurations) {
  RobotModel robot = RobotModel::fromFile(GetParam());
  Kinematics kin(robot);
  util::Rng rng(42);
  for (int trial = 0; trial < 5; ++trial)
    expectJacobiansMatchFiniteDifferences(robot, kin, randomConfiguration(robot, rng));
}

INSTANTIATE_TEST_SUITE_P(Robots, JacobianFiniteDifferences,
                         ::testing::Values(kRobots + "lwr_sdh.urdf", kRobots + "planar3.urdf",
                                           kData + "mixed_joints.urdf"));

}  // namespace
}  // namespace nidplan::motion
