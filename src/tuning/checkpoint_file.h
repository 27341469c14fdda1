#pragma once
// The checkpoint of a long run (tune, evaluate): one JSON file, replaced atomically after every
// step, its folder made with the first one, so that a run killed at any moment leaves either
// the previous checkpoint or the new one, and a run stopped before its first step leaves none.

#include <nlohmann/json.hpp>
#include <string>

#include "nidplan/util/error.h"

namespace nidplan::tuning::detail {

class CheckpointFile {
 public:
  /// `command` names the writer in messages ("tune"); `none_left` says why a file may be
  /// missing ("a run stopped before its first checkpoint leaves none").
  CheckpointFile(std::string path, std::string command, std::string none_left);

  const std::string& path() const { return path_; }
  bool exists() const;

  /// The file's JSON object, which has an integer "version"; util::InputError at the file if it
  /// is missing, is not JSON, or is not a checkpoint at all.
  nlohmann::json read() const;

  /// Replaces the file by `checkpoint` atomically, making its folder first.
  void write(const nlohmann::json& checkpoint) const;

  /// An input error at the checkpoint file.
  util::InputError error(const std::string& message) const;

 private:
  std::string path_, command_, none_left_;
};

}  // namespace nidplan::tuning::detail
