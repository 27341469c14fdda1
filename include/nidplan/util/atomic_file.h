#pragma once
// Writing files so that a reader never sees half a file: write to a temporary name in the same
// folder, flush it to disk, then rename it over the target (rename is atomic on POSIX).

#include <string>

namespace nidplan::util {

/// Replaces `path` with `contents` atomically. On any failure the old file (if any) is left
/// as it was, the temporary file is removed, and IoError is thrown.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// The whole contents of a text file; IoError if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace nidplan::util
