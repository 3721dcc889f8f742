#ifndef demfe_core_prm_scope_h
#define demfe_core_prm_scope_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <demfe/core/parameter_checks.h>

#include <string>
#include <vector>

namespace demfe::core
{
  /**
   * @brief A subsection of a dealii::ParameterHandler entered for the
   * lifetime of the object. It knows its full path, so that every value read
   * through it can be checked and reported as "Section/Subsection/Key".
   */
  class PrmScope
  {
  public:
    /// Enter subsection @p name of @p prm at the top level.
    PrmScope (dealii::ParameterHandler &prm, const std::string &name);
    /// Enter subsection @p name inside @p parent.
    PrmScope (PrmScope &parent, const std::string &name);
    ~PrmScope ();

    PrmScope (const PrmScope &) = delete;
    PrmScope &
    operator= (const PrmScope &) = delete;

    /// "Section/Subsection/key"
    std::string
    path (const std::string &key) const;

    std::string
    get (const std::string &key) const;
    bool
    get_bool (const std::string &key) const;
    long int
    get_integer (const std::string &key) const;
    double
    get_double (const std::string &key) const;
    /// A double that must lie in @p range (clear error otherwise).
    double
    get_double (const std::string &key, const Range &range) const;
    /// A comma separated list of exactly @p n doubles.
    template <int n>
    dealii::Tensor<1, n>
    get_tensor (const std::string &key) const;

    dealii::ParameterHandler &
    handler () const;

  private:
    dealii::ParameterHandler &prm;
    std::string               full_path;
  };

  /**
   * @brief Read @p filename into @p prm. A missing file, an undeclared key or
   * a value that does not match its pattern raises an exception whose message
   * names the file, the line and the key.
   */
  void
  read_parameter_file (dealii::ParameterHandler &prm,
                       const std::string        &filename,
                       const bool                skip_undefined = false);
  /// Set the entry "Section/Subsection/Key" of @p prm to @p value (an
  /// override given on top of a parameter file).
  void
  set_by_path (dealii::ParameterHandler &prm,
               const std::string        &path,
               const std::string        &value);
} // namespace demfe::core

#endif
