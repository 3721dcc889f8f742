#include <deal.II/base/exceptions.h>

#include <demfe/core/error_handling.h>

#include <iostream>
#include <sstream>

namespace demfe::core
{
  std::string
  message_of (const std::exception &exc)
  {
    std::string text;
    if (const auto *dealii_exc =
          dynamic_cast<const dealii::ExceptionBase *> (&exc))
    {
      std::ostringstream s;
      dealii_exc->print_info (s);
      text = s.str ();
    }
    else
      text = exc.what ();
    // One line of text: collapse the indentation deal.II adds.
    std::string clean;
    bool        space = false;
    for (const char c : text)
    {
      if (c == '\n' || c == ' ' || c == '\t')
        space = !clean.empty ();
      else
      {
        if (space)
          clean += ' ';
        clean += c;
        space = false;
      }
    }
    return clean;
  }

  int
  run_guarded (const std::string            &application,
               const std::function<void ()> &body)
  {
    dealii::deal_II_exceptions::suppress_stacktrace_in_exceptions ();
    try
    {
      body ();
    }
    catch (const std::exception &exc)
    {
      std::cerr << application << ": error: " << message_of (exc) << std::endl;
      return 1;
    }
    catch (...)
    {
      std::cerr << application << ": error: unknown exception" << std::endl;
      return 1;
    }
    return 0;
  }
} // namespace demfe::core
