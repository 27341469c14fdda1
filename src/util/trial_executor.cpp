#include "nidplan/util/trial_executor.h"

#include <cstdlib>
#include <stdexcept>

#include "nidplan/util/error.h"
#include "nidplan/util/thread_pool.h"
#if NIDPLAN_HAVE_MPI
#include "mpi_executor.h"
#endif

namespace nidplan::util {

namespace {

// The threads of this process.
class LocalExecutor : public TrialExecutor {
 public:
  LocalExecutor(std::size_t threads, TrialFunction trial)
      : pool_(threads), trial_(std::move(trial)) {}
  std::size_t size() const override { return pool_.size(); }
  void parallelFor(std::size_t n, const std::function<void(std::size_t)>& f) override {
    pool_.parallelFor(n, f);
  }
  std::string run(const std::string& trial) override {
    if (!trial_)
      throw std::logic_error("a local loop's executor runs no trial");
    return trial_(trial);
  }

 private:
  ThreadPool pool_;
  TrialFunction trial_;
};

// Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE in every process it starts; a PMIx launcher
// (srun --mpi=pmix) sets PMIX_RANK.
bool launchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

}  // namespace

int clusterRank() {
#if NIDPLAN_HAVE_MPI
  return launchedByMpirun() ? detail::mpiCluster().rank : 0;
#else
  if (launchedByMpirun())
    throw InputError(
        "this nidplan is built without MPI (NIDPLAN_MPI off): run it without mpirun, or build it "
        "with libopenmpi-dev installed (docs/cluster.md)");
  return 0;
#endif
}

int clusterSize() {
#if NIDPLAN_HAVE_MPI
  return launchedByMpirun() ? detail::mpiCluster().size : 1;
#else
  (void)clusterRank();  // refuses mpirun
  return 1;
#endif
}

std::unique_ptr<TrialExecutor> makeLocalExecutor(std::size_t threads, TrialFunction trial) {
  return std::make_unique<LocalExecutor>(threads, std::move(trial));
}

std::unique_ptr<TrialExecutor> makeTrialExecutor(std::size_t threads, TrialFunction trial) {
  if (clusterSize() == 1)
    return std::make_unique<LocalExecutor>(threads, std::move(trial));
#if NIDPLAN_HAVE_MPI
  if (clusterRank() == 0)
    return detail::makeMpiExecutor(threads, std::move(trial));
  detail::serveTrials(threads, trial);
#endif
  return nullptr;
}

}  // namespace nidplan::util
