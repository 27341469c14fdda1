// The trajectory page without a browser: the data it carries (docs/viewer.md), its size, that
// nothing in it can end its scripts early, and the refusals of `motion --html`.

#include "nidplan/view/trajectory_page.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "nidplan/motion/kinematics.h"
#include "nidplan/util/error.h"
#include "nidplan/view/loop_page.h"
#include "support/run_nidplan.h"
#include "support/temp_folder.h"

namespace nidplan::view {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

// The JSON between <script type="application/json" id="nidplan-data"> and its </script>.
json pageData(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"nidplan-data\">";
  const std::size_t from = page.find(open);
  if (from == std::string::npos)
    throw std::runtime_error("no data script in the page");
  const std::size_t to = page.find("</script>", from);
  return json::parse(page.substr(from + open.size(), to - from - open.size()));
}

Eigen::Isometry3d poseOf(const json& a, std::size_t at) {
  auto v = [&](std::size_t i) { return a.at(at + i).get<double>(); };
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(v(0), v(1), v(2));
  p.linear() = Eigen::Quaterniond(v(6), v(3), v(4), v(5)).toRotationMatrix();
  return p;
}

double poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

// The biggest page the issue names: 100 steps of a 14-joint robot with six objects that all
// move, every number with all its digits, and the frames after the motion as motion --execute
// records them.
struct BigRun {
  motion::Scene scene = motion::Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
  motion::MotionPlan plan;
  sim::TrialResult trial;

  BigRun() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    while (scene.objects.size() < 7) {  // the table and six cylinders
      motion::SceneObject o = scene.objects.back();
      o.name = "cyl" + std::to_string(scene.objects.size() + 10);
      o.shape.origin.translation().y() += 0.1;
      scene.objects.push_back(o);
    }
    plan.trajectory = Eigen::MatrixXd::NullaryExpr(101, scene.robot->dof(), [&] { return u(rng); });
    plan.planner = "aico";
    trial.executed = true;
    for (const motion::SceneObject& o : scene.objects)
      if (o.role != motion::ObjectRole::Support) {
        sim::ObjectOutcome out;
        out.name = o.name;
        trial.execution.objects.push_back(out);
      }
    for (int k = 0; k < 101 + 20; ++k) {
      sim::ExecutionFrame f;
      f.step = 4 * k;
      f.row = k <= 100 ? k : -1;
      f.configuration = plan.trajectory.row(std::min(k, 100)).transpose();
      for (std::size_t o = 0; o < trial.execution.objects.size(); ++o) {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        p.linear() =
            Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
        p.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
        f.objects.push_back(p);
      }
      f.contacts.push_back({3, 0, 0.001, Eigen::Vector3d(u(rng), u(rng), u(rng))});
      trial.execution.frames.push_back(f);
    }
  }

  TrajectoryPageInput input() const {
    TrajectoryPageInput in;
    in.title = "big";
    in.scene = &scene;
    in.plan = &plan;
    in.trial = &trial;
    return in;
  }
};

TEST(TrajectoryPage, HundredStepsFourteenJointsSixObjectsStayWellUnderTwoMegabytes) {
  const BigRun run;
  ASSERT_EQ(run.scene.robot->dof(), 14);
  const std::string page = trajectoryPage(run.input());
  const json data = pageData(page);
  ASSERT_EQ(data.at("frames").size(), 121u);
  ASSERT_EQ(data.at("frames")[0].at("objects").size(), 6u * 7u);
  EXPECT_LT(page.size(), 1500000u) << page.size() << " bytes";
  RecordProperty("page_bytes", std::to_string(page.size()));
  // the poses are those given, to 1e-7
  const json& f = data.at("frames")[120];
  EXPECT_LT(poseError(poseOf(f.at("objects"), 7 * 5), run.trial.execution.frames[120].objects[5]),
            1e-6);
}

TEST(TrajectoryPage, TheLinkPosesOfEachFrameAreTheKinematicsOfItsRow) {
  const BigRun run;
  const json data = pageData(trajectoryPage(run.input()));
  const motion::Scene& s = run.scene;
  motion::Kinematics kin(*s.robot, s.robot_base);
  const json& posed = data.at("robot").at("posed");
  for (int row : {0, 37, 100}) {
    kin.update(run.plan.trajectory.row(row).transpose());
    const json& links = data.at("frames")[static_cast<std::size_t>(row)].at("links");
    ASSERT_EQ(links.size(), 7 * posed.size());
    for (std::size_t i = 0; i < posed.size(); ++i)
      EXPECT_LT(poseError(poseOf(links, 7 * i), kin.linkPose(posed[i].get<int>())), 1e-6);
  }
  // every link with a shape is posed, and every shape is listed with its link
  std::size_t shapes = 0;
  for (const motion::Link& l : s.robot->links())
    shapes += l.shapes.size();
  EXPECT_EQ(data.at("robot").at("shapes").size(), shapes);
  EXPECT_EQ(data.at("objects").size(), s.objects.size());
  EXPECT_EQ(data.at("objects")[0].at("moving").get<int>(), -1);  // the table stays
  EXPECT_TRUE(data.at("physics").get<bool>());
}

TEST(TrajectoryPage, NothingInTheDataEndsAScriptEarly) {
  BigRun run;
  run.scene.objects[1].name = "</script><script>alert(1)</script>";
  run.trial.execution.objects[0].name = run.scene.objects[1].name;
  TrajectoryPageInput in = run.input();
  in.title = "</title></script>";
  const std::string page = trajectoryPage(in);
  const std::string plain = pageAround("x", "{}");
  EXPECT_EQ(count(page, "</script>"), count(plain, "</script>"));
  EXPECT_EQ(pageData(page).at("objects")[1].at("name"), run.scene.objects[1].name);
  EXPECT_EQ(pageData(page).at("title"), in.title);
  EXPECT_EQ(count(page, "<title>&lt;/title&gt;&lt;/script&gt;</title>"), 1u);
}

TEST(TrajectoryPage, ATrajectoryOfAnotherRobotIsRefused) {
  BigRun run;
  run.plan.trajectory = Eigen::MatrixXd::Zero(101, 3);
  run.trial.execution.frames.clear();
  try {
    trajectoryPageData(run.input());
    FAIL() << "a 3-column trajectory for a 14-joint robot was taken";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3 columns"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("grasp_1.yaml"), std::string::npos) << e.what();
  }
}

// The loop's page: the actions' frames one after another, each frame naming its action, the
// times running on across actions.
TEST(LoopPage, TheActionsFramesFollowEachOtherEachNamingItsAction) {
  const BigRun big;
  agent::LoopTrial trial;
  trial.world = big.scene;
  const relational::Domain domain;
  for (int a = 0; a < 3; ++a) {
    agent::LoopStep step;
    step.action_text = "act" + std::to_string(a) + "()";
    step.observed_change = "change" + std::to_string(a);
    step.observed_outcome = step.desired_outcome = 0;
    step.executed = a != 1;  // the second found no trajectory: no frames
    if (step.executed) {
      step.execution = big.trial.execution;
      step.execution.frames.resize(static_cast<std::size_t>(10 + a));
    }
    trial.result.steps.push_back(step);
  }
  LoopPageInput in;
  in.title = "loop";
  in.trial = &trial;
  in.domain = &domain;
  const json data = pageData(loopPage(in));
  const json& actions = data.at("actions");
  ASSERT_EQ(actions.size(), 3u);
  EXPECT_EQ(actions[0].at("caption"), "1. act0()");
  EXPECT_EQ(actions[2].at("change"), "change2");
  EXPECT_EQ(actions[2].at("outcome"), "outcome 1 (desired)");
  EXPECT_EQ(actions[0].at("frames").get<int>(), 10);
  EXPECT_EQ(actions[1].at("frames").get<int>(), 0);
  EXPECT_EQ(actions[2].at("first_frame").get<int>(), 10);
  EXPECT_EQ(actions[2].at("frames").get<int>(), 12);
  const json& frames = data.at("frames");
  ASSERT_EQ(frames.size(), 22u);
  double t = -1.0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].at("action").get<int>(), k < 10 ? 0 : 2) << k;
    EXPECT_GT(frames[k].at("t").get<double>(), t) << k;
    t = frames[k].at("t").get<double>();
  }
  // the grasp centre's path is drawn: the robot has the link
  EXPECT_EQ(data.at("robot").at("hand"), "grasp_center");
  EXPECT_EQ(frames[0].at("hand").size(), 3u);
}

// motion --html without --execute: a frame per row, the held object carried by its link
TEST(MotionHtml, WithoutPhysicsAFramePerRowAndTheTaskTargets) {
  const std::string dir = nidplan::testing::freshTempFolder("motion-html");
  fs::create_directories(dir);
  const auto r = nidplan::testing::runNidplan(
      "motion " + kPrimitives + "place_cylinder.yaml " + kPrimitives +
      "scenarios/place_3.yaml --planner aico --html " + dir + "/page.html -o " + dir + "/t");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.out << r.err;
  EXPECT_NE(r.out.find("wrote the trajectory page " + dir + "/page.html"), std::string::npos);
  const std::string page = nidplan::testing::readText(dir + "/page.html");
  EXPECT_EQ(count(page, "<script src"), 0u);  // nothing from the network
  const json data = pageData(page);
  EXPECT_EQ(data.at("schema").get<int>(), kPageSchema);
  EXPECT_FALSE(data.at("physics").get<bool>());
  const std::string csv = nidplan::testing::readText(dir + "/t.csv");
  const std::size_t rows = count(csv, "\n") - 1;
  ASSERT_EQ(data.at("frames").size(), rows);
  for (std::size_t k = 0; k < rows; ++k)
    ASSERT_EQ(data.at("frames")[k].at("row").get<std::size_t>(), k);
  // the held cylinder moves with the hand: its pose differs between the first and last frame
  const motion::Scene s = motion::Scene::fromFile(kPrimitives + "scenarios/place_3.yaml");
  int held = -1;
  for (std::size_t o = 0; o < s.objects.size(); ++o)
    if (s.objects[o].role == motion::ObjectRole::Held)
      held = data.at("objects")[o].at("moving").get<int>();
  ASSERT_GE(held, 0);
  const json& frames = data.at("frames");
  EXPECT_GT(poseError(poseOf(frames[0].at("objects"), 7 * held),
                      poseOf(frames[rows - 1].at("objects"), 7 * held)),
            0.01);
  // the primitive's position tasks and the measured target
  bool d = false;
  for (const json& t : data.at("targets"))
    d = d || t.at("name") == "d";
  EXPECT_TRUE(d);
  EXPECT_GT(data.at("targets").size(), 1u);
  EXPECT_EQ(data.at("verdict").at("success").get<bool>(),
            data.at("measures").at("success").get<bool>());
}

TEST(MotionHtml, AnUnwritablePageIsRefusedBeforeThePlanningAndNothingIsWritten) {
  const std::string dir = nidplan::testing::freshTempFolder("motion-html-bad");
  fs::create_directories(dir);
  const std::string scenario = kPrimitives + "scenarios/grasp_1.yaml";
  auto r =
      nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + scenario +
                                   " --html " + dir + "/no/page.html -o " + dir + "/t");
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(dir + "/no/page.html"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
  const std::string before = nidplan::testing::readText(scenario);
  r = nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + scenario +
                                   " --html " + scenario);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_EQ(nidplan::testing::readText(scenario), before);
}

}  // namespace
}  // namespace nidplan::view
