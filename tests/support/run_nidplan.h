#pragma once
// Runs the nidplan program as a user would (NIDPLAN_BINARY, set by the test's CMake), capturing
// stdout, stderr and the exit code. Shared by the command-line tests.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace nidplan::testing {

struct CommandResult {
  int code = -1;  // the exit code; -1 if the program did not exit normally
  std::string out, err;
};

/// Runs a shell command, capturing stdout, stderr and the exit code.
inline CommandResult runCommand(const std::string& command) {
  // one file per process and call: CTest runs tests in parallel
  static int calls = 0;
  const std::string err_file = ::testing::TempDir() + "nidplan-stderr-" +
                               std::to_string(::getpid()) + "-" + std::to_string(++calls) + ".txt";
  const std::string cmd = command + " 2>" + err_file;
  CommandResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr)
    return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0)
    r.out.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_file);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  std::remove(err_file.c_str());
  return r;
}

inline CommandResult runNidplan(const std::string& args) {
  return runCommand(std::string(NIDPLAN_BINARY) + " " + args);
}

/// The whole text of a file ("" if it cannot be read).
inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace nidplan::testing
