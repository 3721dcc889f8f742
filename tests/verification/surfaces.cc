// Walls made of facets (doc/walls.md), against analytic values and the
// plane wall:
//  - a ball resting under gravity on a flat triangle mesh (STL) carries its
//    weight m g with the overlap m g / k_n, like on a plane (rel. 1e-9), with
//    exactly one contact also over a shared edge and over a vertex where six
//    triangles meet; the ASCII and the binary STL give identical results;
//  - a ball launched sliding across facet edges: velocity, angular velocity
//    and force histories equal the plane wall's to round-off (no jump at the
//    edges) and it ends rolling at 5/7 v0;
//  - V-groove (2D polyline, 3D STL) with faces rising at beta: two contacts,
//    each pushing with m g / (2 cos beta); a convex ridge: one contact;
//  - a surface moving at constant velocity hits a ball: the energy balance
//    closes to round-off and the ball leaves at (1 + e) V;
//  - a ball on a surface at 300 K cools like eq. 127 predicts, and the heat
//    take_surface_heat() hands out is the heat the ball lost.
#include "../test_tools.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>

using namespace demfe;

namespace
{
  using Triangle = std::array<std::array<float, 3>, 3>;

  void
  write_ascii_stl (const std::string &file, const std::vector<Triangle> &t)
  {
    std::FILE *out = std::fopen (file.c_str (), "w");
    AssertThrow (out != nullptr, dealii::ExcMessage ("cannot write " + file));
    std::fprintf (out, "solid test\n");
    for (const Triangle &v : t)
    {
      std::fprintf (out, "facet normal 0 0 0\nouter loop\n");
      for (const auto &x : v)
        std::fprintf (out, "vertex %.9g %.9g %.9g\n", x[0], x[1], x[2]);
      std::fprintf (out, "endloop\nendfacet\n");
    }
    std::fprintf (out, "endsolid test\n");
    std::fclose (out);
  }

  void
  write_binary_stl (const std::string &file, const std::vector<Triangle> &t)
  {
    std::ofstream out (file, std::ios::binary);
    const char    header[80] = "binary STL of the surfaces test";
    out.write (header, 80);
    const std::uint32_t n = t.size ();
    out.write (reinterpret_cast<const char *> (&n), 4);
    const float         normal[3] = {0.f, 0.f, 0.f};
    const std::uint16_t attribute = 0;
    for (const Triangle &v : t)
    {
      out.write (reinterpret_cast<const char *> (normal), 12);
      for (const auto &x : v)
        out.write (reinterpret_cast<const char *> (x.data ()), 12);
      out.write (reinterpret_cast<const char *> (&attribute), 2);
    }
  }

  /// nx x ny squares of side a centred at the origin in z = height(x), each
  /// split along the diagonal of increasing x and y: interior vertices are
  /// shared by six triangles.
  template <typename Height>
  std::vector<Triangle>
  grid (const int nx, const int ny, const float a, const Height &height)
  {
    std::vector<Triangle> t;
    const auto            p = [&] (const int i, const int j)
    {
      const float x = (i - nx / 2) * a, y = (j - ny / 2) * a;
      return std::array<float, 3>{{x, y, height (x)}};
    };
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
      {
        t.push_back ({{p (i, j), p (i + 1, j), p (i + 1, j + 1)}});
        t.push_back ({{p (i, j), p (i + 1, j + 1), p (i, j + 1)}});
      }
    return t;
  }

  /// Run @p prm with @p after as the after_forces hook.
  template <int dim>
  nlohmann::json
  run (const std::string &prm,
       const std::string &out,
       testing::Overrides overrides,
       const std::function<bool (dem::Simulation<dim> &, unsigned long)>
         &after = {})
  {
    overrides.insert (overrides.begin (), {"Output/Snapshot interval", "0"});
    overrides.emplace_back ("Output/Directory", out);
    overrides.emplace_back ("Output/Progress interval", "0");
    dem::Simulation<dim> simulation (
      dem::read_scene_parameters<dim> (prm, overrides));
    if (after)
      simulation.after_forces = [&] (const unsigned long step, double)
      { return after (simulation, step); };
    const nlohmann::json s = simulation.run ();
    std::cout << "  run " << prm << " -> " << out << ": " << s["steps"]
              << " steps, wall time " << s["wall_time"] << " s" << std::endl;
    return s;
  }

  std::string
  point (const double x, const double y, const double z)
  {
    std::ostringstream s;
    s << std::setprecision (17) << x << ", " << y << ", " << z;
    return s.str ();
  }

  double
  max_difference (const std::vector<double> &a, const std::vector<double> &b)
  {
    double d = a.size () == b.size () ? 0. : 1e300;
    for (unsigned int r = 0; r < std::min (a.size (), b.size ()); ++r)
      d = std::max (d, std::abs (a[r] - b[r]));
    return d;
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
      const std::string scenes = DEMFE_TEST_SCENES;
      // STL paths in the overrides are absolute: the prm is elsewhere.
      std::filesystem::create_directories (output);
      const std::string out = std::filesystem::absolute (output).string ();
      const double      R = 0.01, g = 9.81, k_n = 1e6;
      const double      m = 8000. * 4. / 3. * M_PI * R * R * R, weight = m * g;
      const float       a      = 1.f / 128.f; // exact in float and in decimal
      const auto        flat   = grid (16, 4, a, [] (float) { return 0.f; });
      const std::string ascii  = out + "/flat_ascii.stl";
      const std::string binary = out + "/flat_binary.stl";
      write_ascii_stl (ascii, flat);
      write_binary_stl (binary, flat);

      // Counts the surface contacts of every step.
      std::size_t fewest = 1000, most = 0;
      const auto  count = [&] (dem::Simulation<3> &s, unsigned long)
      {
        const std::size_t n = s.contact_model ().surface_contacts ().size ();
        fewest              = std::min (fewest, n);
        most                = std::max (most, n);
        return true;
      };

      // (a) At rest over a facet, an edge, a diagonal and a vertex.
      const std::string rest = scenes + "/surface_rest_3d.prm";
      const std::vector<std::pair<std::string, std::array<double, 2>>> places =
        {{"a facet interior", {{0.7 * a, 0.2 * a}}},
         {"an edge", {{0.5 * a, 0.}}},
         {"a diagonal edge", {{0.5 * a, 0.5 * a}}},
         {"a vertex of six triangles", {{0., 0.}}}};
      for (const auto &[where, xy] : places)
      {
        // Half the static overlap: in contact from step 0 on, then settling.
        const std::string at    = point (xy[0], xy[1], R - 0.5 * weight / k_n);
        const auto        plane = run<3> (rest,
                                   out + "/rest_plane",
                                   {{"Particles/Particle 0/Position", at},
                                           {"Walls/Surface 0/File", ascii},
                                           {"Walls/Surface 0/Offset", "0, 0, -1"}});
        fewest = 1000, most = 0;
        const auto mesh = run<3> (rest,
                                  out + "/rest_mesh",
                                  {{"Particles/Particle 0/Position", at},
                                   {"Walls/Surface 0/File", ascii},
                                   {"Walls/Wall 0/Point", "0, 0, -1"}},
                                  count);
        check.is_true ("rest over " + where + ": one contact in every step",
                       fewest == 1 && most == 1);
        check.relative ("rest over " + where + ": surface force m g [N]",
                        -mesh["surfaces"]["0"]["force"][2].get<double> (),
                        weight,
                        1e-9);
        const double z = mesh["particles"]["0"]["position"][2].get<double> ();
        check.relative ("rest over " + where + ": overlap m g / k_n [m]",
                        R - z,
                        weight / k_n,
                        1e-9);
        check.relative ("rest over " + where + ": overlap as on the plane [m]",
                        R - z,
                        R -
                          plane["particles"]["0"]["position"][2].get<double> (),
                        1e-9);
        if (where == "a vertex of six triangles")
        {
          const auto b = run<3> (rest,
                                 out + "/rest_binary",
                                 {{"Particles/Particle 0/Position", at},
                                  {"Walls/Surface 0/File", binary},
                                  {"Walls/Wall 0/Point", "0, 0, -1"}});
          check.absolute ("binary and ASCII STL: identical height [m]",
                          b["particles"]["0"]["position"][2].get<double> () - z,
                          0.,
                          0.);
          check.absolute ("binary and ASCII STL: identical force [N]",
                          b["surfaces"]["0"]["force"][2].get<double> () -
                            mesh["surfaces"]["0"]["force"][2].get<double> (),
                          0.,
                          0.);
        }
      }

      // (b) Sliding, then rolling, across edges and along an edge line.
      const double v0 = 0.5;
      for (const double y : {0.3 * a, 0.})
      {
        const std::string at    = point (-0.04, y, R - weight / k_n);
        const std::string label = y == 0. ? "along an edge line" : "off edges";
        const testing::Overrides common = {
          {"Particles/Particle 0/Position", at},
          {"Particles/Particle 0/Velocity", "0.5, 0, 0"},
          {"Time/End time", "0.12"},
          {"Walls/Surface 0/File", binary}};
        auto with_plane = common, with_mesh = common;
        with_plane.emplace_back ("Walls/Surface 0/Offset", "0, 0, -1");
        with_mesh.emplace_back ("Walls/Wall 0/Point", "0, 0, -1");
        run<3> (rest, out + "/roll_plane", with_plane);
        fewest = 1000, most = 0;
        const auto mesh = run<3> (rest, out + "/roll_mesh", with_mesh, count);
        check.is_true ("rolling " + label + ": one contact in every step",
                       fewest == 1 && most == 1);
        const auto hp = testing::read_history (out + "/roll_plane/history.csv");
        const auto hm = testing::read_history (out + "/roll_mesh/history.csv");
        double     dv = 0., dw = 0., df = 0.;
        for (const std::string c : {"x", "y", "z"})
        {
          dv = std::max (
            dv, max_difference (hp.at ("p0_v" + c), hm.at ("p0_v" + c)));
          dw = std::max (
            dw, max_difference (hp.at ("p0_w" + c), hm.at ("p0_w" + c)));
          df = std::max (
            df, max_difference (hp.at ("p0_f" + c), hm.at ("p0_f" + c)));
        }
        check.absolute ("rolling " + label +
                          ": velocity history as on the plane / v0",
                        dv / v0,
                        0.,
                        1e-10);
        check.absolute ("rolling " + label +
                          ": angular velocity history as on the plane / (v0/R)",
                        dw * R / v0,
                        0.,
                        1e-10);
        check.absolute ("rolling " + label +
                          ": force history as on the plane / (m g)",
                        df / weight,
                        0.,
                        1e-10);
        check.relative ("rolling " + label + ": final speed 5/7 v0 [m/s]",
                        mesh["particles"]["0"]["velocity"][0].get<double> (),
                        5. / 7. * v0,
                        1e-3);
        check.at_most ("rolling " + label + ": crossed facet edges (x_end > 0)",
                       -mesh["particles"]["0"]["position"][0].get<double> (),
                       0.);
      }

      // (c) V-groove and ridge with faces at beta = 30 degrees.
      const double beta = M_PI / 6.;
      {
        const double        m2 = 8000. * M_PI * R * R; // L = 1 m
        std::vector<double> forces;
        const auto          last_forces =
          [&] (dem::Simulation<2> &s, const unsigned long step)
        {
          if (step == s.n_steps ())
            for (const auto &c : s.contact_model ().surface_contacts ())
              forces.push_back (c.force.norm ());
          return true;
        };
        run<2> (scenes + "/surface_groove_2d.prm",
                out + "/groove_2d",
                {},
                last_forces);
        check.is_true ("2D groove: two contacts", forces.size () == 2);
        for (const double f : forces)
          check.relative ("2D groove: face force m g / (2 cos beta) [N]",
                          f,
                          m2 * g / (2. * std::cos (beta)),
                          1e-6);
        unsigned int ridge = 0;
        const auto   s     = run<2> (
          scenes + "/surface_groove_2d.prm",
          out + "/ridge_2d",
          {{"Walls/Surface 0/Vertices",
                  "-0.05, -0.028867513459481287; 0, 0; 0.05, -0.028867513459481287"},
                 {"Particles/Particle 0/Position", "0, 0.00999"}},
          [&] (dem::Simulation<2> &sim, unsigned long)
          {
            ridge = sim.contact_model ().surface_contacts ().size ();
            return false;
          });
        check.is_true ("2D ridge: one contact", ridge == 1);
        check.is_true ("after_forces = false at step 0: completed at t = 0",
                       s["status"] == "completed" && s["steps"] == 0 &&
                         s["end_time"].get<double> () == 0.);
      }
      for (const bool valley : {true, false})
      {
        const float h = 0.05f * std::tan (beta) * (valley ? 1.f : -1.f);
        const auto  v = grid (
          2, 4, 0.05f, [&] (float x) { return std::abs (x) > 0.f ? h : 0.f; });
        const std::string file = out + (valley ? "/groove.stl" : "/ridge.stl");
        write_binary_stl (file, v);
        std::vector<double> forces;
        const auto last_forces = [&] (dem::Simulation<3> &s, unsigned long)
        {
          forces.clear ();
          for (const auto &c : s.contact_model ().surface_contacts ())
            forces.push_back (c.force.norm ());
          return valley;
        };
        testing::Overrides o = {{"Walls/Surface 0/File", file}};
        if (!valley)
          o.emplace_back ("Particles/Particle 0/Position", "0, 0.003, 0.00999");
        run<3> (scenes + "/surface_groove_3d.prm",
                out + (valley ? "/groove_3d" : "/ridge_3d"),
                o,
                last_forces);
        if (valley)
        {
          check.is_true ("3D groove: two contacts", forces.size () == 2);
          for (const double f : forces)
            check.relative ("3D groove: face force m g / (2 cos beta) [N]",
                            f,
                            weight / (2. * std::cos (beta)),
                            1e-6);
        }
        else
          check.is_true ("3D ridge: one contact", forces.size () == 1);
      }

      // (d) A surface moving at constant velocity hits a ball.
      {
        fewest = 1000, most = 0;
        const auto   s = run<3> (scenes + "/surface_moving_3d.prm",
                               out + "/moving",
                               {{"Walls/Surface 0/File", binary}},
                               count);
        const double e = 0.5, V = 0.5;
        const double energy = 0.5 * m * (1. + e) * (1. + e) * V * V;
        check.is_true ("moving surface: the contact happened", most == 1);
        check.absolute ("moving surface: energy balance after the contact [J]",
                        s["energy"]["energy_balance_error"].get<double> (),
                        0.,
                        1e-12 * energy);
        check.is_true ("moving surface: the surface did work",
                       s["energy"]["work_moving_surfaces"].get<double> () >
                         0.1 * energy);
        check.relative ("moving surface: normal speed (1 + e) V [m/s]",
                        s["particles"]["0"]["velocity"][2].get<double> (),
                        (1. + e) * V,
                        1e-3);
      }

      // (e) Cooling on a surface at 300 K.
      {
        double     given = 0.;
        const auto take  = [&] (dem::Simulation<3> &s, unsigned long)
        {
          for (const dem::SurfaceHeat &h :
               s.thermal_model ()->take_surface_heat ())
            given += h.energy;
          return true;
        };
        fewest = 1000, most = 0;
        const auto   s  = run<3> (scenes + "/surface_cooling_3d.prm",
                               out + "/cooling",
                               {{"Walls/Surface 0/File", binary}},
                               [&] (dem::Simulation<3> &sim, unsigned long n)
                               { return count (sim, n) && take (sim, n); });
        const double mc = m * 500., H = 1., dt = 1e-4, t = 1.;
        const double theta = s["particles"]["0"]["temperature"].get<double> ();
        check.is_true ("cooling: one contact in every step",
                       fewest == 1 && most == 1);
        check.relative ("cooling: forward Euler (1 - H dt / (m c))^n [K]",
                        theta - 300.,
                        100. * std::pow (1. - H * dt / mc, std::round (t / dt)),
                        1e-10);
        check.relative ("cooling: 300 + 100 exp(-H t / (m c)) [K]",
                        theta - 300.,
                        100. * std::exp (-H * t / mc),
                        1e-5);
        check.relative ("cooling: take_surface_heat() = heat lost [J]",
                        given,
                        mc * (400. - theta),
                        1e-12);
        check.relative ("cooling: heat_from_surfaces = - heat lost [J]",
                        -s["thermal"]["heat_from_surfaces"].get<double> (),
                        mc * (400. - theta),
                        1e-12);
        check.absolute ("cooling: heat balance [J]",
                        s["thermal"]["heat_balance_error"].get<double> (),
                        0.,
                        1e-12 * 100. * mc);
      }
    });
}
