#pragma once
// Writing files so that a reader never sees half a file: write to a temporary name in the same
// folder, flush it to disk, then rename it over the target (rename is atomic on POSIX).

#include <string>
#include <utility>
#include <vector>

namespace nidplan::util {

/// Replaces `path` with `contents` atomically, keeping the old file's permissions. A symbolic
/// link is followed: its target is replaced and the link kept. On any failure the old file
/// (if any) is left as it was, the temporary file is removed, and IoError is thrown.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Writes several files (path, contents): all are written to temporaries first and only then
/// renamed over their targets, so a failure to write any (a full disk, a folder in the way)
/// changes none of them. A rename that fails after others succeeded (the folder changed
/// meanwhile) leaves those replaced; no temporary file is left behind either way.
void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

/// Throws IoError now if `path` could not be written later: it is a folder, or its folder
/// does not exist or is not writable. With `folders_made_first` (the writer creates missing
/// folders), the nearest existing folder above it must be writable instead. For commands that
/// would otherwise find out only after their work.
void checkWritable(const std::string& path, bool folders_made_first = false);

/// Throws IoError if `path` is one of `inputs` (the same file by any name or link): an output
/// that would replace what the command reads.
void checkNotAnInput(const std::string& path, const std::vector<std::string>& inputs);

/// The whole contents of a text file; IoError if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace nidplan::util
