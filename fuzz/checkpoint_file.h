#pragma once
// What the checkpoint targets share: the input as the JSON it may be (null when it is not), and
// the input written to this process's own file, since the checkpoint readers read a path.

#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "fuzz_input.h"

namespace nidplan::fuzz {

inline nlohmann::json jsonOrNull(const std::string& text) {
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

/// The input's own "key" (what its run is compared with, so that mutations get past the key
/// check), or "" when it has none.
inline std::string ownKey(const std::string& text) {
  const nlohmann::json cp = jsonOrNull(text);
  return cp.is_object() && cp.contains("key") && cp["key"].is_string()
             ? cp["key"].get<std::string>()
             : std::string();
}

/// `name` in a folder of this process (libFuzzer's -fork and -jobs run several), holding `text`.
inline std::string writeInputFile(const std::string& name, const std::string& text) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("nidplan-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string path = (folder / name).string();
  util::writeFileAtomically(path, text);
  return path;
}

}  // namespace nidplan::fuzz
