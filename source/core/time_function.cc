#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <demfe/core/error_handling.h>
#include <demfe/core/held_back_stderr.h>
#include <demfe/core/time_function.h>

#include <cmath>

namespace demfe::core
{
  TimeFunction::TimeFunction (const std::string &key,
                              const std::string &expression,
                              const unsigned int n_components,
                              const std::string &variable)
      : key (key)
      , variable (variable)
  {
    const std::vector<std::string> components =
      dealii::Utilities::split_string_list (expression, ';');
    AssertThrow (
      components.size () == n_components,
      dealii::ExcMessage ("parameter '" + key + "' = '" + expression +
                          "' must have " + std::to_string (n_components) +
                          " components separated by ';' (it has " +
                          std::to_string (components.size ()) + ")"));
    zero = true;
    for (const std::string &c : components)
      zero = zero && (c == "0" || c == "0.0" || c == "0.");
    parser = std::make_unique<dealii::FunctionParser<1>> (n_components);
    try
    {
      const HeldBackStderr quiet;
      // FunctionParser<1> names its space variable; only the time-like
      // argument is meant to be used.
      parser->initialize ("unused_x," + variable, components, {}, true);
      for (unsigned int c = 0; c < n_components; ++c)
        value (0., c);
    }
    catch (const std::exception &exc)
    {
      AssertThrow (false,
                   dealii::ExcMessage ("parameter '" + key + "' = '" +
                                       expression +
                                       "' is not a valid function of " +
                                       variable + ": " + message_of (exc)));
    }
  }

  double
  TimeFunction::value (const double time, const unsigned int component) const
  {
    parser->set_time (time);
    const double v = parser->value (dealii::Point<1> (), component);
    AssertThrow (std::isfinite (v),
                 dealii::ExcMessage ("parameter '" + key + "' evaluates to " +
                                     std::to_string (v) + " at " + variable +
                                     " = " + std::to_string (time)));
    return v;
  }

  double
  TimeFunction::value_in (const double       time,
                          const unsigned int component,
                          const Range       &range) const
  {
    const double v = value (time, component);
    AssertThrow (range.contains (v),
                 dealii::ExcMessage ("parameter '" + key + "' evaluates to " +
                                     format_number (v) + " at " + variable +
                                     " = " + format_number (time) +
                                     "; allowed range: " + range.to_string ()));
    return v;
  }

  unsigned int
  TimeFunction::n_components () const
  {
    return parser->n_components;
  }

  bool
  TimeFunction::is_zero () const
  {
    return zero;
  }
} // namespace demfe::core
