#include "nidplan/util/stop_request.h"

#include <unistd.h>

#include <csignal>

namespace nidplan::util {

namespace {

// Written by the handler only: a lock-free atomic type, as a signal handler may touch.
volatile std::sig_atomic_t asked = 0;

extern "C" void askToStop(int signal) {
  asked = signal;
  // either signal again ends the program at once (signal() is async-signal-safe in POSIX)
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::signal(SIGUSR1, SIG_DFL);
  // write() is async-signal-safe, stdio is not
  static const char kSaid[] =
      "nidplan: stopping at the next checkpoint (another SIGINT, SIGTERM or SIGUSR1 stops at "
      "once)\n";
  const ssize_t written = ::write(STDERR_FILENO, kSaid, sizeof kSaid - 1);
  (void)written;
}

}  // namespace

Interrupted::Interrupted(int signal, const std::string& message)
    : std::runtime_error(message), signal_(signal) {}

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = askToStop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a read or write under way goes on
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // mpirun forwards SIGUSR1 to every rank and goes on, where it kills the ranks a second after
  // forwarding SIGTERM (docs/cluster.md): the one signal that reaches rank 0 under mpirun and
  // leaves it the time to reach its checkpoint
  sigaction(SIGUSR1, &action, nullptr);
}

int stopSignal() {
  return asked;
}

std::string signalName(int signal) {
  if (signal == SIGINT)
    return "SIGINT";
  if (signal == SIGTERM)
    return "SIGTERM";
  if (signal == SIGUSR1)
    return "SIGUSR1";
  return "signal " + std::to_string(signal);
}

void stopIfAsked(const std::string& resume) {
  if (const int s = stopSignal())
    throw Interrupted(s, "stopped by " + signalName(s) + ": " + resume);
}

}  // namespace nidplan::util
