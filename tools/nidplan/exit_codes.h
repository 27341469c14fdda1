#pragma once
// The exit codes of the nidplan program, fixed and documented (docs/cli.md is made from
// kExitCodeDocs below, so a code added here without its line there fails to compile).

namespace nidplan::cli {

enum ExitCode : int {
  kSolved = 0,         // the job succeeded (plan: the goal was reached in every trial)
  kNotSolved = 1,      // it ran, but the goal was missed in at least one trial
  kInputError = 2,     // a malformed or inconsistent input file, or a bad option
  kInternalError = 3,  // a bug: please report it with the command line
  kInterrupted = 4,    // stopped by SIGINT, SIGTERM or SIGUSR1 at a checkpoint, to be resumed
};

struct ExitCodeDoc {
  ExitCode code;
  const char* meaning;
};

inline constexpr ExitCodeDoc kExitCodeDocs[] = {
    {kSolved,
     "solved: the goal was reached in every trial or round (`motion`: the primitive succeeded; "
     "`run`: the goal holds in the observed end state; `tune`: the best candidate succeeds on "
     "every scenario; other commands: the job was done)"},
    {kNotSolved,
     "not solved: it ran, but the goal was missed in at least one trial or round (the output "
     "says why)"},
    {kInputError,
     "input error: a malformed or inconsistent file (message `FILE:LINE:COL: ...` on stderr), "
     "a missing file, a bad option, a server that cannot be reached or breaks the protocol; "
     "nothing was written"},
    {kInternalError, "internal error: a bug; please report it with the command line"},
    {kInterrupted,
     "interrupted: `tune`, `evaluate`, `export-rules` or `run --checkpoint` stopped by SIGINT, "
     "SIGTERM or SIGUSR1 (under mpirun: SIGUSR1 to mpirun, or SIGTERM to rank 0) at its next "
     "checkpoint, which stderr names (the same command with `--resume` continues it; a second "
     "signal ends "
     "the program at once); nothing else was written"},
};
static_assert(sizeof kExitCodeDocs / sizeof kExitCodeDocs[0] == kInterrupted + 1,
              "every exit code has its line in kExitCodeDocs");

}  // namespace nidplan::cli
