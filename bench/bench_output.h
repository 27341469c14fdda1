#pragma once
// Where the comparison programs put their results: each writes its tables and plots into one
// folder (bench/results unless --out names another), made if it is missing, all files or none.

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "nidplan/util/atomic_file.h"

namespace nidplan::bench {

/// Writes `files` (name inside `folder`, contents) into `folder`, creating it first. On any
/// failure prints "<program>: <reason>" on stderr, changes none of the files and returns false.
inline bool writeResults(const char* program, const std::string& folder,
                         const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    std::fprintf(stderr, "%s: cannot create %s: %s\n", program, folder.c_str(),
                 ec.message().c_str());
    return false;
  }
  std::vector<std::pair<std::string, std::string>> paths;
  for (const auto& [name, contents] : files)
    paths.emplace_back(folder + "/" + name, contents);
  try {
    util::writeFilesAtomically(paths);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return false;
  }
  return true;
}

}  // namespace nidplan::bench
