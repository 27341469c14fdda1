// The pages written by `nidplan motion --execute --html`, `run --html` and `tune` (report.html),
// opened in a real browser (headless Chromium drawing WebGL with SwiftShader): the page's
// self-check (#test) says what three.js has after posing, and that must be what nidplan
// computed: the links where motion's forward kinematics puts them for that row of the
// trajectory CSV, the knocked-over object where Bullet left it, and a drawing that is not
// blank. The screenshots go to the build folder (tools/viewer-screenshots copies them into
// docs/).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/scene.h"
#include "nidplan/sim/execution.h"
#include "nidplan/sim/physics_world.h"
#include "support/run_nidplan.h"
#include "support/temp_folder.h"
#include "view/png_image.h"

namespace nidplan::view {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using nidplan::testing::runCommand;

// A grasp whose fingers sweep the cylinders over (the hand-tuned precisions in grasp_4, three
// cylinders close together): the page must show them fall.
const std::string kPrimitive = "primitives/grasp_cylinder.yaml";
const std::string kScenario = "primitives/scenarios/grasp_4.yaml";
const std::string kTuned = "primitives/grasp_cylinder.tuned-by-hand.yaml";
constexpr int kFrame = 50;  // the frame (trajectory row) whose poses are compared
const char* const kWindow = "1280,800";

bool haveChromium() {
  return fs::exists(NIDPLAN_CHROMIUM);
}

// Headless Chromium on `url`, killed after two minutes at most; its own profile folder, as
// tests run at once.
std::string chromium(const std::string& dir, const std::string& what, const std::string& url) {
  return std::string("timeout -k 10 120 ") + NIDPLAN_CHROMIUM +
         " --headless=new --no-sandbox --use-gl=swiftshader --enable-unsafe-swiftshader"
         " --disable-dev-shm-usage --no-first-run --user-data-dir=" +
         dir + "/profile-" + what + " --window-size=" + kWindow + " --virtual-time-budget=20000 " +
         what + " '" + url + "'";
}

std::string unescapeHtml(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}}) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, from.size(), to);
  }
  return s;
}

// The page's self-check (#test) in the DOM Chromium dumped; null if there is none.
json selfCheckIn(const std::string& dom) {
  const std::string open = "<pre id=\"report\" hidden=\"\">";
  const std::size_t from = dom.find(open);
  const std::size_t to = dom.find("</pre>", from);
  if (from == std::string::npos || to == std::string::npos || to <= from + open.size())
    return nullptr;
  return json::parse(unescapeHtml(dom.substr(from + open.size(), to - from - open.size())));
}

// The data of the page in `file` (its nidplan-data script); null if there is none.
json pageDataOf(const std::string& file) {
  const std::string page = nidplan::testing::readText(file);
  const std::string open = "<script type=\"application/json\" id=\"nidplan-data\">";
  const std::size_t from = page.find(open);
  if (from == std::string::npos)
    return nullptr;
  return json::parse(
      page.substr(from + open.size(), page.find("</script>", from) - from - open.size()));
}

Eigen::MatrixXd readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // t,JOINT...
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    std::getline(s, cell, ',');  // t
    std::vector<double> row;
    while (std::getline(s, cell, ','))
      row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  Eigen::MatrixXd q(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      q(r, c) = rows[r][c];
  return q;
}

// A column-major 4x4 matrix of three.js as a pose.
Eigen::Isometry3d poseOf(const json& m) {
  Eigen::Matrix4d a;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      a(r, c) = m.at(4 * c + r).get<double>();
  Eigen::Isometry3d p;
  p.matrix() = a;
  return p;
}

double poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

// The share of the canvas's pixels (the report's [x, y, width, height]) that are not the
// page's background, and how many colours it has: the canvas alone, as the side panel's text
// would not be blank even without WebGL.
double canvasPixelsOffBackground(const nidplan::testing::PngImage& img, const json& canvas,
                                 std::size_t* colour_count = nullptr) {
  const int x0 = canvas[0].get<int>(), y0 = canvas[1].get<int>();
  const int w = std::min(canvas[2].get<int>(), img.width - x0),
            h = std::min(canvas[3].get<int>(), img.height - y0);
  if (w < 100 || h < 100)
    return 0.0;
  const std::uint32_t background = 0xeef1f4;
  long differing = 0;
  std::set<std::uint32_t> colours;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const std::uint32_t p = img.pixel(x, y);
      colours.insert(p);
      int d = 0;
      for (int sh : {0, 8, 16})
        d += std::abs(static_cast<int>((p >> sh) & 0xff) -
                      static_cast<int>((background >> sh) & 0xff));
      if (d > 24)
        ++differing;
    }
  if (colour_count != nullptr)
    *colour_count = colours.size();
  return static_cast<double>(differing) / (static_cast<double>(w) * h);
}

// One run of everything, as CTest runs each test in a process of its own: a motion, two
// browser launches (the DOM, the screenshot), then the checks below on what they gave.
struct BrowserRun {
  std::string dir_;
  nidplan::testing::CommandResult motion_, dom_, shot_;
  json report_;

  BrowserRun() {
    dir_ = nidplan::testing::freshTempFolder("viewer-browser");
    fs::create_directories(dir_);
    // from the source folder, so the page names the files as a user there would
    motion_ =
        runCommand("cd " + std::string(NIDPLAN_SOURCE_DIR) + " && " + NIDPLAN_BINARY + " motion " +
                   kPrimitive + " " + kScenario + " --tuned graspCylinder=" + kTuned +
                   " --execute --html " + dir_ + "/page.html -o " + dir_ + "/trajectory");
    if (!fs::exists(dir_ + "/page.html"))
      return;
    const std::string page = "file://" + dir_ + "/page.html";
    dom_ = runCommand(chromium(dir_, "--dump-dom", page + "#test&frame=" + std::to_string(kFrame)));
    report_ = selfCheckIn(dom_.out);
    if (report_.is_null())
      return;
    // the picture: the last frame, the knocked-over cylinders lying where they fell
    const int last = report_.at("frames").get<int>() - 1;
    shot_ = runCommand("cd " + dir_ + " && " +
                       chromium(dir_, "--screenshot=" + dir_ + "/shot.png",
                                page + "#frame=" + std::to_string(last)));
    if (fs::exists(dir_ + "/shot.png")) {
      fs::create_directories(NIDPLAN_SCREENSHOT_DIR);
      fs::copy_file(dir_ + "/shot.png", std::string(NIDPLAN_SCREENSHOT_DIR) + "/motion.png",
                    fs::copy_options::overwrite_existing);
    }
  }

  static motion::Scene scene() {
    return motion::Scene::fromFile(std::string(NIDPLAN_SOURCE_DIR) + "/" + kScenario);
  }
  // the objects the run knocked over, as the motion command reports them
  std::vector<std::string> knockedOver() const {
    static const std::regex line(R"(\n  knocked over (\w+):)");
    std::vector<std::string> names;
    for (auto m = std::sregex_iterator(motion_.out.begin(), motion_.out.end(), line);
         m != std::sregex_iterator(); ++m)
      names.push_back((*m)[1].str());
    return names;
  }

  void readyWithOneMeshPerShapeAndObject() const;
  void linksAndShapesAtAFrameAreTheForwardKinematicsOfThatCsvRow() const;
  void knockedOverObjectEndsWhereBulletLeftIt() const;
  void screenshotShowsTheSceneNotTheBackground() const;
};

void BrowserRun::readyWithOneMeshPerShapeAndObject() const {
  EXPECT_TRUE(report_.at("ready").get<bool>());
  EXPECT_TRUE(report_.at("webgl").get<bool>()) << report_.at("error");
  EXPECT_EQ(report_.at("three").get<std::string>(), "111");
  const motion::Scene s = scene();
  std::size_t shapes = 0;
  for (const motion::Link& l : s.robot->links())
    shapes += l.shapes.size();
  EXPECT_EQ(report_.at("robot_meshes").get<std::size_t>(), shapes);
  EXPECT_EQ(report_.at("object_meshes").get<std::size_t>(), s.objects.size());
  std::set<std::string> names;
  for (const auto& [name, m] : report_.at("objects_final").items())
    names.insert(name);
  for (const motion::SceneObject& o : s.objects)
    EXPECT_TRUE(names.count(o.name)) << o.name;
  EXPECT_EQ(report_.at("frame").get<int>(), kFrame);
  EXPECT_GT(report_.at("contact_dots").get<int>(), 0);  // the sweep through the obstacle
}

void BrowserRun::linksAndShapesAtAFrameAreTheForwardKinematicsOfThatCsvRow() const {
  const motion::Scene s = scene();
  const Eigen::MatrixXd q = readCsv(dir_ + "/trajectory.csv");
  ASSERT_EQ(q.cols(), s.robot->dof());
  ASSERT_GT(q.rows(), kFrame);
  motion::Kinematics kin(*s.robot, s.robot_base);
  kin.update(q.row(kFrame).transpose());
  const json& links = report_.at("links");
  ASSERT_TRUE(links.contains("grasp_center"));  // the hand
  for (const auto& [name, m] : links.items())
    EXPECT_LT(poseError(poseOf(m), kin.linkPose(s.robot->linkIndex(name))), 1e-6) << name;
  // and each shape at its origin in its link, in the URDF's order
  const json& meshes = report_.at("meshes");
  std::size_t k = 0;
  for (int l = 0; l < s.robot->linkCount(); ++l)
    for (const motion::CollisionShape& shape : s.robot->link(l).shapes) {
      ASSERT_LT(k, meshes.size());
      EXPECT_EQ(meshes[k].at("link").get<std::string>(), s.robot->link(l).name);
      EXPECT_LT(poseError(poseOf(meshes[k].at("matrix")), kin.linkPose(l) * shape.origin), 1e-6)
          << s.robot->link(l).name;
      ++k;
    }
  // a different row puts the hand elsewhere: the comparison is of this frame
  motion::Kinematics other(*s.robot, s.robot_base);
  other.update(q.row(q.rows() - 1).transpose());
  const int hand = s.robot->linkIndex("grasp_center");
  EXPECT_GT(poseError(poseOf(links.at("grasp_center")), other.linkPose(hand)), 1e-3);
}

void BrowserRun::knockedOverObjectEndsWhereBulletLeftIt() const {
  const std::vector<std::string> names = knockedOver();
  ASSERT_FALSE(names.empty()) << "the run knocked nothing over:\n" << motion_.out;
  // the trajectory of the CSV executed again, in a fresh world: the same physics (a grasp's,
  // which settles in full before its grasp test)
  const motion::Scene s = scene();
  sim::PhysicsWorld world(s);
  const sim::ExecutionResult r =
      sim::executeTrajectory(world, readCsv(dir_ + "/trajectory.csv"), sim::settlingInFull({}));
  for (const std::string& name : names) {
    const sim::ObjectOutcome& o = r.object(name);
    EXPECT_TRUE(o.knocked_over) << name;
    const Eigen::Isometry3d shown = poseOf(report_.at("objects_final").at(name));
    EXPECT_LT(poseError(shown, o.final), 1e-6) << name;
    EXPECT_GT(poseError(shown, o.start), 0.01) << name;  // it fell: not the start pose kept
  }
}

void BrowserRun::screenshotShowsTheSceneNotTheBackground() const {
  ASSERT_TRUE(fs::exists(dir_ + "/shot.png")) << shot_.out << shot_.err;
  const nidplan::testing::PngImage img = nidplan::testing::readPng(dir_ + "/shot.png");
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 800);
  std::size_t colours = 0;
  EXPECT_GT(canvasPixelsOffBackground(img, report_.at("canvas"), &colours), 0.02)
      << "the canvas is (nearly) all background";
  EXPECT_GT(colours, 50u);  // shading, not a flat fill
  EXPECT_GT(report_.at("drawn_pixels").get<long>(), 0);
}

TEST(Browser, MotionPageShowsWhatNidplanComputed) {
  if (!haveChromium())
    GTEST_SKIP() << "no Chromium at " << NIDPLAN_CHROMIUM
                 << " (tools/deps.sh installs Debian's chromium): the page is not opened";
  const BrowserRun run;
  ASSERT_TRUE(fs::exists(run.dir_ + "/page.html")) << run.motion_.out << run.motion_.err;
  ASSERT_TRUE(run.report_.is_object()) << "no self-check in the page's DOM:\n"
                                       << run.dom_.out.substr(0, 2000) << run.dom_.err;
  {
    SCOPED_TRACE("ready, with a mesh per shape and object");
    run.readyWithOneMeshPerShapeAndObject();
  }
  {
    SCOPED_TRACE("the links at frame k: the forward kinematics of row k");
    run.linksAndShapesAtAFrameAreTheForwardKinematicsOfThatCsvRow();
  }
  {
    SCOPED_TRACE("the knocked-over object: where Bullet left it");
    run.knockedOverObjectEndsWhereBulletLeftIt();
  }
  {
    SCOPED_TRACE("the screenshot: not blank");
    run.screenshotShowsTheSceneNotTheBackground();
  }
}

// The page of `nidplan run --html`: a on b in the robot_table world (grasp, then place), opened
// once for the DOM and once for a screenshot late in the placing.
TEST(Browser, RunPageShowsTheActionsOneAfterAnotherWithTheirCaptions) {
  if (!haveChromium())
    GTEST_SKIP() << "no Chromium at " << NIDPLAN_CHROMIUM
                 << " (tools/deps.sh installs Debian's chromium): the page is not opened";
  const std::string dir = nidplan::testing::freshTempFolder("viewer-browser-run");
  fs::create_directories(dir);
  const auto run = runCommand(
      "cd " + std::string(NIDPLAN_SOURCE_DIR) + " && " + NIDPLAN_BINARY +
      " run domains/robot_table --world primitives/worlds/robot_table.yaml --primitives "
      "primitives --tuned graspCylinder=" +
      kTuned + " --reward domains/robot_table/reward-stack.dat --html " + dir + "/run.html");
  ASSERT_EQ(run.code, 0) << run.out << run.err;
  // the steps as the command prints them: "   1. graspCylinder(a)  ...  outcome 1 (desired)"
  static const std::regex step_line(R"(\n +(\d+)\. (\S+\([^)]*\)) .*)");
  std::vector<std::string> actions;
  for (auto m = std::sregex_iterator(run.out.begin(), run.out.end(), step_line);
       m != std::sregex_iterator(); ++m)
    actions.push_back((*m)[2].str());
  ASSERT_EQ(actions.size(), 2u) << run.out;

  const json data = pageDataOf(dir + "/run.html");
  ASSERT_TRUE(data.is_object());
  const json& place = data.at("actions").at(1);
  const int frame = place.at("first_frame").get<int>() + 3 * place.at("frames").get<int>() / 4;

  const std::string page = "file://" + dir + "/run.html#test&frame=" + std::to_string(frame);
  const auto dom = runCommand(chromium(dir, "--dump-dom", page));
  const json report = selfCheckIn(dom.out);
  ASSERT_TRUE(report.is_object()) << dom.out.substr(0, 2000) << dom.err;
  EXPECT_TRUE(report.at("ready").get<bool>());
  EXPECT_TRUE(report.at("webgl").get<bool>()) << report.at("error");
  EXPECT_EQ(report.at("frames").get<std::size_t>(), data.at("frames").size());
  // one caption per action, in order, with the change the command printed for it
  const json& captions = report.at("actions");
  ASSERT_EQ(captions.size(), actions.size());
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const std::string caption = captions[i].get<std::string>();
    EXPECT_EQ(caption.find(actions[i]), 0u) << caption;
    const std::string change = data.at("actions")[i].at("change").get<std::string>();
    EXPECT_NE(caption.find(change), std::string::npos) << caption;
    EXPECT_NE(run.out.find(change), std::string::npos) << change;
    EXPECT_NE(caption.find("outcome 1 (desired)"), std::string::npos) << caption;
  }
  // the frame shown belongs to the placing, and says so
  EXPECT_NE(report.at("hud").get<std::string>().find("2. " + actions[1]), std::string::npos)
      << report.at("hud");
  // at the end a stands on b, as the physics left them: on(a b) observed
  const Eigen::Isometry3d a = poseOf(report.at("objects_final").at("a"));
  const Eigen::Isometry3d b = poseOf(report.at("objects_final").at("b"));
  EXPECT_LT((a.translation() - b.translation()).head<2>().norm(), 0.03);
  EXPECT_NEAR(a.translation().z() - b.translation().z(), 0.03 + 0.075, 0.02);  // half b, half a

  const auto shot =
      runCommand("cd " + dir + " && " +
                 chromium(dir, "--screenshot=" + dir + "/shot.png",
                          "file://" + dir + "/run.html#frame=" + std::to_string(frame)));
  ASSERT_TRUE(fs::exists(dir + "/shot.png")) << shot.out << shot.err;
  const nidplan::testing::PngImage img = nidplan::testing::readPng(dir + "/shot.png");
  EXPECT_GT(canvasPixelsOffBackground(img, report.at("canvas")), 0.02);
  fs::create_directories(NIDPLAN_SCREENSHOT_DIR);
  fs::copy_file(dir + "/shot.png", std::string(NIDPLAN_SCREENSHOT_DIR) + "/run.png",
                fs::copy_options::overwrite_existing);
}

// The report of `nidplan tune` (OUT/report.html): a small physics run of the grasp on two
// scenarios under --objective success-first, the page opened on the second scenario at a frame
// of the best candidate's view.
TEST(Browser, TuneReportShowsBestAndExpertSideBySide) {
  if (!haveChromium())
    GTEST_SKIP() << "no Chromium at " << NIDPLAN_CHROMIUM
                 << " (tools/deps.sh installs Debian's chromium): the page is not opened";
  const std::string dir = nidplan::testing::freshTempFolder("viewer-browser-tune");
  fs::create_directories(dir);
  const std::vector<std::string> scenarios = {"primitives/scenarios/grasp_1.yaml",
                                              "primitives/scenarios/grasp_2.yaml"};
  const std::string source = std::string(NIDPLAN_SOURCE_DIR) + "/";
  const auto tune = runCommand(
      "cd " + source + " && " + NIDPLAN_BINARY + " tune " + kPrimitive + " --scenarios " +
      scenarios[0] + " " + scenarios[1] +
      " --evaluations 5 --restarts 1 --lambda 4 --motion-planner aico --objective success-first "
      "--out " +
      dir + "/out");
  ASSERT_TRUE(tune.code == 0 || tune.code == 1) << tune.out << tune.err;
  ASSERT_TRUE(fs::exists(dir + "/out/report.html")) << tune.out;
  // the best candidate's plan in the second scenario, as motion plans it with its precisions
  // (AICO alone in both: the fallback's plan depends on its seed, which differs between them)
  const auto motion = runCommand("cd " + source + " && " + NIDPLAN_BINARY + " motion " +
                                 kPrimitive + " " + scenarios[1] + " --planner aico --precisions " +
                                 dir + "/out/precisions.yaml -o " + dir + "/best");
  ASSERT_TRUE(motion.code == 0 || motion.code == 1) << motion.out << motion.err;
  const Eigen::MatrixXd q = readCsv(dir + "/best.csv");
  const int frame = static_cast<int>(q.rows()) / 2;

  const std::string page =
      "file://" + dir + "/out/report.html#scenario=1&frame=" + std::to_string(frame);
  const auto dom = runCommand(chromium(dir, "--dump-dom", page + "&test"));
  const json report = selfCheckIn(dom.out);
  ASSERT_TRUE(report.is_object()) << dom.out.substr(0, 2000) << dom.err;
  EXPECT_TRUE(report.at("ready").get<bool>());
  EXPECT_EQ(report.at("error").get<std::string>(), "");
  EXPECT_EQ(report.at("plots").get<int>(), 2);  // gamma.svg and success.svg
  // table 5.2 with the objective minimised beside gamma, a row for CMA and for the expert
  const json& contestants = report.at("contestants");
  ASSERT_EQ(contestants.size(), 3u);
  EXPECT_EQ(contestants[0], json::array({"", "gamma", "success-first", "s", "d [m]", "c", "m",
                                         "l [rad]", "i", "g"}));
  EXPECT_EQ(contestants[2][0], "expert");
  // one entry per scenario, in the order given
  EXPECT_EQ(report.at("scenarios"), json::array({"grasp_1.yaml", "grasp_2.yaml"}));
  EXPECT_EQ(report.at("scenario").get<int>(), 1);
  // both views: a mesh per robot shape and per object of the scene
  const motion::Scene scene = motion::Scene::fromFile(source + scenarios[1]);
  std::size_t shapes = 0;
  for (const motion::Link& l : scene.robot->links())
    shapes += l.shapes.size();
  for (const std::string who : {"best", "expert"}) {
    const json& v = report.at("views").at(who);
    EXPECT_TRUE(v.at("webgl").get<bool>()) << who;
    EXPECT_EQ(v.at("robot_meshes").get<std::size_t>(), shapes) << who;
    EXPECT_EQ(v.at("object_meshes").get<std::size_t>(), scene.objects.size()) << who;
    EXPECT_GT(v.at("drawn_pixels").get<long>(), 0) << who;
  }
  // the best candidate's view at frame K: the hand where forward kinematics of row K puts it
  const json& best = report.at("views").at("best");
  ASSERT_EQ(best.at("frame").get<int>(), frame);
  // ... and the expert's at the same time: its last frame not after the best's frame K
  {
    const json data = pageDataOf(dir + "/out/report.html");
    ASSERT_TRUE(data.is_object());
    const json& scenario = data.at("scenarios").at(1);
    const double t = scenario.at("best").at("frames").at(frame).at("t").get<double>();
    const json& frames = scenario.at("expert").at("frames");
    int expected = 0;
    while (expected + 1 < static_cast<int>(frames.size()) &&
           frames[expected + 1].at("t").get<double>() <= t)
      ++expected;
    EXPECT_EQ(report.at("views").at("expert").at("frame").get<int>(), expected);
  }
  ASSERT_EQ(best.at("row").get<int>(), frame);
  motion::Kinematics kin(*scene.robot, scene.robot_base);
  kin.update(q.row(frame).transpose());
  const int hand = scene.robot->linkIndex("grasp_center");
  const Eigen::Isometry3d shown = poseOf(best.at("links").at("grasp_center"));
  EXPECT_LT(poseError(shown, kin.linkPose(hand)), 1e-6);
  kin.update(q.row(q.rows() - 1).transpose());
  EXPECT_GT(poseError(shown, kin.linkPose(hand)), 1e-3);  // another row: elsewhere
  // the precisions table: precisions.yaml's values, beside the primitive's own
  const motion::MotionPrimitive expert = motion::MotionPrimitive::fromFile(source + kPrimitive);
  const util::ParameterSet tunables = expert.tunables();
  std::map<std::string, double> yaml;
  {
    std::istringstream in(nidplan::testing::readText(dir + "/out/precisions.yaml"));
    std::string line;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#')
        yaml[line.substr(0, line.find(':'))] = std::stod(line.substr(line.find(':') + 1));
  }
  const json& table = report.at("precisions");
  ASSERT_EQ(table.size(), tunables.size());
  ASSERT_EQ(yaml.size(), tunables.size());
  for (std::size_t i = 0; i < tunables.size(); ++i) {
    const std::string name = table[i].at("name").get<std::string>();
    EXPECT_EQ(name, tunables[i].name);
    EXPECT_EQ(table[i].at("best").get<double>(), yaml.at(name)) << name;
    EXPECT_EQ(table[i].at("expert").get<double>(), tunables[i].value()) << name;
    EXPECT_EQ(table[i].at("min").get<double>(), tunables[i].min) << name;
    EXPECT_EQ(table[i].at("max").get<double>(), tunables[i].max) << name;
  }

  const auto shot =
      runCommand("cd " + dir + " && " + chromium(dir, "--screenshot=" + dir + "/shot.png", page));
  ASSERT_TRUE(fs::exists(dir + "/shot.png")) << shot.out << shot.err;
  const nidplan::testing::PngImage img = nidplan::testing::readPng(dir + "/shot.png");
  for (const std::string who : {"best", "expert"})
    EXPECT_GT(canvasPixelsOffBackground(img, report.at("views").at(who).at("canvas")), 0.02)
        << who << ": the canvas is (nearly) all background";
  fs::create_directories(NIDPLAN_SCREENSHOT_DIR);
  fs::copy_file(dir + "/shot.png", std::string(NIDPLAN_SCREENSHOT_DIR) + "/tune-report.png",
                fs::copy_options::overwrite_existing);
}

}  // namespace
}  // namespace nidplan::view
