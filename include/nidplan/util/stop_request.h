#pragma once
// A stop asked for by SIGINT, SIGTERM or SIGUSR1 (what mpirun forwards without killing), for the
// runs that keep a checkpoint (tune, evaluate): the signal only sets a flag, and the run stops at
// its next checkpoint, so that what it leaves is the checkpoint just written, from which --resume
// continues. A second signal ends the program at once, as the signal's default action does.

#include <stdexcept>
#include <string>

namespace nidplan::util {

/// A run stopped at a checkpoint because a signal asked it to.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& message);
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Makes SIGINT, SIGTERM and SIGUSR1 ask for a stop (once: the handler then gives way to the
/// default).
void installStopHandlers();

/// The signal that asked for a stop, 0 if none has.
int stopSignal();

/// "SIGINT", "SIGTERM", "SIGUSR1" or "signal N".
std::string signalName(int signal);

/// Throws Interrupted, with `resume` (how to continue) after the signal's name, if a stop was
/// asked for; the caller has just written its checkpoint.
void stopIfAsked(const std::string& resume);

}  // namespace nidplan::util
