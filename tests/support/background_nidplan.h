#pragma once
// Runs the nidplan program in the background (NIDPLAN_BINARY), as a user who interrupts it:
// the tests wait for a line on its stderr or for a file, then kill it with SIGKILL, which no
// program can catch, to see what an interrupted run leaves.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>

namespace nidplan::testing {

class BackgroundNidplan {
 public:
  /// `launcher`: what the command line starts with before the program (e.g. "mpirun -np 3 ").
  explicit BackgroundNidplan(const std::string& args, const std::string& launcher = "") {
    int fds[2];
    if (::pipe(fds) != 0)
      return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDERR_FILENO);
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, STDOUT_FILENO);
      ::close(fds[0]);
      const std::string cmd = "exec " + launcher + NIDPLAN_BINARY + " " + args;
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    err_fd_ = fds[0];
  }
  ~BackgroundNidplan() {
    kill();
    if (err_fd_ >= 0)
      ::close(err_fd_);
  }
  BackgroundNidplan(const BackgroundNidplan&) = delete;
  BackgroundNidplan& operator=(const BackgroundNidplan&) = delete;

  /// Reads stderr until it holds `text` (true) or ends (false).
  bool waitForText(const std::string& text) {
    while (err_.find(text) == std::string::npos)
      if (!readSome(true))
        return false;
    return true;
  }

  /// Waits until `file` exists (true) or the program has exited (false, unless the file
  /// appeared as it did). Reads stderr meanwhile, so that the program never blocks on it.
  bool waitForFile(const std::string& file) {
    const int flags = ::fcntl(err_fd_, F_GETFL);
    ::fcntl(err_fd_, F_SETFL, flags | O_NONBLOCK);
    bool found = false;
    for (;;) {
      if (std::filesystem::exists(file)) {
        found = true;
        break;
      }
      int status = 0;
      if (pid_ <= 0 || ::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        found = std::filesystem::exists(file);
        break;
      }
      readSome(false);
      ::usleep(1000);
    }
    ::fcntl(err_fd_, F_SETFL, flags);  // waitForText() and stop() read until there is more
    return found;
  }

  /// Waits for the program to end (reading stderr meanwhile): its exit code, or 128 + the
  /// signal that ended it; if it has ended before, the code it ended with (-1 if killed by
  /// kill() or never started).
  int waitForExit() {
    if (pid_ <= 0) {
      readWaiting();  // what it wrote before ended() reaped it; nothing waits on a child
      return code_;
    }
    ::fcntl(err_fd_, F_SETFL, ::fcntl(err_fd_, F_GETFL) & ~O_NONBLOCK);
    while (readSome(true)) {
    }
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return code_ = codeOf(status);
  }

  /// The process id (of the launcher, with one); -1 once it has ended.
  pid_t pid() const { return pid_; }

  /// SIGKILL; true if it was still running then.
  bool kill() {
    if (pid_ <= 0)
      return false;
    const bool running = ::kill(pid_, SIGKILL) == 0;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return running && WIFSIGNALED(status);
  }

  /// Sends `signal` (SIGTERM, SIGINT) and waits until the program ends, reading its stderr:
  /// its exit code, or -1 if it did not exit by itself (the signal ended it, or it had ended).
  int stop(int signal) {
    if (pid_ <= 0 || ::kill(pid_, signal) != 0)
      return -1;
    while (readSome(true)) {
    }
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  /// Whether it has ended by itself (it is reaped then, kill() returns false and
  /// waitForExit() its code).
  bool ended() {
    int status = 0;
    if (pid_ > 0 && ::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      code_ = codeOf(status);
    }
    return pid_ <= 0;
  }

  /// ended(), reading what stderr holds meanwhile (so that a program that writes much is never
  /// blocked on it while a test polls).
  bool endedReading() {
    readWaiting();
    return ended();
  }

  /// What it wrote to stderr so far.
  const std::string& err() const { return err_; }

 private:
  bool readSome(bool blocking) {
    char buf[4096];
    for (;;) {
      const ssize_t got = ::read(err_fd_, buf, sizeof buf);
      if (got > 0) {
        err_.append(buf, static_cast<std::size_t>(got));
        return true;
      }
      if (got < 0 && errno == EINTR)
        continue;
      return got < 0 && !blocking && errno == EAGAIN;
    }
  }

  // Reads what stderr holds now, without waiting for more.
  void readWaiting() {
    if (err_fd_ < 0)
      return;
    const int flags = ::fcntl(err_fd_, F_GETFL);
    ::fcntl(err_fd_, F_SETFL, flags | O_NONBLOCK);
    // readSome(false) is true on EAGAIN as on data: the size tells them apart.
    for (std::size_t before = err_.size() + 1; err_.size() != before;) {
      before = err_.size();
      readSome(false);
    }
    ::fcntl(err_fd_, F_SETFL, flags);
  }

  // Exit code, or 128 + the signal that ended the program.
  static int codeOf(int status) {
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  pid_t pid_ = -1;
  int code_ = -1;
  int err_fd_ = -1;
  std::string err_;
};

}  // namespace nidplan::testing
