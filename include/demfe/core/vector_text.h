#ifndef demfe_core_vector_text_h
#define demfe_core_vector_text_h

#include <deal.II/base/tensor.h>

#include <demfe/core/parameter_checks.h>

#include <string>

namespace demfe::core
{
  /// "(a, b, c)" of a point or vector, each component as format_number()
  /// writes it, for messages.
  template <int dim>
  std::string
  vector_text (const dealii::Tensor<1, dim> &v)
  {
    std::string text = "(";
    for (unsigned int d = 0; d < dim; ++d)
      text += (d > 0 ? ", " : "") + format_number (v[d]);
    return text + ")";
  }
} // namespace demfe::core

#endif
