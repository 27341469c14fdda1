#include "nidplan/agent/primitive_folder.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

#include "nidplan/motion/motion_report.h"
#include "nidplan/util/error.h"

namespace nidplan::agent {

namespace {

namespace fs = std::filesystem;

// A primitive file names its action and its tasks; precisions files beside the primitives do
// not. A file with tasks but no action is a broken primitive, and its reader says so.
bool isPrimitiveFile(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && (root["action"] || root["tasks"]);
  } catch (const YAML::Exception&) {
    return true;  // let the primitive reader report where the file is broken
  }
}

}  // namespace

std::map<std::string, std::string> parseTunedOptions(const std::vector<std::string>& tuned) {
  std::map<std::string, std::string> out;
  for (const std::string& t : tuned) {
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0)
      throw util::InputError("--tuned takes ACTION=PRECISIONS_FILE, got '" + t + "'");
    out[t.substr(0, eq)] = t.substr(eq + 1);
  }
  return out;
}

std::vector<FolderPrimitive> loadPrimitiveFolder(const std::string& folder,
                                                 const std::map<std::string, std::string>& tuned,
                                                 const relational::SymbolTable& symbols) {
  if (!fs::is_directory(folder))
    throw util::InputError("--primitives " + folder + ": not a folder");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(folder))
    // only files: a folder (or a pipe) named *.yaml holds no primitive
    if (e.path().extension() == ".yaml" && e.is_regular_file() &&
        isPrimitiveFile(e.path().string()))
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<FolderPrimitive> all;
  for (std::size_t i = 0; i < files.size(); ++i)
    all.push_back({i, motion::MotionPrimitive::fromFile(files[i])});
  for (const auto& [action, file] : tuned) {
    const std::string& wanted = action;  // C++17 lambdas cannot capture a structured binding
    const bool found = std::any_of(all.begin(), all.end(), [&](const FolderPrimitive& p) {
      return p.primitive.action() == wanted;
    });
    if (!found)
      throw util::InputError("--tuned " + action + "=" + file + ": no primitive in " + folder +
                             " executes the action '" + action + "'");
  }
  std::vector<FolderPrimitive> out;
  for (FolderPrimitive& p : all) {
    if (!symbols.find(p.primitive.action()))
      continue;  // a primitive of another domain
    if (tuned.count(p.primitive.action()))
      motion::applyPrecisionsFile(p.primitive, tuned.at(p.primitive.action()));
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<std::string> primitiveInputFiles(const std::vector<FolderPrimitive>& primitives,
                                             const std::map<std::string, std::string>& tuned) {
  std::vector<std::string> files;
  for (const FolderPrimitive& fp : primitives)
    files.push_back(fp.primitive.file());
  for (const auto& [action, file] : tuned)
    files.push_back(file);
  return files;
}

}  // namespace nidplan::agent
