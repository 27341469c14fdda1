#include "nidplan/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "nidplan/util/error.h"

namespace nidplan::util {

namespace {
std::string reason() {
  return std::strerror(errno);
}
}  // namespace

namespace {

// Writes `contents` to a new temporary file beside `path`, flushed to disk, with the usual
// permissions of a new file; returns its name. IoError (and no temporary left) on failure.
std::string writeTemporary(const std::string& path, const std::string& contents) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw IoError("cannot write " + path + ": it is a folder");
  std::string temp = path + ".tmp.XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0)
    throw IoError("cannot create a temporary file beside " + path + ": " + reason());
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      const std::string why = reason();
      ::close(fd);
      ::unlink(temp.c_str());
      throw IoError("cannot write " + path + ": " + why);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = reason();
    ::unlink(temp.c_str());
    throw IoError("cannot write " + path + ": " + why);
  }
  // mkstemp makes the file 0600: give it the replaced file's permissions, or the usual ones
  // of a new file.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const bool replaces = ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
  ::chmod(temp.c_str(), replaces ? (st.st_mode & 07777) : (0666 & ~mask));
  return temp;
}

// A symbolic link is followed: the file it names is replaced and the link stays (renaming
// over the link itself would put a plain file in its place and leave its target old). A
// dangling link names the file to create, as a shell's `>` does.
std::string followLinks(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p = path;
  std::error_code ec;
  for (int hops = 0; fs::is_symlink(p, ec); ++hops) {
    if (hops == 40)  // as the kernel's own limit: a loop of links
      throw IoError("cannot write " + path + ": too many levels of symbolic links");
    const fs::path to = fs::read_symlink(p, ec);
    if (ec)
      throw IoError("cannot write " + path + ": " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p.string();
}

void renameOver(const std::string& temp, const std::string& path) {
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = reason();
    ::unlink(temp.c_str());
    throw IoError("cannot replace " + path + ": " + why);
  }
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& contents) {
  const std::string target = followLinks(path);
  renameOver(writeTemporary(target, contents), target);
}

void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temps;
  temps.reserve(files.size());
  bool renaming = false;
  std::size_t renamed = 0;
  try {
    std::vector<std::string> targets;
    for (const auto& [path, contents] : files) {
      targets.push_back(followLinks(path));
      temps.push_back(writeTemporary(targets.back(), contents));
    }
    renaming = true;
    for (; renamed < files.size(); ++renamed)
      renameOver(temps[renamed], targets[renamed]);
  } catch (...) {
    // No temporary is left behind: while writing, all so far; while renaming, those after the
    // one that failed (renameOver removed that one). Files renamed already stay replaced.
    for (std::size_t i = renaming ? renamed + 1 : 0; i < temps.size(); ++i)
      ::unlink(temps[i].c_str());
    throw;
  }
}

void checkNotAnInput(const std::string& path, const std::vector<std::string>& inputs) {
  std::error_code ec;
  for (const std::string& in : inputs)
    if (std::filesystem::equivalent(path, in, ec) && !ec)
      throw IoError("cannot write " + path + ": it is the input " + in +
                    " (give another output file)");
}

void checkWritable(const std::string& given, bool folders_made_first) {
  // where the write will go: a link's target (the temporary file is made beside it)
  const std::string path = followLinks(given);
  struct stat st {};
  if (!path.empty() && path.back() == '/')
    throw IoError("cannot write " + path + ": it names a folder");
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw IoError("cannot write " + path + ": it is a folder");
  // The folder that will hold the file (or, if the writer makes the missing ones first, the
  // nearest folder above that exists) must be a folder we may write in.
  std::string dir = path;
  while (true) {
    const std::size_t slash = dir.find_last_of('/');
    dir = slash == std::string::npos ? "." : slash == 0 ? "/" : dir.substr(0, slash);
    if (::stat(dir.c_str(), &st) == 0)
      break;
    if (errno != ENOENT && errno != ENOTDIR)  // ENOTDIR: a file above; found further up
      throw IoError("cannot write " + path + ": " + dir + ": " + reason());
    if (!folders_made_first)
      throw IoError("cannot write " + path + ": the folder " + dir + " does not exist");
    if (dir == "." || dir == "/")
      throw IoError("cannot write " + path + ": " + dir + ": " + reason());
  }
  if (!S_ISDIR(st.st_mode))
    throw IoError("cannot write " + path + ": " + dir + " is not a folder");
  if (::access(dir.c_str(), W_OK) != 0)
    throw IoError("cannot write " + path + ": " + dir + ": " + reason());
}

std::string readFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw IoError("cannot read " + path + ": it is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw IoError("cannot read " + path + ": " + reason());
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad())
    throw IoError("cannot read " + path);
  return ss.str();
}

}  // namespace nidplan::util
