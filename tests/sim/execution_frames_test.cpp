// The frames executeTrajectory records for a viewer: one per trajectory row while the robot
// moves, then every k-th step of the release and the settling, with the objects' poses and
// the contacts between frames.

#include <gtest/gtest.h>

#include "nidplan/sim/execution.h"
#include "nidplan/util/error.h"
#include "sim/scene_builders.h"

namespace nidplan::sim {
namespace {

using testing::linkPoseAt;
using testing::robotOnlyScene;
using testing::standingCylinder;
using testing::table;

// The arm leaning over a table sweeps a1 through a cylinder in the hand's path.
struct Sweep {
  motion::Scene scene = robotOnlyScene();
  Eigen::MatrixXd q;

  Sweep() {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(scene.robot->dof());
    c[scene.robot->dofIndex("a2")] = 1.0;
    c[scene.robot->dofIndex("a4")] = 1.0;
    const Eigen::Vector3d hand = linkPoseAt(scene, c, "grasp_center").translation();
    const int a1 = scene.robot->dofIndex("a1");
    q = Eigen::MatrixXd(21, scene.robot->dof());
    for (int t = 0; t <= 20; ++t) {
      c[a1] = -0.8 + 1.6 * t / 20.0;
      q.row(t) = c.transpose();
    }
    scene.start = q.row(0).transpose();
    const double top = hand.z() - 0.05;
    scene.objects.push_back(table(top, hand.x(), 0.0));
    scene.objects.push_back(
        standingCylinder("hit", Eigen::Vector3d(hand.x(), hand.y(), top + 0.075)));
  }
};

TEST(ExecutionFrames, NoneUnlessAsked) {
  Sweep s;
  PhysicsWorld world(s.scene);
  EXPECT_TRUE(executeTrajectory(world, s.q).frames.empty());
}

TEST(ExecutionFrames, OnePerRowThenEveryKthStepWithPosesAndContacts) {
  Sweep s;
  PhysicsWorld world(s.scene);
  world.step(20);
  ExecutionSettings settings;
  settings.record_every = 7;
  const ExecutionResult r = executeTrajectory(world, s.q, settings);
  // 400 motion steps (4 s of 10 ms) for 20 segments: row t is reached at step 20 t; then 50
  // settling steps (nothing held, no release): every 7th, and the last
  ASSERT_EQ(r.steps, 450);
  ASSERT_EQ(r.frames.size(), 21u + 7u + 1u);
  for (int t = 0; t <= 20; ++t) {
    const ExecutionFrame& f = r.frames[t];
    EXPECT_EQ(f.row, t);
    EXPECT_EQ(f.step, 20 * t);
    EXPECT_LT((f.configuration - s.q.row(t).transpose()).norm(), 1e-12) << "row " << t;
  }
  for (std::size_t k = 21; k < r.frames.size(); ++k) {
    EXPECT_EQ(r.frames[k].row, -1);
    EXPECT_GT(r.frames[k].step, r.frames[k - 1].step);
  }
  EXPECT_EQ(r.frames[21].step, 407);
  EXPECT_EQ(r.frames.back().step, 450);
  // the start pose, then the pose the result ends with
  ASSERT_EQ(r.frames.front().objects.size(), 1u);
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
      EXPECT_EQ(c.object, 0);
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
  Sweep s;
  PhysicsWorld world(s.scene);
  ExecutionSettings settings;
  settings.record_every = -1;
  EXPECT_THROW(executeTrajectory(world, s.q, settings), util::InputError);
}

}  // namespace
}  // namespace nidplan::sim
