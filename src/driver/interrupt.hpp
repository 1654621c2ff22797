#pragma once
// SIGINT and SIGTERM during a run: the handler only records the signal; the time loop looks at
// it after each step, writes a checkpoint and ends with 130 or 143 (docs/architecture.md, "Exit
// codes").

#include <csignal>

namespace freshflow {

/// Installs the handlers for its lifetime and puts the previous ones back after. A first
/// signal is recorded and the default action restored, so that a second Ctrl-C stops a run
/// that is stuck inside a step at once.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// The signal received (SIGINT or SIGTERM), 0 when none.
  static int pending();

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

/// The exit code for a run stopped by `signal`: 130 for SIGINT, 143 for SIGTERM.
int interrupt_exit_code(int signal);

/// "SIGINT" or "SIGTERM".
const char* signal_name(int signal);

}  // namespace freshflow
