#ifndef demfe_core_error_handling_h
#define demfe_core_error_handling_h

#include <functional>
#include <string>

namespace demfe::core
{
  /**
   * @brief Run @p body; turn any exception into one clear message on stderr
   * ("demfe-<application>: error: ...") and a non-zero return value.
   * deal.II's stack traces are suppressed: input errors are the user's, and
   * the message names the parameter, its value and the allowed range.
   */
  int
  run_guarded (const std::string            &application,
               const std::function<void ()> &body);

  /// The text of the current exception without deal.II's location block.
  std::string
  message_of (const std::exception &exc);
} // namespace demfe::core

#endif
