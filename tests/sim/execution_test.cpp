#include "nidplan/sim/execution.h"

#include <gtest/gtest.h>

#include "nidplan/util/error.h"
#include "sim/scene_builders.h"

namespace nidplan::sim {
namespace {

using testing::linkPoseAt;
using testing::robotOnlyScene;
using testing::standingCylinder;
using testing::table;

// The arm leaning forward over a table; a1 sweeps it from one side to the other, so the hand
// passes where it is at a1 = 0.
struct SweepScene {
  motion::Scene scene = robotOnlyScene();
  Eigen::MatrixXd sweep;
  Eigen::Vector3d hand_at_middle;

  SweepScene() {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(scene.robot->dof());
    q[scene.robot->dofIndex("a2")] = 1.0;
    q[scene.robot->dofIndex("a4")] = 1.0;
    hand_at_middle = linkPoseAt(scene, q, "grasp_center").translation();
    const int a1 = scene.robot->dofIndex("a1");
    sweep = Eigen::MatrixXd(21, scene.robot->dof());
    for (int t = 0; t <= 20; ++t) {
      q[a1] = -0.8 + 1.6 * t / 20.0;
      sweep.row(t) = q.transpose();
    }
    scene.start = sweep.row(0).transpose();
    const double top = hand_at_middle.z() - 0.05;  // the hand passes 5 cm above the table
    scene.objects.push_back(table(top, hand_at_middle.x(), 0.0));
    // the obstacle stands in the hand's path; the other one far from it
    scene.objects.push_back(standingCylinder(
        "hit", Eigen::Vector3d(hand_at_middle.x(), hand_at_middle.y(), top + 0.075)));
    scene.objects.push_back(
        standingCylinder("spared", Eigen::Vector3d(hand_at_middle.x() + 0.25, 0.35, top + 0.075)));
  }
};

TEST(Execution, SweepThroughAnObstacleRecordsTheContactAndKnocksItOver) {
  SweepScene s;
  PhysicsWorld world(s.scene);
  world.step(20);  // let the cylinders settle on the table first
  const ExecutionResult r = executeTrajectory(world, s.sweep);
  EXPECT_EQ(r.steps, 400 + 50);
  ASSERT_EQ(r.objects.size(), 2u);
  EXPECT_TRUE(r.object("hit").moved);
  EXPECT_TRUE(r.object("hit").knocked_over);
  EXPECT_FALSE(r.object("spared").moved);
  EXPECT_FALSE(r.object("spared").knocked_over);
  EXPECT_TRUE(r.anyMoved());
  EXPECT_TRUE(r.anyKnockedOver());
  bool hit_recorded = false;
  for (const ContactRecord& c : r.contacts) {
    EXPECT_EQ(c.object, "hit");  // nothing ever touches the spared cylinder
    EXPECT_GT(c.steps, 0);
    EXPECT_GE(c.first_step, 1);
    if (c.max_impulse > 0.0)
      hit_recorded = true;
  }
  EXPECT_TRUE(hit_recorded);
  EXPECT_FALSE(r.reportLines().empty());
  EXPECT_LT((r.final_configuration - s.sweep.row(20).transpose()).norm(), 1e-12);
}

TEST(Execution, MotionAwayFromObjectsTouchesNothing) {
  SweepScene s;
  // the same sweep with the arm upright: far above everything
  Eigen::MatrixXd upright = s.sweep;
  upright.col(s.scene.robot->dofIndex("a2")).setZero();
  upright.col(s.scene.robot->dofIndex("a4")).setZero();
  s.scene.start = upright.row(0).transpose();
  PhysicsWorld world(s.scene);
  world.step(20);
  const ExecutionResult r = executeTrajectory(world, upright);
  EXPECT_TRUE(r.contacts.empty());
  EXPECT_FALSE(r.anyMoved());
  EXPECT_FALSE(r.anyKnockedOver());
  EXPECT_TRUE(r.reportLines().empty());
}

TEST(Execution, InterpolatesLinearlyBetweenRows) {
  Eigen::MatrixXd t(3, 2);
  t << 0, 0, 1, 2, 3, 2;
  EXPECT_TRUE(interpolateTrajectory(t, 0.5).isApprox(Eigen::Vector2d(0.5, 1.0)));
  EXPECT_TRUE(interpolateTrajectory(t, 1.5).isApprox(Eigen::Vector2d(2.0, 2.0)));
  EXPECT_TRUE(interpolateTrajectory(t, 2.0).isApprox(Eigen::Vector2d(3.0, 2.0)));
  EXPECT_TRUE(interpolateTrajectory(t, 7.0).isApprox(Eigen::Vector2d(3.0, 2.0)));
  EXPECT_THROW(interpolateTrajectory(Eigen::MatrixXd(0, 2), 0.0), util::InputError);
}

TEST(Execution, RejectsBadTrajectoriesAndSettings) {
  SweepScene s;
  PhysicsWorld world(s.scene);
  EXPECT_THROW(executeTrajectory(world, Eigen::MatrixXd(0, s.scene.robot->dof())),
               util::InputError);
  EXPECT_THROW(executeTrajectory(world, Eigen::MatrixXd::Zero(3, 2)), util::InputError);
  Eigen::MatrixXd nan = s.sweep;
  nan(3, 0) = std::nan("");
  EXPECT_THROW(executeTrajectory(world, nan), util::InputError);
  ExecutionSettings forever;
  forever.duration = 1e9;
  EXPECT_THROW(executeTrajectory(world, s.sweep, forever), util::InputError);
}

// The frames executeTrajectory records for a viewer: one per trajectory row while the robot
// moves, then every k-th step of the release and the settling, with the objects' poses and
// the contacts between frames.
TEST(ExecutionFrames, NoneUnlessAsked) {
  SweepScene s;
  PhysicsWorld world(s.scene);
  EXPECT_TRUE(executeTrajectory(world, s.sweep).frames.empty());
}

TEST(ExecutionFrames, OnePerRowThenEveryKthStepWithPosesAndContacts) {
  SweepScene s;
  PhysicsWorld world(s.scene);
  world.step(20);
  ExecutionSettings settings;
  settings.record_every = 7;
  const ExecutionResult r = executeTrajectory(world, s.sweep, settings);
  // 400 motion steps (4 s of 10 ms) for 20 segments: row t is reached at step 20 t; then 50
  // settling steps (nothing held, no release): every 7th, and the last
  ASSERT_EQ(r.steps, 450);
  ASSERT_EQ(r.frames.size(), 21u + 7u + 1u);
  for (int t = 0; t <= 20; ++t) {
    const ExecutionFrame& f = r.frames[t];
    EXPECT_EQ(f.row, t);
    EXPECT_EQ(f.step, 20 * t);
    EXPECT_LT((f.configuration - s.sweep.row(t).transpose()).norm(), 1e-12) << "row " << t;
  }
  for (std::size_t k = 21; k < r.frames.size(); ++k) {
    EXPECT_EQ(r.frames[k].row, -1);
    EXPECT_GT(r.frames[k].step, r.frames[k - 1].step);
  }
  EXPECT_EQ(r.frames[21].step, 407);
  EXPECT_EQ(r.frames.back().step, 450);
  // the start pose, then the pose the result ends with
  ASSERT_EQ(r.frames.front().objects.size(), 2u);  // hit, spared
  EXPECT_TRUE(r.frames.front().objects[0].isApprox(r.object("hit").start, 1e-12));
  EXPECT_TRUE(r.frames.back().objects[0].isApprox(r.object("hit").final, 1e-12));
  ASSERT_TRUE(r.object("hit").knocked_over);
  // the contacts of the run, each within a frame, near the hand
  int frames_with_contact = 0;
  int first = -1;
  for (const ExecutionFrame& f : r.frames) {
    if (f.contacts.empty())
      continue;
    ++frames_with_contact;
    if (first < 0)
      first = f.step;
    for (const FrameContact& c : f.contacts) {
      EXPECT_EQ(c.object, 0);  // hit: nothing touches the spared cylinder
      EXPECT_GE(c.depth, 0.0);
      const Eigen::Vector3d link =
          linkPoseAt(s.scene, f.configuration, s.scene.robot->link(c.link).name).translation();
      EXPECT_LT((c.point - link).norm(), 0.5);
    }
  }
  EXPECT_GT(frames_with_contact, 0);
  int first_contact = 1 << 30;
  for (const ContactRecord& c : r.contacts)
    first_contact = std::min(first_contact, c.first_step);
  // the frame at or after the first contact's step holds it
  EXPECT_GE(first, first_contact);
  EXPECT_LT(first, first_contact + 20);
}

TEST(ExecutionFrames, NegativeIntervalIsRefused) {
  SweepScene s;
  PhysicsWorld world(s.scene);
  ExecutionSettings settings;
  settings.record_every = -1;
  EXPECT_THROW(executeTrajectory(world, s.sweep, settings), util::InputError);
}

}  // namespace
}  // namespace nidplan::sim
