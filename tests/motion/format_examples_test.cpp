// docs/formats.md's YAML examples and every shipped file read by the real readers: each block
// marked ```yaml scenario, ```yaml primitive or ```yaml precisions, and every file under
// primitives/ and domains/. A reference whose example no longer reads, or a shipped file that
// does not, fails here with the block's line or the file's name.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/motion/robot_model.h"
#include "nidplan/motion/scene.h"
#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = NIDPLAN_SOURCE_DIR;

struct Example {
  std::string kind;  // scenario, primitive or precisions
  int line = 0;      // of the opening fence in docs/formats.md
  std::string text;
};

// The marked YAML blocks of a Markdown file, in order.
std::vector<Example> examplesOf(const fs::path& file) {
  std::ifstream in(file);
  std::vector<Example> out;
  std::string line;
  int n = 0;
  bool inside = false;
  while (std::getline(in, line)) {
    ++n;
    if (inside) {
      if (line.rfind("```", 0) == 0)
        inside = false;
      else
        out.back().text += line + "\n";
      continue;
    }
    for (const char* kind : {"scenario", "primitive", "precisions"})
      if (line == std::string("```yaml ") + kind) {
        out.push_back({kind, n, ""});
        inside = true;
      }
  }
  EXPECT_FALSE(inside) << file << ": a block is not closed";
  return out;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// A primitive reads, its scenarios pattern matches, and it instantiates in each scenario it
// names (the links, joints and objects it speaks of exist there).
void checkPrimitive(const MotionPrimitive& p) {
  const std::vector<std::string> scenarios = p.scenarioFiles();
  EXPECT_FALSE(scenarios.empty()) << p.file();
  for (const std::string& file : scenarios) {
    SCOPED_TRACE(file);
    const Scene scene = Scene::fromFile(file);
    EXPECT_NO_THROW(p.instantiate(scene, p.defaultBindings(scene)).problem.check());
  }
}

// A copy of the primitives' tree for the examples, whose relative paths (../robots,
// scenarios/grasp_*.yaml, ../domains/robot_table) are the shipped files': robots and domains
// linked, the scenarios' folder a real one of links, so that examples are written beside them.
class FormatExamples : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ =
        fs::path(::testing::TempDir()) / ("nidplan-format-examples-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "primitives" / "scenarios");
    fs::create_directory_symlink(kSource / "primitives" / "robots",
                                 root_ / "primitives" / "robots");
    fs::create_directory_symlink(kSource / "domains", root_ / "domains");
    for (const auto& e : fs::directory_iterator(kSource / "primitives" / "scenarios"))
      fs::create_symlink(e.path(), root_ / "primitives" / "scenarios" / e.path().filename());
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path root_;
};

TEST_F(FormatExamples, EveryMarkedExampleOfTheFormatReferenceReads) {
  const fs::path doc = kSource / "docs" / "formats.md";
  const std::vector<Example> examples = examplesOf(doc);
  std::map<std::string, int> count;
  for (const Example& e : examples) {
    SCOPED_TRACE(doc.string() + ":" + std::to_string(e.line) + ": the " + e.kind + " example");
    ++count[e.kind];
    const std::string name = "doc_example_" + std::to_string(e.line) + ".yaml";
    try {
      if (e.kind == "scenario") {
        const fs::path file = root_ / "primitives" / "scenarios" / name;
        write(file, e.text);
        const Scene scene = Scene::fromFile(file.string());
        EXPECT_FALSE(scene.objects.empty());
      } else if (e.kind == "primitive") {
        const fs::path file = root_ / "primitives" / name;
        write(file, e.text);
        checkPrimitive(MotionPrimitive::fromFile(file.string()));
      } else {  // the precisions example is for the shipped grasp
        const fs::path file = root_ / name;
        write(file, e.text);
        MotionPrimitive p =
            MotionPrimitive::fromFile((kSource / "primitives" / "grasp_cylinder.yaml").string());
        const auto values = [&p] {
          std::vector<double> v;
          for (const auto& parameter : std::as_const(p).tunables())
            v.push_back(parameter.value());
          return v;
        };
        const std::vector<double> before = values();
        applyPrecisionsFile(p, file.string());
        EXPECT_NE(values(), before) << "the example changed no precision";
      }
    } catch (const std::exception& ex) {
      ADD_FAILURE() << ex.what();
    }
  }
  // the reference shows each kind (a renamed marker would otherwise test nothing)
  EXPECT_GE(count["scenario"], 2);
  EXPECT_GE(count["primitive"], 1);
  EXPECT_GE(count["precisions"], 1);
}

// An example that does not read fails the test: a scenario example with a misspelt key.
TEST_F(FormatExamples, AnExampleThatDoesNotReadIsCaught) {
  const std::vector<Example> examples = examplesOf(kSource / "docs" / "formats.md");
  ASSERT_FALSE(examples.empty());
  std::string text = examples.front().text;
  const std::size_t at = text.find("position:");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 9, "positon:");
  const fs::path file = root_ / "primitives" / "scenarios" / "misspelt.yaml";
  write(file, text);
  EXPECT_THROW(Scene::fromFile(file.string()), util::InputError);
}

// Every file under primitives/ and domains/ is read by its reader, and none is left unread.
TEST(ShippedFiles, EveryFileUnderPrimitivesAndDomainsReads) {
  std::set<fs::path> unread;
  for (const char* top : {"primitives", "domains"})
    for (const auto& e : fs::recursive_directory_iterator(kSource / top))
      if (e.is_regular_file() && e.path().filename() != "README.md")
        unread.insert(fs::canonical(e.path()));
  auto read = [&](const fs::path& p) { unread.erase(fs::canonical(p)); };

  const fs::path top = kSource / "primitives";
  for (const auto& e : fs::directory_iterator(top / "robots")) {
    if (e.path().extension() != ".urdf")
      continue;  // a robot's folder of meshes: read through the robot
    SCOPED_TRACE(e.path().string());
    try {
      const RobotModel robot = RobotModel::fromFile(e.path().string());
      for (const Link& l : robot.links())
        for (const CollisionShape& shape : l.shapes)
          if (shape.mesh)
            read(shape.mesh->file);
    } catch (const std::exception& ex) {
      ADD_FAILURE() << ex.what();
    }
    read(e.path());
  }
  // primitives/ and each robot's own primitive folder beside it (one with scenarios/)
  std::vector<fs::path> folders{top};
  for (const auto& e : fs::directory_iterator(top))
    if (e.is_directory() && fs::exists(e.path() / "scenarios"))
      folders.push_back(e.path());
  for (const fs::path& primitives : folders) {
    for (const char* folder : {"scenarios", "worlds"})  // with scenarios/replacements/
      for (const auto& e : fs::recursive_directory_iterator(primitives / folder)) {
        if (!e.is_regular_file())
          continue;
        SCOPED_TRACE(e.path().string());
        EXPECT_NO_THROW(Scene::fromFile(e.path().string()));
        read(e.path());
      }
    for (const auto& e : fs::directory_iterator(primitives)) {
      if (!e.is_regular_file() || e.path().extension() != ".yaml")
        continue;
      SCOPED_TRACE(e.path().string());
      const std::string name = e.path().filename().string();
      const std::size_t dot = name.find('.');
      try {
        if (name.substr(dot) == ".yaml") {
          checkPrimitive(MotionPrimitive::fromFile(e.path().string()));
        } else {  // PRIMITIVE.SOMETHING.yaml: precisions for PRIMITIVE.yaml
          MotionPrimitive p =
              MotionPrimitive::fromFile((primitives / (name.substr(0, dot) + ".yaml")).string());
          applyPrecisionsFile(p, e.path().string());
        }
      } catch (const std::exception& ex) {
        ADD_FAILURE() << ex.what();
      }
      read(e.path());
    }
  }

  // every problem folder (one with a state), with each of its reward files
  for (const auto& e : fs::recursive_directory_iterator(kSource / "domains")) {
    if (!e.is_directory() || !fs::exists(e.path() / "state.dat"))
      continue;
    relational::io::DomainFiles files = relational::io::DomainFiles::inFolder(e.path().string());
    for (const auto& f : fs::directory_iterator(e.path())) {
      const std::string name = f.path().filename().string();
      if (name.rfind("reward", 0) != 0)
        continue;
      SCOPED_TRACE(f.path().string());
      files.reward = f.path().string();
      EXPECT_NO_THROW(relational::io::loadDomain(files));
      read(f.path());
    }
    for (const std::string& file : {files.symbols, files.rules, files.state, files.objects})
      if (fs::exists(file))
        read(file);
  }
  for (const fs::path& p : unread)
    ADD_FAILURE() << p << " is shipped but no reader of this test read it";
}

}  // namespace
}  // namespace nidplan::motion
