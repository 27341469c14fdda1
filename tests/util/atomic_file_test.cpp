#include "nidplan/util/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "nidplan/util/error.h"

namespace fs = std::filesystem;
using namespace nidplan::util;

namespace {
fs::path tempDir() {
  std::string t = (fs::temp_directory_path() / "nidplan-atomic-XXXXXX").string();
  EXPECT_NE(::mkdtemp(t.data()), nullptr);
  return t;
}
std::size_t filesIn(const fs::path& d) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}
}  // namespace

TEST(AtomicFile, WritesAndReplaces) {
  const fs::path d = tempDir();
  const std::string f = (d / "rules.dat").string();
  writeFileAtomically(f, "first\n");
  EXPECT_EQ(readFile(f), "first\n");
  writeFileAtomically(f, "second\n");
  EXPECT_EQ(readFile(f), "second\n");
  EXPECT_EQ(filesIn(d), 1u);  // no temporary file left behind
  fs::remove_all(d);
}

TEST(AtomicFile, FailedRenameLeavesTargetAndNoTemporary) {
  // The target is a non-empty directory: rename() must fail, and nothing may change.
  const fs::path d = tempDir();
  const fs::path target = d / "busy";
  fs::create_directory(target);
  std::ofstream(target / "keep") << "keep";
  EXPECT_THROW(writeFileAtomically(target.string(), "new"), IoError);
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(readFile((target / "keep").string()), "keep");
  EXPECT_EQ(filesIn(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, MissingFolderIsAnIoError) {
  EXPECT_THROW(writeFileAtomically("/nonexistent-nidplan-dir/x.dat", "x"), IoError);
  EXPECT_THROW(readFile("/nonexistent-nidplan-dir/x.dat"), IoError);
}
