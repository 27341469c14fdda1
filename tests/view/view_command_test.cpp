// `nidplan view SCENARIO TRAJECTORY.csv --html FILE`: the page of a trajectory written earlier,
// and the trajectories it refuses, at their file and line, leaving no page behind.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/scene.h"
#include "nidplan/view/trajectory_csv.h"
#include "support/run_nidplan.h"
#include "support/temp_folder.h"

namespace nidplan::view {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
const std::string kScenario = kPrimitives + "scenarios/grasp_1.yaml";

json pageData(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"nidplan-data\">";
  const std::size_t from = page.find(open);
  if (from == std::string::npos)
    throw std::runtime_error("no data script in the page");
  return json::parse(
      page.substr(from + open.size(), page.find("</script>", from) - from - open.size()));
}

class ViewCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = nidplan::testing::freshTempFolder("view-command");
    fs::create_directories(dir_);
    const auto r = nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " +
                                                kScenario + " --planner aico -o " + dir_ + "/t");
    ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
    csv_ = nidplan::testing::readText(dir_ + "/t.csv");
    ASSERT_FALSE(csv_.empty());
  }

  // t.csv with line `line` (1-based) replaced
  std::string edited(int line, const std::string& text) {
    std::istringstream in(csv_);
    std::string out, l;
    for (int k = 1; std::getline(in, l); ++k)
      out += (k == line ? text : l) + "\n";
    const std::string path = dir_ + "/edited.csv";
    std::ofstream(path) << out;
    return path;
  }

  void expectRefused(const std::string& csv, const std::string& where) {
    const auto r = nidplan::testing::runNidplan("view " + kScenario + " " + csv + " --html " +
                                                dir_ + "/page.html");
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_EQ(r.err.rfind(where, 0), 0u) << r.err;  // FILE:LINE first, as compilers write it
    EXPECT_FALSE(fs::exists(dir_ + "/page.html"));
  }

  std::string dir_, csv_;
};

TEST_F(ViewCommand, APageOfTheCsvsRowsPosedByTheKinematics) {
  const auto r =
      nidplan::testing::runNidplan("view " + kScenario + " " + dir_ + "/t.csv --html " + dir_ +
                                   "/page.html --primitive " + kPrimitives + "grasp_cylinder.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  const json data = pageData(nidplan::testing::readText(dir_ + "/page.html"));
  const motion::Scene s = motion::Scene::fromFile(kScenario);
  const Eigen::MatrixXd q = readTrajectoryCsv(*s.robot, dir_ + "/t.csv");
  ASSERT_EQ(data.at("frames").size(), static_cast<std::size_t>(q.rows()));
  EXPECT_FALSE(data.at("physics").get<bool>());
  // the measures motion wrote for the same trajectory, and the grasp point (the measures' point
  // on grasp_center) at the last row as far from the measured target as d says
  const json measures = json::parse(nidplan::testing::readText(dir_ + "/t.json"));
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  for (const json& t : data.at("targets"))
    if (t.at("name") == "d")
      for (int i = 0; i < 3; ++i)
        target[i] = t.at("position")[i].get<double>();
  const json& hand = data.at("frames").back().at("hand");
  const Eigen::Vector3d p(hand[0].get<double>(), hand[1].get<double>(), hand[2].get<double>());
  EXPECT_NEAR((p - target).norm(), measures.at("d").get<double>(), 1e-6);
  motion::Kinematics kin(*s.robot, s.robot_base);
  kin.update(q.row(q.rows() - 1).transpose());
  EXPECT_LT((p - kin.linkPose(s.robot->linkIndex("grasp_center")).translation()).norm(), 0.05);
  EXPECT_NEAR(data.at("measures").at("d").get<double>(), measures.at("d").get<double>(), 1e-9);
  EXPECT_NEAR(data.at("measures").at("c").get<double>(), measures.at("c").get<double>(), 1e-9);
}

TEST_F(ViewCommand, WithExecuteTheFramesAreThePhysics) {
  const auto r = nidplan::testing::runNidplan("view " + kScenario + " " + dir_ + "/t.csv --html " +
                                              dir_ + "/page.html --execute");
  ASSERT_EQ(r.code, 0) << r.err;
  const json data = pageData(nidplan::testing::readText(dir_ + "/page.html"));
  EXPECT_TRUE(data.at("physics").get<bool>());
  EXPECT_GT(data.at("frames").size(), 101u);  // the rows, then the settling
  EXPECT_FALSE(data.contains("measures"));    // no primitive: nothing to judge by
}

TEST_F(ViewCommand, ARowOfAnotherLengthIsRefusedAtItsLine) {
  expectRefused(edited(5, "3,0.1,0.2"), dir_ + "/edited.csv:5: 3 values");
}

TEST_F(ViewCommand, AHeaderOfAnotherRobotIsRefusedAtLineOne) {
  expectRefused(edited(1, "t,j1,j2,j3"), dir_ + "/edited.csv:1: the header");
}

TEST_F(ViewCommand, AValueThatIsNotANumberIsRefusedAtItsColumn) {
  std::istringstream in(csv_);
  std::string l;
  for (int k = 0; k < 4; ++k)
    std::getline(in, l);                                   // line 4
  const std::size_t comma = l.find(',', l.find(',') + 1);  // the end of a1's value
  const std::string bad = l.substr(0, comma) + ",nan" + l.substr(l.find(',', comma + 1));
  expectRefused(edited(4, bad), dir_ + "/edited.csv:4:" + std::to_string(comma + 2) + ": 'nan'");
}

TEST_F(ViewCommand, ATrajectoryOfAnotherScenarioIsRefused) {
  // grasp_1's robot starts elsewhere than row 0 says
  std::string row0 = "0";
  for (int j = 0; j < 14; ++j)
    row0 += ",0.5";
  expectRefused(edited(2, row0), dir_ + "/edited.csv:2: the trajectory does not start");
}

TEST_F(ViewCommand, TimeStepsOutOfOrderAreRefused) {
  std::istringstream in(csv_);
  std::string l;
  for (int k = 0; k < 3; ++k)
    std::getline(in, l);  // line 3: t = 1
  expectRefused(edited(3, "7" + l.substr(l.find(','))), dir_ + "/edited.csv:3:1: t is 7");
}

}  // namespace
}  // namespace nidplan::view
