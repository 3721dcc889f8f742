// The cost of one contact pass per law composition: the real ContactLoop on a
// frozen bed (positions fixed, so the contact set does not change), timed
// over many steps on one and on two threads. What it reports is the engine's
// cost per contact, without integration, walls, output or the list builds
// (one build, at the first pass). The pass reads the list's sub-list of a
// quarter of the skin, the prm's default. The packing bench's law also runs
// on the whole list (one level), and on a bed of two materials, every other
// particle of the second (steel-like), so that each contact takes its law
// from the table of material pairs.
//
//   demfe-bench-contact <particle file> [steps]

#include <deal.II/base/timer.h>

#include <demfe/dem/contact_model.h>
#include <demfe/dem/particle_file.h>
#include <demfe/dem/particles.h>
#include <demfe/dem/scene_parameters.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
  using namespace demfe::dem;

  struct Composition
  {
    const char     *name;
    ContactLawInput input;
    /// 1, or 2: particles alternate between the two materials.
    unsigned int n_materials = 1;
    /// The contact pass's sub-list (NeighbourList): 0.25, the prm's
    /// default, or 1, none.
    double inner_fraction = 0.25;
  };

  std::vector<Composition>
  compositions ()
  {
    ContactLawInput base;
    base.restitution = 0.5;
    base.friction    = 0.5;
    std::vector<Composition> list;
    const auto               add = [&] (const char            *name,
                          const ContactLawChoice choice,
                          const unsigned int     n_materials = 1,
                          const double           inner_fraction = 0.25)
    {
      ContactLawInput input = base;
      input.choice          = choice;
      if (choice.rolling == RollingResistanceModel::elastic_plastic)
      {
        input.rolling_resistance_length  = 1e-4;
        input.twisting_resistance_length = 1e-4;
      }
      list.push_back ({name, input, n_materials, inner_fraction});
    };
    add ("linear + linear dashpot + coulomb",
         {NormalForceModel::linear,
          NormalDampingModel::linear,
          TangentialForceModel::coulomb,
          RollingResistanceModel::none});
    const ContactLawChoice packing = {NormalForceModel::hertz,
                                      NormalDampingModel::hunt_crossley,
                                      TangentialForceModel::mindlin,
                                      RollingResistanceModel::none};
    add ("hertz + hunt_crossley + mindlin (packing bench)", packing);
    add ("hertz + hunt_crossley + mindlin, one-level list", packing, 1, 1.);
    add ("hertz + hunt_crossley + mindlin, two materials", packing, 2);
    add ("hertz + hunt_crossley + mindlin + rolling",
         {NormalForceModel::hertz,
          NormalDampingModel::hunt_crossley,
          TangentialForceModel::mindlin,
          RollingResistanceModel::elastic_plastic});
    add ("thornton + mindlin",
         {NormalForceModel::thornton,
          NormalDampingModel::none,
          TangentialForceModel::mindlin,
          RollingResistanceModel::none});
    return list;
  }
} // namespace

int
main (int argc, char **argv)
{
  if (argc < 2)
  {
    std::fprintf (stderr,
                  "usage: demfe-bench-contact <particle file> [steps]\n");
    return 1;
  }
  const int steps = argc > 2 ? std::atoi (argv[2]) : 1000;
  if (steps < 1)
  {
    std::fprintf (stderr, "steps = %s: must be at least 1\n", argv[2]);
    return 1;
  }
  const std::vector<Material>         materials = {{2500., 5e6, 0.3, 1.},
                                                   {7800., 2e7, 0.25, 1.}};
  const std::vector<ParticleInput<3>> file =
    read_particle_file<3> (argv[1], "particle file", 1, 0.);
  // Random velocities: at 1 um/s the tangential springs stay below the
  // Coulomb limit over the run (a bed at rest); at 1 mm/s most contacts slip
  // (a flowing bed), which adds the radial return.
  const auto bed_moving_at =
    [&] (const double speed, const unsigned int n_materials)
  {
    std::mt19937                     rng (1);
    std::normal_distribution<double> velocity (0., speed);
    Particles<3>                     bed;
    for (const ParticleInput<3> &q : file)
    {
      const unsigned int   m = bed.size () % n_materials;
      dealii::Tensor<1, 3> v, omega;
      for (unsigned int d = 0; d < 3; ++d)
      {
        v[d]     = velocity (rng);
        omega[d] = velocity (rng) / q.radius;
      }
      bed.add (q.position, q.radius, materials[m].density, 1., m, v, omega);
    }
    return bed;
  };
  std::printf ("%zu particles, %d steps per run\n", file.size (), steps);
  std::printf ("| composition | speed [m/s] | threads | pair contacts | "
               "ns per contact | particle-steps/s |\n"
               "|---|---|---|---|---|---|\n");
  for (const Composition &c : compositions ())
    for (const double speed : {1e-6, 1e-3})
      for (const unsigned int threads : {1u, 2u})
      {
        Particles<3>                p = bed_moving_at (speed, c.n_materials);
        const std::vector<Material> used (materials.begin (),
                                          materials.begin () + c.n_materials);
        std::unique_ptr<ContactModel<3>> model =
          make_contact_model<3> (used, c.input);
        model->set_neighbour_skin (0.5e-3, c.inner_fraction);
        model->set_threads (threads);
        model->compute (p, {}, 1e-5); // builds the list
        dealii::Timer timer;
        for (int s = 0; s < steps; ++s)
          model->compute (p, {}, 1e-5);
        timer.stop ();
        const double      seconds  = timer.wall_time ();
        const std::size_t contacts = model->n_pair_contacts ();
        std::printf ("| %s | %g | %u | %zu | %.1f | %.3e |\n",
                     c.name,
                     speed,
                     threads,
                     contacts,
                     1e9 * seconds / steps / contacts,
                     p.size () * double (steps) / seconds);
      }
}
