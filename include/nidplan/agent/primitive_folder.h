#pragma once
// The primitives of a folder, for the subcommands that take `--primitives DIR` (export-rules,
// run), with `--tuned ACTION=PRECISIONS_FILE` applied.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/relational/symbol.h"

namespace nidplan::agent {

/// --tuned ACTION=PRECISIONS_FILE, each; util::InputError for one without '='.
std::map<std::string, std::string> parseTunedOptions(const std::vector<std::string>& tuned);

struct FolderPrimitive {
  std::size_t file_index;  // among the folder's primitive files, sorted (seeds derive from it)
  motion::MotionPrimitive primitive;
};

/// The primitive files of `folder` (YAML files that name an action or tasks; precisions files
/// beside them are not), sorted, read; those whose action `symbols` lacks are left out (another
/// domain's), the others get their tuned precisions. util::InputError if `folder` is not a
/// folder, for a broken primitive, and for a tuned action that no primitive there executes.
std::vector<FolderPrimitive> loadPrimitiveFolder(const std::string& folder,
                                                 const std::map<std::string, std::string>& tuned,
                                                 const relational::SymbolTable& symbols);

/// The files the primitives and their tuned precisions were read from: what an output of the
/// command must not replace (util::checkNotAnInput).
std::vector<std::string> primitiveInputFiles(const std::vector<FolderPrimitive>& primitives,
                                             const std::map<std::string, std::string>& tuned);

}  // namespace nidplan::agent
