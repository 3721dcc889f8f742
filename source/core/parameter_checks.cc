#include <deal.II/base/exceptions.h>

#include <demfe/core/parameter_checks.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace demfe::core
{
  bool
  Range::contains (const double value) const
  {
    const bool above = lower_closed ? value >= lower : value > lower;
    const bool below = upper_closed ? value <= upper : value < upper;
    return above && below;
  }

  std::string
  Range::to_string () const
  {
    const auto bound = [] (const double v)
    {
      if (std::isinf (v))
        return std::string (v > 0 ? "inf" : "-inf");
      return format_number (v);
    };
    return (lower_closed ? "[" : "(") + bound (lower) + ", " + bound (upper) +
           (upper_closed ? "]" : ")");
  }

  Range
  Range::open (const double lower, const double upper)
  {
    return {lower, upper, false, false};
  }

  Range
  Range::closed (const double lower, const double upper)
  {
    return {lower, upper, true, true};
  }

  Range
  Range::left_open (const double lower, const double upper)
  {
    return {lower, upper, false, true};
  }

  Range
  Range::positive ()
  {
    return open (0., std::numeric_limits<double>::infinity ());
  }

  Range
  Range::non_negative ()
  {
    return {0., std::numeric_limits<double>::infinity (), true, false};
  }

  void
  check_parameter (const std::string &key,
                   const double       value,
                   const Range       &range,
                   const std::string &reason)
  {
    AssertThrow (std::isfinite (value) && range.contains (value),
                 dealii::ExcMessage (
                   "parameter '" + key + "' = " + format_number (value) +
                   " is out of range; allowed range: " + range.to_string () +
                   (reason.empty () ? "" : " (" + reason + ")")));
  }

  double
  parse_number (const std::string &key, const std::string &text)
  {
    std::size_t end   = 0;
    double      value = 0.;
    try
    {
      value = std::stod (text, &end);
    }
    catch (const std::out_of_range &)
    {
      AssertThrow (
        false,
        dealii::ExcMessage ("parameter '" + key + "' = '" + text +
                            "' is outside the range of a double; allowed: 0 or "
                            "magnitudes from 2.2250738585072014e-308 to "
                            "1.7976931348623157e+308"));
    }
    catch (const std::exception &)
    {
      end = 0;
    }
    const bool rest_blank =
      text.find_first_not_of (" \t", end) == std::string::npos;
    AssertThrow (end > 0 && rest_blank && std::isfinite (value),
                 dealii::ExcMessage ("parameter '" + key + "' = '" + text +
                                     "' is not a finite number"));
    return value;
  }

  std::string
  format_number (const double value)
  {
    std::ostringstream s;
    s.precision (std::numeric_limits<double>::max_digits10 - 2);
    s << value;
    return s.str ();
  }
} // namespace demfe::core
