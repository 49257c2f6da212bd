// Stopping a long command cleanly on SIGINT or SIGTERM (issue 13 item 6, README "Reliability"): the handlers only
// record the signal; `lgsim tune` and `lgsim sweep` look at it after each iteration or batch, write their checkpoint
// and end with exitCodeForSignal. A second signal of the same kind ends the process at once (the default action).
#pragma once

namespace lgsim::cli {

/// Installs the SIGINT and SIGTERM handlers (once per process; later calls do nothing).
void installStopRequestHandlers();

/// The signal received since installStopRequestHandlers, or 0.
[[nodiscard]] int stopRequested();

/// The shell's convention for a process ended by a signal: 128 + the signal (130 for SIGINT, 143 for SIGTERM).
[[nodiscard]] int exitCodeForSignal(int signal);

/// "SIGINT", "SIGTERM" or "signal N".
[[nodiscard]] const char* signalName(int signal);

}  // namespace lgsim::cli
