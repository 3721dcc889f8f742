#ifndef demfe_core_time_function_h
#define demfe_core_time_function_h

#include <deal.II/base/function_parser.h>

#include <demfe/core/parameter_checks.h>

#include <memory>
#include <string>

namespace demfe::core
{
  /**
   * @brief A vector-valued function of time t given in the prm as muParser
   * expressions separated by ';' (one per component), e.g.
   * "if(t < 0.5, 40000*t, 20000); 0; 0". Parsed by dealii::FunctionParser.
   */
  class TimeFunction
  {
  public:
    /// @p key is used in error messages (syntax errors, wrong component
    /// count); @p variable names the argument in the expression ("t", or
    /// "T" for a function of temperature).
    TimeFunction (const std::string &key,
                  const std::string &expression,
                  const unsigned int n_components,
                  const std::string &variable = "t");

    double
    value (const double time, const unsigned int component) const;

    /// value(), which must lie in @p range (a factor that must stay
    /// positive, say): a clear error names the key, the argument and the
    /// value otherwise.
    double
    value_in (const double       time,
              const unsigned int component,
              const Range       &range) const;

    unsigned int
    n_components () const;

    /// True when every component is the literal constant zero ("0").
    bool
    is_zero () const;

  private:
    std::string                                key;
    std::string                                variable;
    std::unique_ptr<dealii::FunctionParser<1>> parser;
    bool                                       zero;
  };
} // namespace demfe::core

#endif
