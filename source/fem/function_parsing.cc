#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>
#include <deal.II/lac/vector.h>

#include <demfe/core/error_handling.h>
#include <demfe/core/held_back_stderr.h>
#include <demfe/fem/function_parsing.h>

#include <map>

namespace demfe::fem
{
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  parse_function (const std::string &key,
                  const std::string &expression,
                  const unsigned int n_components)
  {
    const std::string              variables = dim == 2 ? "x,y,t" : "x,y,z,t";
    const std::vector<std::string> parts =
      dealii::Utilities::split_string_list (expression, ';');
    const std::string what = "parameter '" + key + "' = '" + expression +
                             "' must be " + std::to_string (n_components) +
                             " muParser expression(s) of " + variables +
                             " separated by ';'";
    AssertThrow (parts.size () == n_components,
                 dealii::ExcMessage (what + " (found " +
                                     std::to_string (parts.size ()) + ")"));
    auto function =
      std::make_unique<dealii::FunctionParser<dim>> (n_components, 0.0, 1e-7);
    try
    {
      const core::HeldBackStderr quiet;
      function->initialize (
        variables,
        parts,
        std::map<std::string, double>{{"pi", dealii::numbers::PI}},
        true);
      // muParser reports some errors only at the first evaluation.
      dealii::Vector<double> values (n_components);
      function->vector_value (dealii::Point<dim> (), values);
    }
    catch (const std::exception &exc)
    {
      AssertThrow (false,
                   dealii::ExcMessage (what + ": " + core::message_of (exc)));
    }
    return function;
  }

  template std::unique_ptr<dealii::FunctionParser<2>>
  parse_function<2> (const std::string &,
                     const std::string &,
                     const unsigned int);
  template std::unique_ptr<dealii::FunctionParser<3>>
  parse_function<3> (const std::string &,
                     const std::string &,
                     const unsigned int);
} // namespace demfe::fem
