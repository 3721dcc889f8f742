#ifndef demfe_core_parameter_checks_h
#define demfe_core_parameter_checks_h

#include <string>

namespace demfe::core
{
  /**
   * @brief An interval of admissible values of one parameter, printed in
   * error messages in interval notation, e.g. "(-1, 0.5)".
   */
  struct Range
  {
    double lower;
    double upper;
    bool   lower_closed;
    bool   upper_closed;

    bool
    contains (const double value) const;

    std::string
    to_string () const;

    static Range
    open (const double lower, const double upper);
    static Range
    closed (const double lower, const double upper);
    static Range
    left_open (const double lower, const double upper);
    /// (0, inf)
    static Range
    positive ();
    /// [0, inf)
    static Range
    non_negative ();
  };

  /**
   * @brief Throw a dealii::ExcMessage that names the parameter, its value and
   * the allowed range unless @p value is finite and lies in @p range.
   */
  void
  check_parameter (const std::string &key,
                   const double       value,
                   const Range       &range,
                   const std::string &reason = "");

  /// The number @p text of parameter @p key (a component of a list, say);
  /// a clear error names both unless it is a finite number.
  double
  parse_number (const std::string &key, const std::string &text);

  /// Format a double the way messages and files print it (shortest exact).
  std::string
  format_number (const double value);
} // namespace demfe::core

#endif
