#ifndef demfe_dem_particles_h
#define demfe_dem_particles_h

#include <deal.II/base/point.h>

#include <demfe/dem/vector_ops.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief Particle state as a structure of arrays. Velocities are the
   * half-step values of the central-difference scheme (eqs. 9, 12): between
   * steps they hold u'^{n+1/2} and omega^{n+1/2}. Force and torque hold the
   * resultants F_i^n and T_i^n of eqs. 6-7.
   */
  template <int dim> struct Particles
  {
    std::vector<dealii::Point<dim>>     position;
    std::vector<dealii::Tensor<1, dim>> velocity;
    std::vector<AngularVector<dim>>     angular_velocity;
    std::vector<dealii::Tensor<1, dim>> force;
    std::vector<AngularVector<dim>>     torque;
    std::vector<double>                 radius;
    std::vector<double>                 mass;
    std::vector<double>                 inverse_mass;
    /// 1 / J with J of eq. 4 (cylinder) or eq. 5 (sphere).
    std::vector<double>       inverse_inertia;
    std::vector<unsigned int> material;
    /// Global id of each particle: given once, in the order of add(), and
    /// kept when particles are removed or reordered (the index of a
    /// particle is not).
    std::vector<std::uint64_t> id;
    /// The id that the next added particle gets.
    std::uint64_t next_id = 0;

    std::size_t
    size () const
    {
      return position.size ();
    }

    /// Room for @p n particles: a bed read at once then holds no spare
    /// capacity.
    void
    reserve (const std::size_t n);

    /// Append a particle of density @p density; a cylinder of length
    /// @p thickness in 2D, a sphere in 3D.
    void
    add (const dealii::Point<dim>     &x,
         const double                  r,
         const double                  density,
         const double                  thickness,
         const unsigned int            material_id,
         const dealii::Tensor<1, dim> &v,
         const AngularVector<dim>     &omega);

    /// Remove the particles with @p removed[i], keeping the order of the
    /// others. Returns the new index of each old one, and
    /// numbers::invalid_unsigned_int for a removed one.
    std::vector<unsigned int>
    remove (const std::vector<bool> &removed);

    /// Put the particles in the order @p order: the new particle k is the
    /// old order[k], with its id. @p order must be a permutation of the
    /// indices.
    void
    reorder (const std::vector<unsigned int> &order);

    /// The index of the particle with global id @p global_id, none once it
    /// was removed.
    std::optional<unsigned int>
    index_of (const std::uint64_t global_id) const
    {
      return global_id < index_by_id.size () && index_by_id[global_id] != absent
               ? std::optional<unsigned int> (index_by_id[global_id])
               : std::nullopt;
    }

    /// Rebuild the lookup of index_of() after @p id and @p next_id were set
    /// from outside (a checkpoint); checks that the ids are below next_id
    /// and unique.
    void
    index_ids ();

  private:
    static constexpr unsigned int absent = static_cast<unsigned int> (-1);
    /// The index of each global id below next_id, absent once removed.
    std::vector<unsigned int> index_by_id;

    /// Call @p f on each per-particle array: the one list of them that
    /// reserve(), remove() and reorder() share.
    template <typename Function>
    void
    for_each_array (const Function &f)
    {
      f (position);
      f (velocity);
      f (angular_velocity);
      f (force);
      f (torque);
      f (radius);
      f (mass);
      f (inverse_mass);
      f (inverse_inertia);
      f (material);
      f (id);
    }
  };

  /// Moment of inertia factor J / (m R^2): 1/2 for a cylinder (eq. 4), 2/5
  /// for a sphere (eq. 5).
  template <int dim> constexpr double inertia_factor = (dim == 2 ? 0.5 : 0.4);
} // namespace demfe::dem

#endif
