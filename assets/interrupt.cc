#include "assets/interrupt.h"

#include <csignal>

#include <atomic>
#include <mutex>

namespace finwing::assets {
namespace {

std::atomic<int> g_signal{0};
std::mutex g_mutex;  // guards the scope count and the saved actions
int g_scopes = 0;
struct sigaction g_old_int {};
struct sigaction g_old_term {};

extern "C" void OnInterrupt(int signal) { g_signal.store(signal); }

// Saves the signal's action (flags included, so that restoring gives the
// previous owner, e.g. Python, exactly its own) and installs OnInterrupt,
// also over SIG_IGN: a shell starts background jobs with SIGINT ignored, and
// `kill -INT` to one must still stop it cleanly.
void Install(int signal, struct sigaction* old) {
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // blocking I/O goes on; the job polls
  sigaction(signal, &action, old);
}

}  // namespace

InterruptScope::InterruptScope() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_scopes++ > 0) return;
  g_signal.store(0);
  Install(SIGINT, &g_old_int);
  Install(SIGTERM, &g_old_term);
}

InterruptScope::~InterruptScope() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_scopes > 0) return;
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

int InterruptSignal() { return g_signal.load(std::memory_order_relaxed); }

std::string SignalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace finwing::assets
