#ifndef demfe_core_held_back_stderr_h
#define demfe_core_held_back_stderr_h

#include <iostream>
#include <sstream>
#include <string>

namespace demfe::core
{
  /// Holds back what is written to std::cerr while it lives. deal.II's
  /// FunctionParser prints muParser's diagnostics there before it throws;
  /// the caller's exception then says the same, naming the parameter, and
  /// the run's stderr carries one message instead of two.
  class HeldBackStderr
  {
  public:
    HeldBackStderr ()
        : saved (std::cerr.rdbuf (held.rdbuf ()))
    {
    }

    HeldBackStderr (const HeldBackStderr &) = delete;
    HeldBackStderr &
    operator= (const HeldBackStderr &) = delete;

    ~HeldBackStderr ()
    {
      std::cerr.rdbuf (saved);
    }

  private:
    std::ostringstream held;
    std::streambuf    *saved;
  };
} // namespace demfe::core

#endif
