// Periodic boundaries (periodic.h, issue 4), through the engine:
//  - two Hertz balls with the Tsuji-type dashpot (COR 0.5) colliding
//    head-on across the face x = 0.1 of a box periodic along x, y, z (one
//    centre crosses the face during the approach) give the COR and contact
//    duration of the same collision in the middle of the box to round-off
//    (1e-9), and the requested COR 0.5 (1e-3, as hertz_collision);
//  - parameter_files/periodic_gas.prm: 200 frictional, damped balls in a
//    fully periodic box: contacts across the faces occur, and the total
//    momentum sum m_i v_i is conserved to round-off (1e-12 of sum m_i |v_i|)
//    since every contact acts on both sides (Newton's third law) wherever
//    the images are; every centre stays in the box; the energy balance
//    closes (1e-4, as pouring).
#include "../test_tools.h"

using namespace demfe;

namespace
{
  dealii::Tensor<1, 3>
  momentum (const dem::Particles<3> &p, double &scale)
  {
    dealii::Tensor<1, 3> sum;
    scale = 0.;
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      sum += p.mass[i] * p.velocity[i];
      scale += p.mass[i] * p.velocity[i].norm ();
    }
    return sum;
  }
} // namespace

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &prm, const std::string &out, testing::Checker &check)
    {
      const std::string    scenes = std::string (DEMFE_TEST_SCENES);
      const std::string    pair   = scenes + "/periodic_pair_3d.prm";
      const nlohmann::json across =
        testing::run_scene<3> (pair, out + "/pair_across");
      const nlohmann::json middle = testing::run_scene<3> (
        pair,
        out + "/pair_middle",
        {{"Particles/Particle 0/Position", "0.03995, 0.05, 0.05"},
         {"Particles/Particle 1/Position", "0.06015, 0.05, 0.05"}});
      const nlohmann::json &a = across["contacts"]["c0_1"];
      const nlohmann::json &m = middle["contacts"]["c0_1"];
      check.relative ("pair across the face: COR = COR in the middle",
                      a["coefficient_of_restitution"].get<double> (),
                      m["coefficient_of_restitution"].get<double> (),
                      1e-9);
      check.relative ("pair across the face: contact duration = in the "
                      "middle",
                      a["contact_duration"].get<double> (),
                      m["contact_duration"].get<double> (),
                      1e-9);
      check.relative ("pair across the face: COR = 0.5",
                      a["coefficient_of_restitution"].get<double> (),
                      0.5,
                      1e-3);
      // Ball 0 crosses x = 0.1 before the contact starts and back after it;
      // in the end it is where the middle pair's ball 0 is, shifted by
      // 0.06 m.
      const double x0 = across["particles"]["0"]["position"][0].get<double> ();
      check.absolute ("pair across the face: ball 0 at the middle pair's "
                      "position + 0.06 m, in the box",
                      x0,
                      middle["particles"]["0"]["position"][0].get<double> () +
                        0.06,
                      1e-12);

      auto p =
        dem::read_scene_parameters<3> (prm + "/periodic_gas.prm",
                                       {{"Output/Directory", out + "/gas"},
                                        {"Output/Progress interval", "0"},
                                        {"Output/Snapshot interval", "0"}});
      dem::Simulation<3>   simulation (p);
      double               scale_0 = 0.;
      dealii::Tensor<1, 3> p_0 =
        momentum (simulation.particle_data (), scale_0);
      std::size_t across_faces = 0;
      simulation.before_forces = [&] (unsigned long, double)
      { simulation.contact_model ().record_contacts (true); };
      simulation.after_forces = [&] (unsigned long, double)
      {
        const dem::Particles<3> &q = simulation.particle_data ();
        for (const dem::ContactRecord<3> &r :
             simulation.contact_model ().contact_records ())
          if (r.kind == 0 && r.end != q.position[r.j])
            ++across_faces;
        return true;
      };
      const nlohmann::json       s     = simulation.run ();
      double                     scale = 0.;
      const dealii::Tensor<1, 3> p_end =
        momentum (simulation.particle_data (), scale);
      std::cout << "  gas: " << s["steps"] << " steps, momentum " << p_0
                << " -> " << p_end << " kg m/s, contact-steps across a face "
                << across_faces << std::endl;
      check.is_true ("gas: contacts across the periodic faces (" +
                       std::to_string (across_faces) + " contact-steps)",
                     across_faces > 0);
      check.at_most ("gas: |momentum change| / sum m |v|",
                     (p_end - p_0).norm () / scale_0,
                     1e-12);
      bool inside = true;
      for (const dealii::Point<3> &x : simulation.particle_data ().position)
        for (unsigned int d = 0; d < 3; ++d)
          inside = inside && x[d] >= 0. && x[d] < 0.04;
      check.is_true ("gas: every centre in the periodic box [0, 0.04)^3",
                     inside);
      check.at_most (
        "gas: relative energy balance error",
        std::abs (s["energy"]["relative_energy_balance_error"].get<double> ()),
        1e-4);
    });
}
