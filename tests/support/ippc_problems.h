#pragma once
// Where the IPPC competition problems are. They are not nidplan's to ship, so they are looked
// for outside the repository: the environment variable NIDPLAN_IPPC_DIR (a relative path is
// taken from the repository root), else the folder CMake was configured with
// (NIDPLAN_IPPC_DEFAULT_DIR, the cache variable NIDPLAN_IPPC_DIR). The shell's counterpart is
// tools/ippc.sh. Without gtest, so that bench/ can use it too.

#include <cstdlib>
#include <filesystem>
#include <string>

namespace nidplan::testing {

/// The folder that holds ippc2006/ and ippc2008/.
inline std::string ippcDir() {
  const char* env = std::getenv("NIDPLAN_IPPC_DIR");
  std::filesystem::path dir = env != nullptr && *env != '\0' ? env : NIDPLAN_IPPC_DEFAULT_DIR;
  if (dir.is_relative())
    dir = std::filesystem::path(NIDPLAN_SOURCE_DIR) / dir;
  return dir.lexically_normal().string();
}

/// A file under ippcDir(), e.g. "ippc2008/triangle-tireworld/p01.pddl".
inline std::string ippcFile(const std::string& relative) {
  return (std::filesystem::path(ippcDir()) / relative).string();
}

inline bool ippcAvailable() {
  return std::filesystem::is_regular_file(ippcFile("ippc2008/triangle-tireworld/p01.pddl"));
}

/// What to fetch and where to put it, for a test that skips or a program that stops.
inline std::string ippcMissingMessage() {
  return "the IPPC problems are not in " + ippcDir() +
         ": fetch the IPPC 2004/2006/2008 competition PPDDL files (the ippc-2008 repository or "
         "the mdpsim distribution; the public repository luisenp/mdp-lib has them in "
         "data/ppddl) and point NIDPLAN_IPPC_DIR at the folder that holds ippc2006/tireworld "
         "and ippc2008/{triangle-tireworld,blocksworld,ex-blocksworld}";
}

}  // namespace nidplan::testing

/// Skips the current test, with what to fetch, when the IPPC problems are not there.
#define NIDPLAN_SKIP_WITHOUT_IPPC()                             \
  do {                                                          \
    if (!::nidplan::testing::ippcAvailable())                   \
      GTEST_SKIP() << ::nidplan::testing::ippcMissingMessage(); \
  } while (false)
