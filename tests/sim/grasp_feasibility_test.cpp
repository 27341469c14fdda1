// The grasp pose search's counts on two scenes with a known answer: a cylinder alone on the
// table admits a grasp that holds, one walled in 1 cm away admits none.

#include "nidplan/sim/grasp_feasibility.h"

#include <gtest/gtest.h>

#include "nidplan/motion/motion_report.h"

namespace nidplan::sim {
namespace {

const std::string kPrimitives = NIDPLAN_SOURCE_DIR "/primitives/";
const std::string kData = NIDPLAN_SOURCE_DIR "/tests/data/sim/";

struct Search {
  motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  relational::Domain domain = actionDomain(grasp, "");

  GraspFeasibility run(const std::string& scene_file, const GraspPoseSettings& settings) const {
    const motion::Scene scene = motion::Scene::fromFile(scene_file);
    return searchGraspPoses(grasp, scene, grasp.defaultBindings(scene), domain, TrialSettings{},
                            settings);
  }
};

// Four approaches, diagonal to the robot's x axis, at the cylinder's middle.
GraspPoseSettings diagonalPoses() {
  GraspPoseSettings s;
  s.azimuths = 4;
  s.first_azimuth = 0.25 * 3.14159265358979323846;
  s.heights = 1;
  return s;
}

TEST(GraspFeasibility, AFreeCylinderAdmitsAGraspThatHolds) {
  const GraspFeasibility f = Search().run(kData + "grasp_free.yaml", diagonalPoses());
  ASSERT_EQ(f.poses.size(), 4u);
  EXPECT_EQ(f.target, "cyl1");
  const std::vector<int> n = f.counts();
  ASSERT_EQ(n.size(), static_cast<std::size_t>(kGraspStages));
  EXPECT_EQ(n[0], 4);
  for (int s = 1; s < kGraspStages; ++s)
    EXPECT_LE(n[s], n[s - 1]) << toString(static_cast<GraspStage>(s));
  EXPECT_GE(n[static_cast<int>(GraspStage::Success)], 1) << f.mainStop();
  for (const GraspPoseResult& p : f.poses)
    if (p.stage == GraspStage::Success) {
      EXPECT_EQ(p.g, 1000);
      EXPECT_TRUE(p.why.empty()) << p.why;
    }
}

TEST(GraspFeasibility, PosesSpreadOverAzimuthsAndHeights) {
  GraspPoseSettings s;
  s.azimuths = 2;
  s.heights = 3;
  s.height = 0.02;
  s.ik_restarts = 0;
  s.ik_rounds = 1;
  const GraspFeasibility f = Search().run(kData + "grasp_enclosed.yaml", s);
  ASSERT_EQ(f.poses.size(), 6u);
  const double pi = 3.14159265358979323846;
  const double azimuths[] = {0, 0, 0, pi, pi, pi}, heights[] = {-0.02, 0, 0.02};
  for (int k = 0; k < 6; ++k) {
    EXPECT_DOUBLE_EQ(f.poses[k].azimuth, azimuths[k]);
    EXPECT_DOUBLE_EQ(f.poses[k].height, heights[k % 3]);
  }
}

TEST(GraspFeasibility, AWalledInCylinderAdmitsNoGraspThatHolds) {
  const GraspFeasibility f = Search().run(kData + "grasp_enclosed.yaml", diagonalPoses());
  ASSERT_EQ(f.poses.size(), 4u);
  const std::vector<int> n = f.counts();
  EXPECT_EQ(n[static_cast<int>(GraspStage::Held)], 0) << f.mainStop();
  EXPECT_EQ(n[static_cast<int>(GraspStage::Success)], 0);
  for (const GraspPoseResult& p : f.poses) {
    EXPECT_FALSE(p.why.empty());            // each says why it went no further
    if (p.stage == GraspStage::Measures) {  // executed: the fingers cannot close on it
      EXPECT_LT(p.g, 1000);
    }
  }
}

TEST(GraspFeasibility, TheResultDoesNotDependOnTheThreads) {
  GraspPoseSettings s = diagonalPoses();
  s.azimuths = 2;
  s.ik_restarts = 2;
  const Search search;
  const GraspFeasibility one = search.run(kData + "grasp_enclosed.yaml", s);
  s.threads = 2;
  const GraspFeasibility two = search.run(kData + "grasp_enclosed.yaml", s);
  ASSERT_EQ(one.poses.size(), two.poses.size());
  for (std::size_t k = 0; k < one.poses.size(); ++k) {
    EXPECT_EQ(one.poses[k].stage, two.poses[k].stage);
    EXPECT_EQ(one.poses[k].why, two.poses[k].why);
    EXPECT_EQ(one.poses[k].configuration, two.poses[k].configuration);
  }
}

TEST(GraspFeasibility, APrimitiveThatGraspsNoCylinderIsRefused) {
  const motion::MotionPrimitive homing =
      motion::MotionPrimitive::fromFile(kPrimitives + "homing.yaml");
  const motion::Scene scene = motion::Scene::fromFile(kData + "grasp_free.yaml");
  const relational::Domain domain = actionDomain(homing, "");
  EXPECT_THROW(searchGraspPoses(homing, scene, {}, domain, TrialSettings{}, GraspPoseSettings{}),
               util::InputError);
}

}  // namespace
}  // namespace nidplan::sim
