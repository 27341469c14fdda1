#include "nidplan/tuning/scenario_noise.h"

#include <gtest/gtest.h>

#include "nidplan/motion/scene_contacts.h"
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

TEST(ScenarioNoise, ALongBarStaysOnTheTableByItsOwnExtentsAndAHeldObjectStaysInTheHand) {
  // home_6's bar is 0.6 m long and 4 cm wide, across a 0.6 m deep table: its circumscribed
  // circle never fits, its footprint does
  const motion::Scene bar = motion::Scene::fromFile(std::string(NIDPLAN_SOURCE_DIR) +
                                                    "/primitives/scenarios/home_6.yaml");
  const motion::Scene s = tuning::perturbScene(bar, 0.05, 3);
  const motion::SceneObject& moved = s.object("bar");
  const motion::SceneObject& table = s.object("table");
  const Eigen::Vector3d c = table.pose().inverse() * moved.pose().translation();
  EXPECT_LE(std::abs(c.x()) + 0.02, 0.3);
  EXPECT_LE(std::abs(c.y()) + 0.3, 0.45);
  // a held object is where the hand is
  const motion::Scene place = motion::Scene::fromFile(std::string(NIDPLAN_SOURCE_DIR) +
                                                      "/primitives/scenarios/place_1.yaml");
  const motion::Scene p = tuning::perturbScene(place, 0.1, 3);
  EXPECT_TRUE(p.object("cyl0").pose().isApprox(place.object("cyl0").pose()));
  EXPECT_FALSE(p.object("box1").pose().isApprox(place.object("box1").pose()));
}

TEST(ScenarioNoise, ObjectsStayClearOfTheRobotAndMayStandCloseByTheirShapes) {
  // home_4 starts with the hand low among three cylinders: drawn freely (as an earlier sampler
  // did), 121 of 200 scenes at 0.1 m put a cylinder into the hand
  const motion::Scene home = motion::Scene::fromFile(std::string(NIDPLAN_SOURCE_DIR) +
                                                     "/primitives/scenarios/home_4.yaml");
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const motion::Scene s = tuning::perturbScene(home, 0.1, seed);
    EXPECT_EQ(motion::objectTouchingRobot(s), "") << "seed " << seed;
    for (std::size_t i = 0; i < s.objects.size(); ++i)
      for (std::size_t j = i + 1; j < s.objects.size(); ++j)
        if (s.objects[i].role != motion::ObjectRole::Support &&
            s.objects[j].role != motion::ObjectRole::Support) {
          EXPECT_FALSE(motion::objectsTouch(s.objects[i], s.objects[j])) << "seed " << seed;
        }
  }
  // place_6's box stands 4 cm from a 30 cm wall, inside the circles about their footprints:
  // with circles no arrangement at 2.5 cm would ever do
  const motion::Scene wall = motion::Scene::fromFile(std::string(NIDPLAN_SOURCE_DIR) +
                                                     "/primitives/scenarios/place_6.yaml");
  const motion::Scene s = tuning::perturbScene(wall, 0.025, 1);
  EXPECT_FALSE(motion::objectsTouch(s.object("box1"), s.object("wall")));
  EXPECT_FALSE(s.object("box1").pose().isApprox(wall.object("box1").pose()));
}
