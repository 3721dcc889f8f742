// Force-chain output (Output/Contact network, doc/engine.md): the scene
// scenes/force_chain_3d.prm holds a particle pair (one spinning at fixed
// centres), a particle on a plane wall and a particle on an STL plate at
// overlaps of 10 um while one side of each slides (undamped linear spring
// k_n, regularized Coulomb mu). The
// last contacts_*.vtu must have one line cell per contact (as many as the
// summary counts), in the order pair, wall, surface, from the centre of i to
// the centre of j or to the contact point; its normal force, tangential
// force and overlap equal the contact model's records of that step to the
// printing round-off (16 digits) and the analytic F_n = k_n h with h from
// the final positions, |F_t| = mu F_n opposite to the slip, F_t normal to
// n. contacts.pvd lists the particle snapshot times; with the switch off
// (the default) nothing is written.
#include "../test_tools.h"

#include <cstdio>
#include <filesystem>
#include <regex>

using namespace demfe;

namespace
{
  std::string
  text_of (const std::string &file)
  {
    std::ifstream in (file);
    AssertThrow (in, dealii::ExcMessage ("cannot read " + file));
    return std::string ((std::istreambuf_iterator<char> (in)),
                        std::istreambuf_iterator<char> ());
  }

  /// The values of the DataArray @p name of a VTU written by SurfaceOutput.
  std::vector<double>
  array_of (const std::string &vtu, const std::string &name)
  {
    const std::string key   = "Name=\"" + name + "\"";
    const std::size_t begin = vtu.find (key);
    AssertThrow (begin != std::string::npos,
                 dealii::ExcMessage ("no DataArray " + name));
    const std::size_t   start = vtu.find ('>', begin) + 1;
    const std::size_t   end   = vtu.find ("</DataArray>", start);
    std::istringstream  in (vtu.substr (start, end - start));
    std::vector<double> v;
    double              x;
    while (in >> x)
      v.push_back (x);
    return v;
  }

  /// The timestep attributes and files of a PVD record.
  std::vector<std::pair<double, std::string>>
  records_of (const std::string &pvd)
  {
    const std::string text = text_of (pvd);
    const std::regex  entry ("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
    std::vector<std::pair<double, std::string>> r;
    for (std::sregex_iterator m (text.begin (), text.end (), entry), end;
         m != end;
         ++m)
      r.emplace_back (std::stod ((*m)[1]), (*m)[2]);
    return r;
  }

  void
  write_plate (const std::string &file)
  {
    // The plane x = 0.25 m, y in [-0.125, 0.125], z in [0.0625, 0.25]:
    // exact in float32.
    std::FILE *out = std::fopen (file.c_str (), "w");
    AssertThrow (out != nullptr, dealii::ExcMessage ("cannot write " + file));
    std::fprintf (out,
                  "solid plate\n"
                  "facet normal -1 0 0\nouter loop\n"
                  "vertex 0.25 -0.125 0.0625\nvertex 0.25 0.125 0.0625\n"
                  "vertex 0.25 0.125 0.25\nendloop\nendfacet\n"
                  "facet normal -1 0 0\nouter loop\n"
                  "vertex 0.25 -0.125 0.0625\nvertex 0.25 0.125 0.25\n"
                  "vertex 0.25 -0.125 0.25\nendloop\nendfacet\n"
                  "endsolid plate\n");
    std::fclose (out);
  }
} // namespace

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &, const std::string &output, testing::Checker &check)
    {
      std::filesystem::create_directories (output);
      const std::string out = std::filesystem::absolute (output).string ();
      const std::string scene =
        std::string (DEMFE_TEST_SCENES) + "/force_chain_3d.prm";
      write_plate (out + "/plate.stl");
      const double k_n = 1e6, mu = 0.3, R = 0.01;

      const testing::Overrides o = {
        {"Walls/Surface 0/File", out + "/plate.stl"},
        {"Output/Directory", out + "/on"},
        {"Output/Progress interval", "0"}};
      dem::Simulation<3> simulation (dem::read_scene_parameters<3> (scene, o));
      std::vector<dem::ContactRecord<3>> model;
      simulation.after_forces = [&] (unsigned long, double)
      {
        model = simulation.contact_model ().contact_records ();
        return true;
      };
      const nlohmann::json s = simulation.run ();
      const auto          &x = simulation.particle_data ().position;

      const auto particles  = records_of (out + "/on/particles.pvd");
      const auto contacts   = records_of (out + "/on/contacts.pvd");
      bool       same_times = particles.size () == contacts.size ();
      for (unsigned int k = 0; same_times && k < particles.size (); ++k)
        same_times = particles[k].first == contacts[k].first;
      check.is_true ("contacts.pvd has the " +
                       std::to_string (particles.size ()) +
                       " times of particles.pvd",
                     particles.size () > 5 && same_times);
      const std::string vtu = text_of (out + "/on/" + contacts.back ().second);

      const unsigned int n_contacts =
        s["final_contacts"]["particle_particle"].get<unsigned int> () +
        s["final_contacts"]["particle_wall"].get<unsigned int> () +
        s["final_contacts"]["particle_surface"].get<unsigned int> ();
      const std::vector<double> kind = array_of (vtu, "kind");
      check.absolute (
        "line cells vs contacts in the summary", kind.size (), n_contacts, 0.);
      check.is_true ("one pair, one wall, one surface contact, in this order",
                     kind == std::vector<double>{0., 1., 2.} &&
                       model.size () == 3);
      if (kind.size () != 3 || model.size () != 3)
        return;
      const std::vector<double> fn = array_of (vtu, "normal_force");
      const std::vector<double> ft = array_of (vtu, "tangential_force");
      const std::vector<double> ft_norm =
        array_of (vtu, "tangential_force_magnitude");
      const std::vector<double> h      = array_of (vtu, "overlap");
      const std::vector<double> points = array_of (vtu, "points");

      // From the final positions: overlap, the line's ends, the slip
      // direction of i (F_t on i opposes it) and n_ij.
      using Vector = dealii::Tensor<1, 3>;
      struct Expected
      {
        std::string      what;
        double           overlap;
        dealii::Point<3> start, end;
        Vector           slip, normal;
      };
      const Vector e_x ({1., 0., 0.}), e_y ({0., 1., 0.}), e_z ({0., 0., 1.});
      const Vector d01                     = x[1] - x[0];
      const std::vector<Expected> expected = {
        {"pair 0-1", 2. * R - d01.norm (), x[0], x[1], e_x, d01 / d01.norm ()},
        {"particle 2 on the plane",
         R - x[2][2],
         x[2],
         dealii::Point<3> (x[2][0], x[2][1], 0.),
         e_x,
         -e_z},
        {"particle 3 on the STL plate",
         R - (0.25 - x[3][0]),
         x[3],
         dealii::Point<3> (0.25, x[3][1], x[3][2]),
         e_y,
         e_x}};
      double to_model = 0., to_points = 0.;
      for (unsigned int c = 0; c < 3; ++c)
      {
        const Expected &e = expected[c];
        const Vector    f_t ({ft[3 * c], ft[3 * c + 1], ft[3 * c + 2]});
        const dem::ContactRecord<3> &m = model[c];
        to_model                       = std::max (
          {to_model,
                                 std::abs (fn[c] - m.normal_force) / std::abs (m.normal_force),
                                 (f_t - m.tangential_force).norm () / m.tangential_force.norm (),
                                 std::abs (h[c] - m.overlap) / m.overlap});
        for (unsigned int d = 0; d < 3; ++d)
          to_points = std::max ({to_points,
                                 std::abs (points[6 * c + d] - e.start[d]),
                                 std::abs (points[6 * c + 3 + d] - e.end[d])});
        check.relative (
          e.what + ": F_n vs k_n h", fn[c], k_n * e.overlap, 1e-9);
        check.absolute (e.what + ": overlap [m]", h[c], e.overlap, 1e-16);
        check.relative (e.what + ": |F_t| vs mu F_n (sliding)",
                        ft_norm[c],
                        mu * fn[c],
                        1e-12);
        check.relative (
          e.what + ": F_t opposes the slip", -(f_t * e.slip), ft_norm[c], 1e-9);
        check.at_most (e.what + ": |F_t . n| / |F_t|",
                       std::abs (f_t * e.normal) / ft_norm[c],
                       1e-12);
      }
      check.at_most ("VTU values vs the contact model's records (relative)",
                     to_model,
                     1e-15);
      check.at_most (
        "line ends vs centres and contact points [m]", to_points, 1e-16);

      testing::Overrides off = o;
      off.emplace_back ("Output/Contact network", "false");
      off.emplace_back ("Output/Directory", out + "/off");
      dem::Simulation<3> (dem::read_scene_parameters<3> (scene, off)).run ();
      check.is_true ("switched off: no contacts.pvd",
                     std::filesystem::exists (out + "/off/particles.pvd") &&
                       !std::filesystem::exists (out + "/off/contacts.pvd"));
    });
}
