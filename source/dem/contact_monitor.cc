#include <demfe/dem/contact_monitor.h>

#include <algorithm>
#include <cmath>

namespace demfe::dem
{
  namespace
  {
    /// Time at which the gap, linear between two steps, crosses zero.
    double
    zero_crossing (const double t0,
                   const double g0,
                   const double t1,
                   const double g1)
    {
      return t0 + (t1 - t0) * g0 / (g0 - g1);
    }
  } // namespace

  template <int dim>
  void
  ContactMonitor<dim>::update (const ContactSample<dim> &s)
  {
    ++n_samples;
    final_gap = s.gap;
    if (have_previous)
    {
      const bool was_in_contact = previous.in_contact;
      if (s.in_contact && !was_in_contact)
      {
        if (++n_contact_starts == 1)
        {
          start_time =
            zero_crossing (previous.time, previous.gap, s.time, s.gap);
          velocity_before  = previous.normal_velocity;
          damping_at_start = s.force.normal_damping;
        }
      }
      if (!s.in_contact && was_in_contact && n_contact_starts == 1 &&
          !first_contact_ended)
      {
        first_contact_ended = true;
        end_time = zero_crossing (previous.time, previous.gap, s.time, s.gap);
        velocity_after = s.normal_velocity;
        damping_at_end = previous.force.normal_damping;
        elastic_at_end = previous.force.normal_elastic;
        total_at_end   = previous.force.normal ();
      }
      // A maximum of the overlap h = -g: fit a parabola through three steps.
      if (n_samples >= 3)
      {
        const double h0 = overlap_before_previous, h1 = -previous.gap,
                     h2 = -s.gap;
        if (h1 > 0. && h1 > h0 && h1 >= h2)
        {
          const double curvature = h0 - 2. * h1 + h2;
          const double shift =
            curvature < 0. ? 0.5 * (h0 - h2) / curvature : 0.;
          const double dt = s.time - previous.time;
          overlap_peak_times.push_back (previous.time + shift * dt);
          overlap_peaks.push_back (curvature < 0. ? h1 - 0.125 * (h0 - h2) *
                                                           (h0 - h2) / curvature
                                                  : h1);
        }
      }
      overlap_before_previous = -previous.gap;
    }
    if (s.in_contact)
    {
      max_overlap = std::max (max_overlap, -s.gap);
      max_compressive_force =
        std::max (max_compressive_force, -s.force.normal ());
      max_tensile_force = std::max (max_tensile_force, s.force.normal ());
      const double fn   = std::abs (s.force.normal ());
      if (fn > 0.)
        max_friction_ratio =
          std::max (max_friction_ratio, s.force.tangential.norm () / fn);
      if (s.force.slipping)
        slipped = true;
      else if (slipped && !slip_ended)
      {
        slip_ended    = true;
        slip_end_time = s.time;
      }
    }
    previous      = s;
    have_previous = true;
  }

  template <int dim>
  nlohmann::json
  ContactMonitor<dim>::summary () const
  {
    nlohmann::json j;
    j["number_of_contact_starts"] = n_contact_starts;
    j["max_overlap"]              = max_overlap;
    j["max_compressive_force"]    = max_compressive_force;
    j["max_tensile_force"]        = max_tensile_force;
    j["final_gap"]                = final_gap;
    if (n_contact_starts > 0)
    {
      j["contact_start_time"]              = start_time;
      j["relative_normal_velocity_before"] = velocity_before;
      j["damping_force_at_start"]          = damping_at_start;
    }
    if (first_contact_ended)
    {
      j["contact_end_time"]               = end_time;
      j["contact_duration"]               = end_time - start_time;
      j["relative_normal_velocity_after"] = velocity_after;
      if (velocity_before != 0.) // eq. 63
        j["coefficient_of_restitution"] =
          std::abs (velocity_after) / std::abs (velocity_before);
      j["damping_force_at_end"]      = damping_at_end;
      j["elastic_force_at_end"]      = elastic_at_end;
      j["total_normal_force_at_end"] = total_at_end;
    }
    j["overlap_peak_times"] = overlap_peak_times;
    j["overlap_peaks"]      = overlap_peaks;
    if (overlap_peak_times.size () >= 2)
      j["overlap_oscillation_period"] =
        (overlap_peak_times.back () - overlap_peak_times.front ()) /
        (overlap_peak_times.size () - 1);
    j["max_tangential_to_normal_force_ratio"] = max_friction_ratio;
    if (slip_ended)
      j["slip_end_time"] = slip_end_time;
    return j;
  }

  template class ContactMonitor<2>;
  template class ContactMonitor<3>;
} // namespace demfe::dem
