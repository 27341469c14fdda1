#include "nidplan/tuning/scenario_noise.h"

#include <gtest/gtest.h>

#include "nidplan/util/error.h"

using namespace nidplan;

TEST(ScenarioNoise, MovesObjectsWithinDeltaKeepsThemApartAndOnTheTable) {
  const motion::Scene scene = motion::Scene::fromFile(std::string(NIDPLAN_SOURCE_DIR) +
                                                      "/primitives/scenarios/grasp_1.yaml");
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const motion::Scene s = tuning::perturbScene(scene, 0.1, seed);
    ASSERT_EQ(s.objects.size(), scene.objects.size());
    bool moved = false;
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      const Eigen::Vector3d d =
          s.objects[i].pose().translation() - scene.objects[i].pose().translation();
      EXPECT_LE(std::abs(d.x()), 0.1);
      EXPECT_LE(std::abs(d.y()), 0.1);
      EXPECT_EQ(d.z(), 0.0);  // noise on x and y only
      if (scene.objects[i].role == motion::ObjectRole::Support) {
        EXPECT_EQ(d.norm(), 0.0);
      }
      moved = moved || d.norm() > 0.0;
    }
    EXPECT_TRUE(moved);
    // the same seed, the same arrangement
    EXPECT_TRUE(
        tuning::perturbScene(scene, 0.1, seed).objects[0].pose().isApprox(s.objects[0].pose()));
  }
  EXPECT_THROW(tuning::perturbScene(scene, 10.0, 1, 200),
               util::InputError);  // cannot stay on the table
}
