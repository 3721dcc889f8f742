#ifndef demfe_dem_contact_force_h
#define demfe_dem_contact_force_h

#include <deal.II/base/tensor.h>

#include <demfe/dem/vector_ops.h>

namespace demfe::dem
{
  /// Result of the normal elastic (or elastoplastic) slot.
  struct NormalElasticResult
  {
    /// F_n^e, negative in compression (chapter sign convention, eq. 38).
    double force;
    /// Tangent stiffness -dF_n^e/dh, used by damping, friction and the
    /// critical time step.
    double stiffness;
    /// The law's own stiffness parameter: k_n (eq. 38) or K_nHz (eq. 65),
    /// which the Hunt-Crossley coefficient of eq. 69 refers to.
    double law_stiffness;
  };

  /// The stiffest state a contact is expected to reach (critical time step).
  struct ContactExtreme
  {
    double overlap;
    double normal_stiffness;
  };

  /// Result of the tangential slot: the force on particle i.
  template <int dim> struct TangentialResult
  {
    dealii::Tensor<1, dim> force;
    bool                   slipping;
    /// Work dissipated by slip in this step (>= 0).
    double dissipation;
  };

  /**
   * @brief Contact force on particle i from its partner j (eq. 17): the
   * normal part F_n n_ij with F_n = F_n^e + F_n^d (eq. 37, negative in
   * compression), plus the tangential part.
   */
  template <int dim> struct ContactForce
  {
    double                 normal_elastic;
    double                 normal_damping;
    dealii::Tensor<1, dim> tangential;
    bool                   slipping;
    double                 slip_dissipation;
    /// Contact moment T_ij^cont on i (eqs. 7, 113); -T on j.
    AngularVector<dim> moment;

    /// The same contact counted with the fraction @p s (a surface contact
    /// sharing its footprint, FacetProximity::share).
    void
    scale (const double s)
    {
      normal_elastic *= s;
      normal_damping *= s;
      tangential *= s;
      slip_dissipation *= s;
      moment *= s;
    }

    double
    normal () const
    {
      return normal_elastic + normal_damping;
    }

    dealii::Tensor<1, dim>
    on_i (const dealii::Tensor<1, dim> &n_ij) const
    {
      return normal () * n_ij + tangential;
    }
  };
} // namespace demfe::dem

#endif
