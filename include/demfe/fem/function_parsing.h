#ifndef demfe_fem_function_parsing_h
#define demfe_fem_function_parsing_h

#include <deal.II/base/function_parser.h>

#include <memory>
#include <string>

namespace demfe::fem
{
  /**
   * @brief A dealii::FunctionParser of x, y (, z) and t with @p n_components
   * expressions separated by ';' (constant `pi` known). A syntax error or a
   * wrong number of components raises a message naming @p key.
   */
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  parse_function (const std::string &key,
                  const std::string &expression,
                  const unsigned int n_components);
} // namespace demfe::fem

#endif
