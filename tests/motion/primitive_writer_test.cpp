// Writing a tuned primitive: the precisions read back exactly, comments and paths survive.

#include "nidplan/motion/primitive_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

namespace fs = std::filesystem;

const std::string kPrimitives = NIDPLAN_SOURCE_DIR "/primitives/";

TEST(PrimitiveWriter, TunedPrecisionsReadBackExactlyWithCommentsAndPaths) {
  MotionPrimitive p = MotionPrimitive::fromFile(kPrimitives + "place_cylinder.yaml");
  // values that need all 17 digits, inside the bounds
  std::vector<double> values;
  for (const util::Parameter& t : p.tunables()) {
    const double v = std::sqrt(t.min * t.max) * (1.0 + 1.0 / 3.0);
    p.setPrecision(t.name, v);
    values.push_back(v);
  }
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("nidplan-writer-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "place.tuned.yaml").string();
  util::writeFileAtomically(file, tunedPrimitiveText(p, dir.string()));
  const MotionPrimitive back = MotionPrimitive::fromFile(file);
  const util::ParameterSet read = back.tunables();
  ASSERT_EQ(read.size(), values.size());
  for (std::size_t i = 0; i < read.size(); ++i)
    EXPECT_EQ(read[i].value(), values[i]) << read[i].name;  // exactly
  // the rest as it was: comments, the action, and paths that still find the same files
  const std::string text = util::readFile(file);
  EXPECT_NE(text.find("# Placing the cylinder X held in the hand"), std::string::npos);
  EXPECT_EQ(back.action(), p.action());
  EXPECT_EQ(fs::canonical(back.domainFolder()), fs::canonical(p.domainFolder()));
  EXPECT_EQ(back.scenarioFiles().size(), p.scenarioFiles().size());
  fs::remove_all(dir);
}

TEST(PrimitiveWriter, APrecisionWithoutItsEntryIsAnInputError) {
  // a primitive whose tunable field is not written in its precision map
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("nidplan-writer-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string text = util::readFile(kPrimitives + "homing.yaml");
  const MotionPrimitive ok = MotionPrimitive::fromFile(kPrimitives + "homing.yaml");
  const std::string file = (dir / "homing.yaml").string();
  // the file is read when writing: change it after reading the primitive
  util::writeFileAtomically(file, text);
  const MotionPrimitive p = MotionPrimitive::fromFile(file);
  const std::size_t at = text.find("precision: {mid:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, "precision: {middle:");
  util::writeFileAtomically(file, text);
  EXPECT_THROW(tunedPrimitiveText(p, dir.string()), util::InputError);
  EXPECT_NO_THROW(tunedPrimitiveText(ok, dir.string()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nidplan::motion
