// The CSV trajectory, the JSON measures and precisions files.

#include "nidplan/motion/motion_report.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "nidplan/motion/primitive_writer.h"
#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

TEST(MotionReport, TrajectoryCsvRoundTrips) {
  Scene scene = Scene::fromFile(kScenes + "planar_objects.yaml");
  Eigen::MatrixXd q(2, 3);
  q << 0.1, 0.2, 0.30000000000000004, -1.0 / 3.0, 0, 1e-17;
  const std::string csv = trajectoryCsv(*scene.robot, q);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,j1,j2,j3");
  for (int t = 0; t < 2; ++t) {
    std::getline(in, line);
    std::istringstream row(line);
    std::string cell;
    std::getline(row, cell, ',');
    EXPECT_EQ(std::stoi(cell), t);
    for (int j = 0; j < 3; ++j) {
      std::getline(row, cell, ',');
      EXPECT_EQ(std::stod(cell), q(t, j));  // exact
    }
  }
}

TEST(MotionReport, MeasuresJson) {
  MotionPlan plan;
  plan.planner = "ompl";
  plan.measures.d = 0.25;
  plan.measures.s = true;
  plan.measures.i = 7;
  plan.measures.worst_pair = "palm - \"box\"";
  plan.ompl.message = "no collision-free end configuration";
  plan.ompl.checks = 1234;
  const std::string json = measuresJson(plan);
  EXPECT_NE(json.find("\"planner\": \"ompl\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"success\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"d\": 0.25,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"i\": 7,"), std::string::npos) << json;
  EXPECT_NE(json.find("palm - \\\"box\\\""), std::string::npos) << json;
  EXPECT_NE(
      json.find(
          "\"fallback_message\": \"no collision-free end configuration\", \"fallback_checks\": "
          "1234, \"via_times\": []}"),
      std::string::npos)
      << json;
}

TEST(MotionReport, PrecisionsFileSetsAlpha) {
  MotionPrimitive p = MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  applyPrecisionsFile(p, kScenes + "precisions_grasp.yaml");
  EXPECT_DOUBLE_EQ(p.tasks()[0].precision.end, 2000.0);
  for (const util::Parameter& a : p.tunables()) {
    if (a.name == "collision.constant") {
      EXPECT_DOUBLE_EQ(a.value(), 0.5);
    }
  }
  try {
    applyPrecisionsFile(p, kScenes + "precisions_bad.yaml");
    FAIL();
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().line, 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("reach.middle"), std::string::npos) << e.what();
  }
}

// What tune writes as OUT/PRIMITIVE.tuned.yaml is taken where a precisions file is asked for
// (motion --precisions, export-rules and run --tuned): its tunable precisions.
TEST(MotionReport, ATunedPrimitiveGivesItsPrecisions) {
  MotionPrimitive tuned = MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  tuned.setPrecision("reach.end", 1234.5);
  tuned.setPrecision("collision.constant", 0.25);
  const std::string dir = ::testing::TempDir();
  const std::string file = dir + "/grasp_cylinder.tuned.yaml";
  {
    std::ofstream f(file);
    f << tunedPrimitiveText(tuned, dir);
  }
  MotionPrimitive p = MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  applyPrecisionsFile(p, file);
  for (const util::Parameter& a : p.tunables())
    for (const util::Parameter& b : tuned.tunables()) {
      if (a.name == b.name) {
        EXPECT_DOUBLE_EQ(a.value(), b.value()) << a.name;
      }
    }
  EXPECT_DOUBLE_EQ(p.tasks()[0].precision.end, 1234.5);
  // a tuned primitive of another action is refused, naming both
  MotionPrimitive home = MotionPrimitive::fromFile(kPrimitives + "homing.yaml");
  try {
    applyPrecisionsFile(home, file);
    FAIL();
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a primitive of graspCylinder, not of"), std::string::npos)
        << e.what();
  }
  std::remove(file.c_str());
}

}  // namespace
}  // namespace nidplan::motion
