#ifndef demfe_core_run_requests_h
#define demfe_core_run_requests_h

#include <string>

namespace demfe::core
{
  /**
   * @brief Requests from outside a running simulation, by POSIX signal:
   * SIGUSR1 asks for a checkpoint after the current step, SIGTERM and SIGINT
   * for a checkpoint and a clean stop after it (a batch system's notice
   * before its time limit, Ctrl-C). The handlers only set flags; the time
   * loop polls them between steps, so a request never interrupts a step.
   * A second SIGTERM or SIGINT after the first is not caught: it ends the
   * run at once. Without install_run_request_handlers() the flags stay
   * clear.
   */
  void
  install_run_request_handlers ();

  /// Whether a checkpoint was asked for since the last call (clears it).
  bool
  take_checkpoint_request ();

  /// The signal that asked to stop since the last call (clears it), or 0.
  int
  take_stop_request ();

  /// "SIGTERM", "SIGINT" or "signal N".
  std::string
  signal_name (int signal);
} // namespace demfe::core

#endif
