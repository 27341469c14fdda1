// Fault test: a full disk (a small tmpfs, mounted for the test; skipped where mounting is not
// allowed) while a run writes its checkpoints or its outputs: exit code 2 with the system's
// reason, the earlier run's files as they were, and no temporary file left.

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "support/run_nidplan.h"

namespace {

namespace fs = std::filesystem;
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

// A tmpfs of 64 KiB mounted at a fresh folder for the test's life; mounted() is false (with
// why()) where the test may not mount one.
class SmallDisk {
 public:
  SmallDisk() : dir_(::testing::TempDir() + "nidplan-disk-" + std::to_string(::getpid())) {
    fs::create_directories(dir_);
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=64k") == 0;
    if (!mounted_)
      why_ = std::strerror(errno);
  }
  ~SmallDisk() {
    if (mounted_)
      ::umount2(dir_.c_str(), MNT_DETACH);
    fs::remove_all(dir_);
  }
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  const std::string& dir() const { return dir_; }

  /// Fills the disk but `pages_left` free pages (a file of whole pages, grown until the disk
  /// is full, then cut back).
  void fill(std::size_t pages_left) {
    const std::string filler = dir_ + "/filler";
    {
      std::ofstream out(filler, std::ios::binary);
      const std::string page(4096, 'x');
      while (out.write(page.data(), static_cast<std::streamsize>(page.size())) && out.flush()) {
      }
    }
    const auto size = fs::file_size(filler) / 4096 * 4096;
    fs::resize_file(filler, size - std::min<std::uintmax_t>(size, pages_left * 4096));
  }

 private:
  std::string dir_, why_;
  bool mounted_ = false;
};

// Every file in `dir`, by name, with its contents.
std::map<std::string, std::string> filesIn(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    out[e.path().filename().string()] = nidplan::testing::readText(e.path().string());
  return out;
}

bool hasTemporaries(const std::string& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos)
      return true;
  return false;
}

std::string evaluate(const std::string& noise, const std::string& out) {
  return "evaluate " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
         "scenarios/home_1.yaml --planner aico --threads 1 --noise " + noise + " --out " + out;
}

// An evaluation into the disk's folder `eval` (its files returned), then a second one of other
// levels with the disk full but `pages_left` pages: its result.
std::map<std::string, std::string> evaluateTwice(SmallDisk& disk, std::size_t pages_left,
                                                 nidplan::testing::CommandResult& second) {
  const std::string out = disk.dir() + "/eval";
  const auto first = nidplan::testing::runNidplan(evaluate("0:0.1:0.05", out));
  EXPECT_EQ(first.code, 0) << first.err;
  const auto before = filesIn(out);
  disk.fill(pages_left);
  second = nidplan::testing::runNidplan(evaluate("0:0.2:0.1", out));
  EXPECT_EQ(second.code, 2) << second.err;
  EXPECT_NE(second.err.find("No space left on device"), std::string::npos) << second.err;
  EXPECT_FALSE(hasTemporaries(disk.dir()));
  return before;
}

}  // namespace

// No room for the first checkpoint: refused at it, the earlier evaluation's files untouched.
TEST(FullDisk, ACheckpointThatDoesNotFitLeavesTheEarlierFiles) {
  SmallDisk disk;
  if (!disk.mounted())
    GTEST_SKIP() << "cannot mount a tmpfs here (" << disk.why() << "): run as root";
  nidplan::testing::CommandResult r;
  const auto before = evaluateTwice(disk, 0, r);
  EXPECT_NE(r.err.find("checkpoint-evaluate.json: No space left on device"), std::string::npos)
      << r.err;
  EXPECT_TRUE(filesIn(disk.dir() + "/eval") == before);

  // tune over an earlier run (--force): its first checkpoint does not fit either
  fs::remove(disk.dir() + "/filler");
  const std::string tune = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --evaluations 6 --restarts 1 --lambda 5 "
                           "--planner aico --threads 1 --no-report --out " +
                           disk.dir() + "/tune";
  const auto first = nidplan::testing::runNidplan(tune);
  ASSERT_TRUE(first.code == 0 || first.code == 1) << first.err;
  const auto tuned = filesIn(disk.dir() + "/tune");
  disk.fill(0);
  const auto again = nidplan::testing::runNidplan(tune + " --seed 7 --force");
  EXPECT_EQ(again.code, 2) << again.err;
  EXPECT_NE(again.err.find("No space left on device"), std::string::npos) << again.err;
  EXPECT_TRUE(filesIn(disk.dir() + "/tune") == tuned);
  EXPECT_FALSE(hasTemporaries(disk.dir()));
}

// Room for the checkpoints (one page) but not for the outputs: none of the earlier outputs is
// replaced, and the run's checkpoint, whole, resumes once there is room.
TEST(FullDisk, OutputsThatDoNotFitLeaveTheEarlierOnesAndAResumableCheckpoint) {
  SmallDisk disk;
  if (!disk.mounted())
    GTEST_SKIP() << "cannot mount a tmpfs here (" << disk.why() << "): run as root";
  nidplan::testing::CommandResult r;
  const auto before = evaluateTwice(disk, 1, r);
  const std::string out = disk.dir() + "/eval";
  const auto after = filesIn(out);
  EXPECT_EQ(after.at("success_by_noise.csv"), before.at("success_by_noise.csv"));
  EXPECT_EQ(after.at("success_by_noise.svg"), before.at("success_by_noise.svg"));
  fs::remove(disk.dir() + "/filler");
  const auto resumed = nidplan::testing::runNidplan(evaluate("0:0.2:0.1", out) + " --resume");
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("0 of 3 noise levels to run in this call"), std::string::npos)
      << resumed.err;
  EXPECT_NE(filesIn(out).at("success_by_noise.csv"), before.at("success_by_noise.csv"));
}
