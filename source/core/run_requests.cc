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
    }
  } // namespace

  void
  install_run_request_handlers ()
  {
    std::signal (SIGUSR1, on_checkpoint_signal);
    std::signal (SIGTERM, on_stop_signal);
    std::signal (SIGINT, on_stop_signal);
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
