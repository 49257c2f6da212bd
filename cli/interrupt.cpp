#include "cli/interrupt.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace lgsim::cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;
bool g_installed = false;

extern "C" void recordStopRequest(int signal) {
  g_signal = signal;
  // Only async-signal-safe calls here: write(2), not iostreams.
  static const char message[] =
      "\nlgsim: stop requested: finishing the current step and saving a checkpoint (send it again to abort)\n";
  (void)!::write(STDERR_FILENO, message, sizeof message - 1);
}

}  // namespace

void installStopRequestHandlers() {
  if (g_installed) return;
  g_installed = true;
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = recordStopRequest;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the handler runs once, so a second signal ends the process as usual (a user's way out of a
  // step that takes too long). SA_RESTART: a read or write interrupted by the signal goes on.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

int stopRequested() { return g_signal; }

int exitCodeForSignal(int signal) { return 128 + signal; }

const char* signalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "a signal";
}

}  // namespace lgsim::cli
