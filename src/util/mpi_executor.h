#pragma once
// The MPI side of trial_executor.h (compiled with NIDPLAN_MPI): rank 0's executor and the
// other ranks' trial server. Only one thread per process calls MPI at a time
// (MPI_THREAD_SERIALIZED): rank 0's messenger thread, and a worker's main thread.

#include <memory>

#include "nidplan/util/trial_executor.h"

namespace nidplan::util::detail {

struct MpiCluster {
  int rank = 0, size = 1;
};
/// MPI started on the first call, ended at exit.
const MpiCluster& mpiCluster();

std::unique_ptr<TrialExecutor> makeMpiExecutor(std::size_t threads, TrialFunction trial);
/// Runs rank 0's trials on `threads` threads (0: one per core) until rank 0 says stop.
void serveTrials(std::size_t threads, const TrialFunction& trial);

}  // namespace nidplan::util::detail
