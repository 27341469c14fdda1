#pragma once
// The comparison programs that time the nidplan program itself: a shell command's wall time
// and exit code, and the files it wrote.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>

#include "nidplan/util/atomic_file.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::bench {

/// A shell command's wall seconds and exit code (-1 if it did not exit).
inline std::pair<double, int> timed(const std::string& command) {
  util::Stopwatch clock;
  const int status = std::system(command.c_str());
  return {clock.seconds(), WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

/// "" for a file that is not there (a run that failed before writing it).
inline std::string readOrEmpty(const std::string& path) {
  return std::filesystem::exists(path) ? util::readFile(path) : std::string();
}

}  // namespace nidplan::bench
