#include <deal.II/base/exceptions.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/core/vector_text.h>
#include <demfe/fem/finite_values.h>

#include <cmath>
#include <limits>
#include <map>

namespace demfe::fem
{
  namespace
  {
    /// The message of the lowest rank that has one, on every rank; empty
    /// when no rank has one.
    std::string
    agreed_message (const MPI_Comm comm, const std::string &local)
    {
      const unsigned int none = std::numeric_limits<unsigned int>::max ();
      const unsigned int rank = dealii::Utilities::MPI::this_mpi_process (comm);
      const unsigned int first =
        dealii::Utilities::MPI::min (local.empty () ? none : rank, comm);
      if (first == none)
        return "";
      return dealii::Utilities::MPI::broadcast (comm, local, first);
    }
  } // namespace

  template <int dim>
  double
  NonFiniteValue<dim>::note (const double              value,
                             const std::string        &key,
                             const std::string        &expression,
                             const dealii::Point<dim> &point)
  {
    if (!std::isfinite (value) && message.empty ())
      message = "parameter '" + key + "' = '" + expression +
                "' is not finite (" + core::format_number (value) + ") at " +
                "x = " + core::vector_text (point);
    return value;
  }

  template <int dim>
  void
  NonFiniteValue<dim>::check (const MPI_Comm     comm,
                              const double       time,
                              const std::string &where)
  {
    const std::string agreed = agreed_message (comm, message);
    message.clear ();
    AssertThrow (
      agreed.empty (),
      dealii::ExcMessage (agreed + ", t = " + core::format_number (time) +
                          " (functions are checked at the origin when read); "
                          "allowed: finite values " +
                          where));
  }

  template <int dim>
  void
  check_interpolated (const dealii::DoFHandler<dim>               &dofs,
                      const dealii::TrilinosWrappers::MPI::Vector &u,
                      const std::string                           &key,
                      const std::string                           &expression)
  {
    std::string local;
    for (const auto i : u.locally_owned_elements ())
      if (!std::isfinite (u (i)))
      {
        // Only on failure: the support points of the owned dofs.
        std::map<dealii::types::global_dof_index, dealii::Point<dim>> points;
        dealii::DoFTools::map_dofs_to_support_points (
          dealii::MappingQ1<dim> (), dofs, points);
        local = "parameter '" + key + "' = '" + expression +
                "' is not finite (" + core::format_number (u (i)) + ") at " +
                "x = " + core::vector_text (points[i]);
        break;
      }
    const std::string agreed = agreed_message (dofs.get_communicator (), local);
    AssertThrow (agreed.empty (),
                 dealii::ExcMessage (
                   agreed + " (functions are checked at the origin when "
                            "read); allowed: finite values in the domain"));
  }

  void
  check_finite_solution (const dealii::TrilinosWrappers::MPI::Vector &u,
                         const std::string                           &what,
                         const double                                 time,
                         const std::string                           &hint)
  {
    unsigned int bad = 0;
    for (const double x : u)
      bad = bad || !std::isfinite (x);
    AssertThrow (dealii::Utilities::MPI::max (bad, u.get_mpi_communicator ()) ==
                   0,
                 dealii::ExcMessage (what + " is not finite at t = " +
                                     core::format_number (time) + ": " + hint));
  }

  template class NonFiniteValue<2>;
  template class NonFiniteValue<3>;
  template void
  check_interpolated (const dealii::DoFHandler<2> &,
                      const dealii::TrilinosWrappers::MPI::Vector &,
                      const std::string &,
                      const std::string &);
  template void
  check_interpolated (const dealii::DoFHandler<3> &,
                      const dealii::TrilinosWrappers::MPI::Vector &,
                      const std::string &,
                      const std::string &);
} // namespace demfe::fem
