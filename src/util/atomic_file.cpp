#include "nidplan/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "nidplan/util/error.h"

namespace nidplan::util {

namespace {
std::string reason() {
  return std::strerror(errno);
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& contents) {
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
  // mkstemp makes the file 0600; give it the usual permissions of a new file.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(temp.c_str(), 0666 & ~mask);
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = reason();
    ::unlink(temp.c_str());
    throw IoError("cannot replace " + path + ": " + why);
  }
}

std::string readFile(const std::string& path) {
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
