#ifndef demfe_dem_contact_monitor_h
#define demfe_dem_contact_monitor_h

#include <demfe/dem/contact_force.h>

#include <nlohmann/json.hpp>

#include <vector>

namespace demfe::dem
{
  /// One step's view of a probed contact.
  template <int dim> struct ContactSample
  {
    double time;
    double gap;
    /// v_rn (eq. 26) from the synchronized velocities u'^n.
    double            normal_velocity;
    bool              in_contact;
    ContactForce<dim> force;
  };

  /**
   * @brief Collision results of one probed contact, fed every step: start
   * and end of the first contact (gap zero crossings, interpolated between
   * steps), the coefficient of restitution of eq. 63 from the relative normal
   * velocities just before and just after it, contact duration, largest
   * overlap and compressive force, the damping force on the first and last
   * contact step (the jumps of Fig. 12b), the sign of the total force at the
   * end, the times of the overlap maxima (period of oscillation) and, with
   * friction, when slipping ends and the largest |F_t| / |F_n|.
   */
  template <int dim> class ContactMonitor
  {
  public:
    void
    update (const ContactSample<dim> &s);

    nlohmann::json
    summary () const;

  private:
    bool               have_previous = false;
    ContactSample<dim> previous{};
    double             overlap_before_previous = 0.;
    unsigned int       n_samples               = 0;

    unsigned int n_contact_starts    = 0;
    bool         first_contact_ended = false;
    double       start_time = 0., end_time = 0.;
    double       velocity_before = 0., velocity_after = 0.;
    double       damping_at_start = 0., damping_at_end = 0., total_at_end = 0.;
    double       elastic_at_end = 0.;
    double max_overlap = 0., max_compressive_force = 0., max_tensile_force = 0.;
    double max_friction_ratio = 0.;
    bool   slipped            = false;
    bool   slip_ended         = false;
    double slip_end_time      = 0.;
    std::vector<double> overlap_peak_times;
    std::vector<double> overlap_peaks;
    double              final_gap = 0.;
  };
} // namespace demfe::dem

#endif
