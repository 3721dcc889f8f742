#include <demfe/core/run_requests.h>

#include <csignal>

namespace demfe::core
{
  namespace
  {
    // Written by the handlers, read by the time loop: sig_atomic_t is what
    // a handler may write.
    volatile std::sig_atomic_t checkpoint_flag = 0;
    volatile std::sig_atomic_t stop_flag       = 0;

    void
    on_checkpoint_signal (int)
    {
      checkpoint_flag = 1;
    }

    void
    on_stop_signal (const int signal)
    {
      stop_flag = signal;
      // While the run finishes its step and checkpoint, a second stop
      // signal takes the default action and ends it at once (signal() is
      // async-signal-safe); the checkpoint is written atomically, so the
      // previous one stays usable.
      std::signal (SIGTERM, SIG_DFL);
      std::signal (SIGINT, SIG_DFL);
    }
  } // namespace

  void
  install_run_request_handlers ()
  {
    std::signal (SIGUSR1, on_checkpoint_signal);
    // The other stop signal is blocked while the handler runs, so that
    // two arriving together are one request and one default action.
    struct sigaction stop = {};
    stop.sa_handler       = on_stop_signal;
    sigemptyset (&stop.sa_mask);
    sigaddset (&stop.sa_mask, SIGTERM);
    sigaddset (&stop.sa_mask, SIGINT);
    sigaction (SIGTERM, &stop, nullptr);
    sigaction (SIGINT, &stop, nullptr);
  }

  bool
  take_checkpoint_request ()
  {
    if (checkpoint_flag == 0)
      return false;
    checkpoint_flag = 0;
    return true;
  }

  int
  take_stop_request ()
  {
    const int signal = stop_flag;
    stop_flag        = 0;
    return signal;
  }

  std::string
  signal_name (const int signal)
  {
    switch (signal)
    {
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    default:
      return "signal " + std::to_string (signal);
    }
  }
} // namespace demfe::core
