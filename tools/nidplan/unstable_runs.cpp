#include "unstable_runs.h"

#include <cstdio>

namespace nidplan::cli {

void printUnstableRuns(std::size_t unstable, std::size_t runs, bool physics) {
  if (!physics)
    return;
  std::printf("%zu of %zu runs physics unstable%s\n", unstable, runs,
              unstable ? " (an object blew up in the simulation; counted as failures)" : "");
}

}  // namespace nidplan::cli
