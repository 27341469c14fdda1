// A broken robot file gets an InputError naming the file and, where it can be found, the line.

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "nidplan/motion/robot_model.h"
#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

const std::string kData = std::string(NIDPLAN_TEST_DATA) + "/robots/";

struct BrokenRobot {
  std::string file;
  int line;  // 0: no line expected
  std::string words;
};

void PrintTo(const BrokenRobot& c, std::ostream* os) {
  *os << c.file;
}

class BrokenRobotFile : public ::testing::TestWithParam<BrokenRobot> {};

TEST_P(BrokenRobotFile, GivesFileLineAndReason) {
  const BrokenRobot& c = GetParam();
  try {
    RobotModel::fromFile(kData + c.file);
    FAIL() << "no error for " << c.file;
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().file, kData + c.file);
    EXPECT_EQ(e.where().line, c.line) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, BrokenRobotFile,
    ::testing::Values(BrokenRobot{"missing_parent.urdf", 12, "nowhere"},
                      BrokenRobot{"unknown_joint_type.urdf", 12, "hinge"},
                      BrokenRobot{"missing_limits.urdf", 12, "j_nolimit"},
                      BrokenRobot{"loop.urdf", 20, "loop"}, BrokenRobot{"cycle.urdf", 0, "root"},
                      // a loop beside the root: reported, not "the robot has no moving joint"
                      BrokenRobot{"detached_loop.urdf", 13,
                                  "2 links cannot be reached from the root link 'base' (joint "
                                  "'j2' closes a kinematic loop)"},
                      // the link written first hangs below the loop: the loop's joint is named
                      BrokenRobot{"loop_with_a_branch.urdf", 17,
                                  "3 links cannot be reached from the root link 'base' (joint "
                                  "'j2' closes a kinematic loop)"},
                      BrokenRobot{"unreadable.urdf", 12,
                                  "unreadable XML: </robot> before the end of <link>, which "
                                  "opens at line 11"},
                      BrokenRobot{"wrong_close_tag.urdf", 6,
                                  "unreadable XML: </geometry> before the end of <visual>, which "
                                  "opens at line 4"},
                      // tinyxml stops past the last line
                      BrokenRobot{"ends_inside_an_element.urdf", 7,
                                  "unreadable XML: the file ends inside <link>, which opens at "
                                  "line 4"},
                      BrokenRobot{"unterminated_quote.urdf", 4, "unreadable XML"},
                      // tinyxml gives no place for a file without elements
                      BrokenRobot{"empty.urdf", 1, "the file holds no element"},
                      BrokenRobot{"only_a_comment.urdf", 3, "the file holds no element"},
                      BrokenRobot{"not_a_robot.urdf", 3,
                                  "the file's element is <sdf>, not <robot>"},
                      // fuzz/urdf: a character cut short at the end took tinyxml past the text
                      BrokenRobot{"utf8_cut_short.urdf", 18, "ends after 1 of its 3 bytes"},
                      BrokenRobot{"not_utf8.urdf", 2, "the byte 0xFF cannot start a character"},
                      BrokenRobot{"negative_radius.urdf", 11, "must be from 0.001 to 1000 m"},
                      // urdfdom logs it, drops the shape and returns a robot without it
                      BrokenRobot{"unreadable_radius.urdf", 11, "collision element"}));

TEST(RobotModel, ElementsNestedBeyondAnyRobotAreRefusedBeforeTheXmlParserRecursesOnThem) {
  // tinyxml recurses once per level: 100,000 levels overflow its stack
  std::string nested;
  for (int i = 0; i < 100000; ++i)
    nested += "<x>";
  for (int i = 0; i < 100000; ++i)
    nested += "</x>";
  try {
    RobotModel::fromString(
        "<robot name=\"r\">\n<link name=\"a\">\n" + nested + "\n</link>\n</robot>\n", "deep.urdf");
    FAIL() << "no error";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().line, 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("nested more than"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, TagsInCommentsNestNothingAndTheirLinesCount) {
  // 300 opening tags, each on its own line, commented out
  std::string old_links = "<!--\n";
  for (int i = 0; i < 300; ++i)
    old_links += "<link name=\"old" + std::to_string(i) + "\">\n";
  old_links += "-->\n<![CDATA[\n";  // and 300 in character data, a line each
  for (int i = 0; i < 300; ++i)
    old_links += "<x>\n";
  old_links += "]]>\n";
  const std::string robot = "<robot name=\"r\">\n" + old_links + "<link name=\"a\"/>\n</robot>\n";
  EXPECT_NO_THROW(RobotModel::fromString(robot, "commented.urdf"));

  std::string nested;
  for (int i = 0; i < 300; ++i)
    nested += "<x>";
  try {
    RobotModel::fromString("<robot name=\"r\">\n" + old_links + nested + "\n</robot>\n",
                           "commented_deep.urdf");
    FAIL() << "no error";
  } catch (const util::InputError& e) {
    // robot, <!--, links, -->, <![CDATA[, tags, ]]>: the nested tags are on the next line
    EXPECT_EQ(e.where().line, 1 + 1 + 300 + 1 + 1 + 300 + 1 + 1) << e.what();
    EXPECT_NE(std::string(e.what()).find("nested more than"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, MissingFileIsAnIoError) {
  EXPECT_THROW(RobotModel::fromFile(kData + "no_such_robot.urdf"), util::IoError);
}

TEST(RobotModel, NonTextIsAnInputError) {
  EXPECT_THROW(RobotModel::fromString("not xml at all", "x.urdf"), util::InputError);
}

TEST(RobotModel, UnsupportedJointTypeIsAnInputError) {
  const std::string text =
      "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n"
      "<joint name=\"free\" type=\"floating\">\n<parent link=\"a\"/>\n<child link=\"b\"/>\n"
      "</joint>\n</robot>\n";
  try {
    RobotModel::fromString(text, "float.urdf");
    FAIL();
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().line, 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("unsupported"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, UnknownLinkNameIsAnInputError) {
  RobotModel robot = RobotModel::fromFile(kData + "mixed_joints.urdf");
  EXPECT_THROW(robot.linkIndex("nope"), util::InputError);
  EXPECT_THROW(robot.dofIndex("j_fix"), util::InputError);
}

}  // namespace
}  // namespace nidplan::motion
