#pragma once
// The last line of evaluate and export-rules: how many of their physics trials blew up.

#include <cstddef>

namespace nidplan::cli {

/// "2 of 60 runs physics unstable (...)"; nothing for motion-only runs, which have no physics.
void printUnstableRuns(std::size_t unstable, std::size_t runs, bool physics);

}  // namespace nidplan::cli
