#pragma once
// A fresh folder name under the test's temporary directory, one per process (tests of several
// executables run at once), removed if an earlier run left it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace nidplan::testing {

inline std::string freshTempFolder(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name + "-" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace nidplan::testing
