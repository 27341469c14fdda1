#pragma once
// Where a command's trials run: the threads of this process, or, launched by mpirun, the
// threads of every rank (docs/cluster.md). A trial is bytes in, bytes out (bytes.h), made by
// the same TrialFunction on every rank from the same command line, so a trial gives the same
// result wherever it runs, and a run the same result on any number of ranks and threads.
//
// Rank 0 runs the search and writes every file; its executor hands each trial to a thread of
// its own or to a worker rank that has room (a thread free, or its one trial in reserve; each
// worker's result is its request for the next trial: dynamic scheduling). The other ranks only
// serve trials, in makeTrialExecutor, until rank 0's executor is destroyed.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace nidplan::util {

using TrialFunction = std::function<std::string(const std::string& trial)>;

class TrialExecutor {
 public:
  virtual ~TrialExecutor() = default;
  /// How many trials run at once: this process's threads and those of the worker ranks.
  virtual std::size_t size() const = 0;
  /// Runs f(i) for every i in [0, n) on up to size() threads and waits for all (the first
  /// exception is rethrown); f calls run() for its trials.
  virtual void parallelFor(std::size_t n, const std::function<void(std::size_t)>& f) = 0;
  /// One trial, here or on a worker rank; from any thread of parallelFor. A trial that threw
  /// on a worker throws std::runtime_error with its message.
  virtual std::string run(const std::string& trial) = 0;
};

/// Outside mpirun (and on rank 0 of one without other ranks): a thread pool of `threads`
/// (0: one per core) running `trial` here. On rank 0 of mpirun: `threads` here and the worker
/// ranks'. On any other rank: serves rank 0's trials with `threads` threads until rank 0 is
/// done, then returns null, and the caller returns at once without output.
std::unique_ptr<TrialExecutor> makeTrialExecutor(std::size_t threads, TrialFunction trial);

/// A thread pool of `threads` (0: one per core) running `trial` here, whatever the launcher:
/// for work that stays in this process (without a trial function, run() refuses).
std::unique_ptr<TrialExecutor> makeLocalExecutor(std::size_t threads, TrialFunction trial = {});

/// Launched by mpirun (Open MPI's environment), MPI is started on the first call of any of
/// these (and ended at exit); without mpirun nothing is started. util::InputError under mpirun
/// in a build without MPI (NIDPLAN_MPI off).
int clusterRank();  // 0 without mpirun
int clusterSize();  // 1 without mpirun
inline bool isClusterWorker() {
  return clusterRank() != 0;
}

}  // namespace nidplan::util
