// A run checkpoint, as `run --resume` reads it before any trial (agent::resumedLoopTrials), and
// the same text as one trial's result, as a thread or an MPI rank hands it back
// (agent::readCheckpointedTrial). The domain is robot_table's, which the seeds' run used; the
// run it is compared with takes the input's own key when it has one (so that mutations reach
// the trials) and the seed 1 (`run`'s default, the seeds').
#include "checkpoint_file.h"
#include "nidplan/agent/loop_checkpoint.h"
#include "nidplan/relational/io/domain_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const nidplan::relational::Domain domain =
      nidplan::relational::io::loadDomain(nidplan::relational::io::DomainFiles::inFolder(
          std::string(NIDPLAN_SOURCE_DIR) + "/domains/robot_table"));
  const std::string text = nidplan::fuzz::text(data, size);
  nidplan::fuzz::expectOnlyInputErrors([&] {
    const std::string key = nidplan::fuzz::ownKey(text);
    nidplan::agent::LoopSettings settings;
    settings.seed = 1;
    const std::string file = nidplan::fuzz::writeInputFile("checkpoint-run.json", text);
    nidplan::agent::resumedLoopTrials(file, key, domain, settings, 8);
  });
  nidplan::fuzz::expectOnlyInputErrors(
      [&] { nidplan::agent::readCheckpointedTrial(text, domain, "a trial's result"); });
  return 0;
}
