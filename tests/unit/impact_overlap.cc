// The expected impact overlap that sizes the automatic time step
// (eqs. 14-16) and refuses a too-soft contact before the run, against
// closed forms: Hertz (eqs. 64-65 integrated, m* v^2 / 2 = (8/15) E*
// sqrt(R*) h_max^(5/2)) for the Hertz law and for a Thornton contact that
// stays below yield (eqs. 94-95), and the loading work of Thornton's own
// force (eqs. 89, 100), integrated numerically, when it yields.
#include <demfe/core/parameter_checks.h>
#include <demfe/dem/laws/hertz.h>
#include <demfe/dem/laws/thornton.h>

#include "../checker.h"

#include <cmath>
#include <string>

using namespace demfe;
using namespace demfe::dem;

namespace
{
  /// Two equal spheres R, rho: their sides of a contact.
  ContactSide
  sphere (const double r, const double rho)
  {
    const double m = rho * 4. / 3. * M_PI * r * r * r;
    return {r, 1. / m, 1. / (0.4 * m)};
  }

  /// The overlap at which the work of Thornton's loading force reaches
  /// @p energy: the law's evaluate() integrated by the trapezoidal rule
  /// (the pieces below and above h_y separately, where the force is
  /// smooth), the end found by bisection.
  double
  thornton_overlap_by_work (const laws::ThorntonSpring::Parameters &p,
                            const double                            r_star,
                            const double                            energy)
  {
    const auto force = [&] (const double h)
    {
      ContactKinematics<3> k;
      k.overlap          = h;
      k.gap              = -h;
      k.effective_radius = r_star;
      laws::ThorntonSpring::History<3> history; // loading: h >= h_max = 0
      return -laws::ThorntonSpring::evaluate (k, p, history).force;
    };
    const auto integral = [&] (const double a, const double b)
    {
      const unsigned int n   = 20000;
      const double       d   = (b - a) / n;
      double             sum = 0.5 * (force (a) + force (b));
      for (unsigned int k = 1; k < n; ++k)
        sum += force (a + k * d);
      return sum * d;
    };
    const double h_y  = laws::ThorntonSpring::yield_overlap (r_star, p);
    const auto   work = [&] (const double h)
    {
      return h <= h_y ? integral (0., h)
                      : integral (0., h_y) + integral (h_y, h);
    };
    double lo = 0., hi = r_star;
    while (work (hi) < energy)
      hi *= 2.;
    for (unsigned int k = 0; k < 60; ++k)
    {
      const double mid                = 0.5 * (lo + hi);
      (work (mid) < energy ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
} // namespace

int
main ()
{
  return testing::guarded_main (
    [] ()
    {
      testing::Checker  check;
      const double      nu = 0.3, rho = 8000., r = 0.01, v = 1.;
      const double      sigma_y = 1.61 * 200e6; // eq. 98, the campaign's
      const ContactSide i = sphere (r, rho), j = sphere (r, rho);
      const double      r_star = effective_radius (i, j);
      const double      m_star = effective_mass (i, j);
      for (const double E : {1e6, 1e8, 1e10, 2e11, 1e12})
      {
        const double e_star = E / (2. * (1. - nu * nu)); // eq. 66
        const double hertz  = std::pow (
          15. * m_star * v * v / (16. * e_star * std::sqrt (r_star)), 0.4);
        const std::string at =
          " (E = " + core::format_number (E) + " Pa, v = 1 m/s)";
        check.relative ("Hertz law: impact overlap = closed form" + at,
                        laws::HertzSpring::extreme (i, j, {e_star}, v).overlap,
                        hertz,
                        1e-12);

        const laws::ThorntonSpring::Parameters p{e_star, sigma_y};
        const double h   = laws::ThorntonSpring::extreme (i, j, p, v).overlap;
        const double h_y = laws::ThorntonSpring::yield_overlap (r_star, p);
        if (hertz <= h_y)
          // Below yield the contact is Hertz's: the old estimate took the
          // plastic bound h_y + ..., i.e. 4e5 R at E = 1e6.
          check.relative ("Thornton, elastic impact (h_Hertz <= h_y): "
                          "overlap = Hertz closed form" +
                            at,
                          h,
                          hertz,
                          1e-12);
        else
        {
          check.relative (
            "Thornton, yielding impact: overlap = where the "
            "work of eqs. 89 + 100 reaches m* v^2 / 2" +
              at,
            h,
            thornton_overlap_by_work (p, r_star, 0.5 * m_star * v * v),
            1e-6);
          // Plastic loading is softer than Hertz: it goes deeper.
          check.at_most ("Thornton, yielding impact: Hertz overlap <= "
                         "estimate" +
                           at,
                         hertz,
                         h);
        }
      }
      // The campaign's E = 1e6 and 1e8 cases stay elastic at 1 m/s: both
      // branches above must have been exercised.
      {
        const double e_star = 1e6 / (2. * (1. - nu * nu));
        const laws::ThorntonSpring::Parameters p{e_star, sigma_y};
        check.is_true ("E = 1e6: the impact stays elastic (h_Hertz < h_y)",
                       laws::ThorntonSpring::extreme (i, j, p, v).overlap <
                         laws::ThorntonSpring::yield_overlap (r_star, p));
        const laws::ThorntonSpring::Parameters q{1e12 / 1.82, sigma_y};
        check.is_true ("E = 1e12: the impact yields (h > h_y)",
                       laws::ThorntonSpring::extreme (i, j, q, v).overlap >
                         laws::ThorntonSpring::yield_overlap (r_star, q));
      }
      return check.exit_code ();
    });
}
