#pragma once
// The exit codes of the nidplan program, fixed and documented in the README.

namespace nidplan::cli {

enum ExitCode : int {
  kSolved = 0,         // the job succeeded (plan: the goal was reached in every trial)
  kNotSolved = 1,      // it ran, but the goal was missed in at least one trial
  kInputError = 2,     // a malformed or inconsistent input file, or a bad option
  kInternalError = 3,  // a bug: please report it with the command line
};

}  // namespace nidplan::cli
