// Energy conservation of many contacts (issue 4): the elastic gas of
// gas_box_hertz.prm (300 Hertz spheres, no damping, no friction, no
// gravity, six walls) keeps E_kin + E_stored at its initial value up to the
// integration error of central differences, which is of second order in dt
// (velocities synchronized with the forces, u'^n = u'^{n-1/2} + dt/2 F^n/m).
// The largest relative error over the run at 0.2, 0.1 and 0.05 of the
// critical step must shrink by a factor of at least 3 per halving (4 for
// exact second order) and be below 1e-3 at 0.2.
#include "../test_tools.h"

using namespace demfe;

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &prm, const std::string &out, testing::Checker &check)
    {
      std::vector<double> errors;
      for (const std::string factor : {"0.2", "0.1", "0.05"})
      {
        const std::string    dir = out + "/safety_" + factor;
        const nlohmann::json s   = testing::run_scene<3> (
          prm + "/gas_box_hertz.prm", dir, {{"Time/Safety factor", factor}});
        const auto   h     = testing::read_history (dir + "/history.csv");
        const auto  &kin   = h.at ("energy_kinetic");
        const auto  &sto   = h.at ("energy_stored");
        const double e0    = kin[0] + sto[0];
        double       worst = 0.;
        for (unsigned int r = 0; r < kin.size (); ++r)
          worst = std::max (worst, std::abs (kin[r] + sto[r] - e0) / e0);
        errors.push_back (worst);
        std::cout << "  dt = " << factor << " x critical (" << s["time_step"]
                  << " s, " << s["steps"] << " steps, wall contacts at the end "
                  << s["final_contacts"]["particle_wall"]
                  << "): max |E - E0| / E0 = " << worst << std::endl;
      }
      check.at_most (
        "max relative energy error at 0.2 x critical", errors[0], 1e-3);
      for (unsigned int k = 0; k + 1 < errors.size (); ++k)
        check.at_most ("error ratio per halving of dt, inverted (>= 3 "
                       "wanted; measured " +
                         core::format_number (errors[k] / errors[k + 1]) + ")",
                       errors[k + 1] / errors[k],
                       1. / 3.);
    });
}
