// A contact pair that turns as a rigid body (the contact plane rotates by
// 90 degrees in 1000 steps, no relative velocity at the contact point) must
// keep its tangential spring: same magnitude (no energy lost or created) and
// a direction that turns with the pair. Checked for the force history of the
// regularized Coulomb slot (eqs. 40-43) and the displacement history of the
// Mindlin slot (eqs. 70-74).
#include <demfe/dem/contact_law_registry.h>

#include "../test_tools.h"

using namespace demfe;
using namespace demfe::dem;

namespace
{
  template <typename Tangential>
  void
  check_rotation (testing::Checker &check, const std::string &name)
  {
    using Law = ContactLaw<3,
                           laws::HertzSpring,
                           laws::NoDamping,
                           Tangential,
                           laws::NoRollingResistance>;
    const Material  steel{8000., 200e9, 0.3, 0.04};
    ContactLawInput input;
    input.friction = 0.5;
    const typename Law::Parameters p =
      Law::make_parameters (steel, steel, input);

    ContactKinematics<3> k{};
    k.radius_i = k.radius_j = 0.01;
    k.effective_radius      = 0.005;
    k.effective_mass        = 0.0168;
    k.overlap               = 1e-5;
    k.gap                   = -1e-5;
    k.normal                = dealii::Tensor<1, 3> ({1., 0., 0.});
    typename Law::History h{};
    // Load the spring along y (stick: well inside the cone).
    k.tangential_velocity = dealii::Tensor<1, 3> ({0., 1e-3, 0.});
    const double f0       = Law::evaluate (k, p, h, 1e-6).tangential.norm ();
    k.tangential_velocity = dealii::Tensor<1, 3> ();

    dealii::Tensor<1, 3> f;
    const unsigned int   n = 1000;
    for (unsigned int s = 1; s <= n; ++s)
    {
      const double angle = 0.5 * M_PI * s / n;
      k.normal =
        dealii::Tensor<1, 3> ({std::cos (angle), std::sin (angle), 0.});
      f = Law::evaluate (k, p, h, 1e-6).tangential;
    }
    check.relative (
      name + ": |F_t| after turning 90 degrees", f.norm (), f0, 1e-12);
    check.relative (
      name + ": F_t turned with the pair (now along -x)", -f[0], f0, 1e-12);
    check.absolute (
      name + ": F_t stays in the tangent plane", f * k.normal, 0., 1e-12 * f0);
  }
} // namespace

int
main ()
{
  return testing::guarded_main (
    []
    {
      testing::Checker check;
      check_rotation<laws::RegularizedCoulomb> (check, "regularized Coulomb");
      check_rotation<laws::MindlinTangential> (check, "Mindlin");
      return check.exit_code ();
    });
}
