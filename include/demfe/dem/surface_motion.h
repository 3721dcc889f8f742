#ifndef demfe_dem_surface_motion_h
#define demfe_dem_surface_motion_h

#include <deal.II/base/tensor.h>

#include <demfe/core/time_function.h>
#include <demfe/dem/checkpoint.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/surface_mesh.h>

#include <memory>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief The prescribed rigid motion and temperature of the prm's
   * surfaces: x(t) = c(t) + Q(t) (X - c_0) with the centre c moving at the
   * velocity v(t) and the rotation Q turning at omega(t). Positions follow
   * the central-difference pattern of the particles (eq. 13): c and Q are
   * advanced with v and omega at the half step; vertex velocities at a step
   * are v(t) + omega(t) x (x - c). Surfaces beyond the prm's (added by
   * their owner) are left alone; a surface that neither moves nor conducts
   * is never touched.
   */
  template <int dim> class SurfaceMotions
  {
  public:
    explicit SurfaceMotions (const SceneParameters<dim> &scene);

    /// Vertex velocities and temperatures at @p time.
    void
    set_state (const double time, std::vector<SurfaceMesh<dim>> &s) const;

    /// Move the vertices from @p time to @p time + @p dt.
    void
    advance (const double                   time,
             const double                   dt,
             std::vector<SurfaceMesh<dim>> &s);

    /// The motion state (centre and rotation of each moving prm surface)
    /// and every surface's vertices, velocities and temperatures.
    void
    save (CheckpointWriter &out, const std::vector<SurfaceMesh<dim>> &s) const;

    /// Reads what save() wrote; refuses a checkpoint of other surfaces
    /// (count, vertex count or motion), naming the surface.
    void
    load (CheckpointReader              &in,
          std::vector<SurfaceMesh<dim>> &s,
          const std::string             &file);

  private:
    struct Motion
    {
      std::vector<dealii::Point<dim>>     reference;
      dealii::Point<dim>                  centre_0;
      dealii::Point<dim>                  centre;
      dealii::Tensor<2, dim>              rotation;
      std::unique_ptr<core::TimeFunction> velocity;
      std::unique_ptr<core::TimeFunction> angular_velocity;
      std::unique_ptr<core::TimeFunction> temperature;
    };

    std::vector<Motion> motions;
  };
} // namespace demfe::dem

#endif
