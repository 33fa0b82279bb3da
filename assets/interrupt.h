// SIGINT and SIGTERM during a long job (a run, a comparison, a sweep, a
// video): while an InterruptScope lives, the signals only set a flag that the
// job polls after each step, point or frame, so that it stops cleanly and
// keeps what is complete. Every finwing job stops through this.
#pragma once

#include <stdexcept>
#include <string>

namespace finwing::assets {

// Installs the handlers; the outermost scope (of any thread) clears the flag
// and the last one to end puts the previous handlers back.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

// The signal (SIGINT or SIGTERM) received since the outermost scope began;
// 0 for none.
int InterruptSignal();
inline bool InterruptRequested() { return InterruptSignal() != 0; }

// A job stopped by a signal; the message says what was kept. The command
// line exits with 128 + signal(); Python raises the signal again for its own
// handler (KeyboardInterrupt for SIGINT).
class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string& message, int signal)
      : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// "SIGINT" or "SIGTERM".
std::string SignalName(int signal);

}  // namespace finwing::assets
