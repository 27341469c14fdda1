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

// A rules file kept elsewhere behind a link: the file is replaced, the link stays a link, and
// a file only its owner may read stays so.
TEST(AtomicFile, FollowsALinkAndKeepsThePermissions) {
  const fs::path d = tempDir();
  fs::create_directories(d / "store");
  const std::string real = (d / "store" / "rules.dat").string();
  writeFileAtomically(real, "old\n");
  ::chmod(real.c_str(), 0600);
  fs::create_symlink("store/rules.dat", d / "rules.dat");
  writeFilesAtomically({{(d / "rules.dat").string(), "new\n"}});
  EXPECT_TRUE(fs::is_symlink(d / "rules.dat"));
  EXPECT_EQ(readFile(real), "new\n");
  writeFileAtomically((d / "rules.dat").string(), "newer\n");
  EXPECT_TRUE(fs::is_symlink(d / "rules.dat"));
  EXPECT_EQ(readFile(real), "newer\n");
  struct stat st {};
  ASSERT_EQ(::stat(real.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(filesIn(d / "store"), 1u);
  fs::remove_all(d);
}

// A link to a file not there yet names the file to make (as a shell's `>`); a loop of links
// is an error, and changes nothing.
TEST(AtomicFile, ADanglingLinkIsFollowedAndALoopRefused) {
  const fs::path d = tempDir();
  fs::create_directories(d / "store");
  fs::create_symlink("store/rules.dat", d / "rules.dat");
  fs::create_symlink("rules.dat", d / "again.dat");  // a link to the link
  writeFileAtomically((d / "again.dat").string(), "made\n");
  EXPECT_TRUE(fs::is_symlink(d / "rules.dat"));
  EXPECT_TRUE(fs::is_symlink(d / "again.dat"));
  EXPECT_EQ(readFile((d / "store" / "rules.dat").string()), "made\n");
  fs::create_symlink("b.dat", d / "a.dat");
  fs::create_symlink("a.dat", d / "b.dat");
  EXPECT_THROW(checkWritable((d / "a.dat").string()), IoError);
  EXPECT_THROW(writeFileAtomically((d / "a.dat").string(), "x\n"), IoError);
  EXPECT_TRUE(fs::is_symlink(d / "a.dat"));
  EXPECT_EQ(filesIn(d), 5u);  // store, rules, again, a, b: no temporary
  fs::remove_all(d);
}

TEST(AtomicFile, AnOutputThatIsAnInputIsRefusedByAnyName) {
  const fs::path d = tempDir();
  const std::string in = (d / "experience.dat").string();
  writeFileAtomically(in, "x\n");
  fs::create_symlink("experience.dat", d / "link.dat");
  for (const std::string& out :
       {in, (d / "." / "experience.dat").string(), (d / "link.dat").string()}) {
    try {
      checkNotAnInput(out, {(d / "other.dat").string(), in});
      ADD_FAILURE() << out;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("it is the input " + in), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(checkNotAnInput((d / "rules.dat").string(), {in}));  // not there yet
  EXPECT_EQ(readFile(in), "x\n");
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

TEST(AtomicFile, SeveralFilesAreAllWrittenOrNoneChanged) {
  const fs::path d = tempDir();
  const std::string a = (d / "a.csv").string(), b = (d / "b.json").string();
  writeFileAtomically(a, "old a");
  fs::create_directory(d / "c.svg");  // a folder where the last file should go
  EXPECT_THROW(writeFilesAtomically({{a, "new a"}, {b, "new b"}, {(d / "c.svg").string(), "c"}}),
               IoError);
  EXPECT_EQ(readFile(a), "old a");
  EXPECT_FALSE(fs::exists(b));
  EXPECT_EQ(filesIn(d), 2u);  // a.csv and the folder: no temporaries
  writeFilesAtomically({{a, "new a"}, {b, "new b"}});
  EXPECT_EQ(readFile(a), "new a");
  EXPECT_EQ(readFile(b), "new b");
  EXPECT_EQ(filesIn(d), 3u);
  fs::remove_all(d);
}

TEST(AtomicFile, CheckWritableFindsWhatWritingWouldLater) {
  const fs::path d = tempDir();
  std::ofstream(d / "plain") << "x";
  fs::create_directory(d / "folder");
  EXPECT_NO_THROW(checkWritable((d / "new.csv").string()));
  // a missing folder: refused, unless the writer makes it first
  EXPECT_THROW(checkWritable((d / "not" / "yet" / "made.csv").string()), IoError);
  EXPECT_NO_THROW(checkWritable((d / "not" / "yet" / "made.csv").string(), true));
  EXPECT_THROW(checkWritable((d / "plain" / "x.csv").string(), true), IoError);
  EXPECT_THROW(checkWritable((d / "folder").string()), IoError);           // it is a folder
  EXPECT_THROW(checkWritable((d / "new").string() + "/"), IoError);        // names a folder
  EXPECT_THROW(checkWritable((d / "plain" / "x.csv").string()), IoError);  // under a file
  EXPECT_THROW(readFile((d / "folder").string()), IoError);
  EXPECT_EQ(filesIn(d), 2u);  // checking writes nothing
  fs::remove_all(d);
}
