#include "checkpoint_file.h"

#include <filesystem>

#include "nidplan/util/atomic_file.h"

namespace nidplan::tuning::detail {

CheckpointFile::CheckpointFile(std::string path, std::string command, std::string none_left)
    : path_(std::move(path)), command_(std::move(command)), none_left_(std::move(none_left)) {}

bool CheckpointFile::exists() const {
  return std::filesystem::exists(path_);
}

util::InputError CheckpointFile::error(const std::string& message) const {
  return util::InputError(util::SourceLocation{path_, 0, 0}, message);
}

nlohmann::json CheckpointFile::read() const {
  if (!exists())
    throw error("no checkpoint to resume (" + none_left_ + ": start it again without --resume)");
  nlohmann::json cp;
  try {
    cp = nlohmann::json::parse(util::readFile(path_));
  } catch (const nlohmann::json::exception& e) {
    throw error(std::string("not a checkpoint: ") + e.what());
  }
  if (!cp.is_object() || !cp.contains("version") || !cp["version"].is_number_integer())
    throw error("not a checkpoint of nidplan " + command_);
  return cp;
}

void CheckpointFile::write(const nlohmann::json& checkpoint) const {
  // the folder only now: a run stopped before its first checkpoint leaves no empty one
  const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
  if (!folder.empty())
    std::filesystem::create_directories(folder);
  util::writeFileAtomically(path_, checkpoint.dump());
}

}  // namespace nidplan::tuning::detail
