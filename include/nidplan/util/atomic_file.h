#pragma once
// Writing files so that a reader never sees half a file: write to a temporary name in the same
// folder, flush it to disk, then rename it over the target (rename is atomic on POSIX).

#include <string>
#include <utility>
#include <vector>

namespace nidplan::util {

/// Replaces `path` with `contents` atomically. On any failure the old file (if any) is left
/// as it was, the temporary file is removed, and IoError is thrown.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Writes several files (path, contents) so that a failure leaves none of them changed: all
/// are written to temporaries first, and only then renamed over their targets. (A rename that
/// fails after others succeeded, which needs the folder to change meanwhile, is not undone.)
void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

/// Throws IoError now if `path` could not be written later: it is a folder, or the nearest
/// existing folder above it is not a folder or not writable. For commands that would
/// otherwise find out only after their work.
void checkWritable(const std::string& path);

/// The whole contents of a text file; IoError if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace nidplan::util
