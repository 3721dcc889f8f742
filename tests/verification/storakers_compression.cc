// Chapter section 4.4: displacement-controlled compression of two equal
// spheres (R = 10 mm, E = 200 GPa, nu = 0.3) to h = 0.1 mm and back, with
// Storakers' plastic loading and Hertzian unloading, for m = 0, 0.05, 0.1,
// 0.2 and sigma_0 from the chapter's rule (curves through (sigma_Y/E,
// sigma_Y), sigma_Y = 200 MPa): on loading F(h) follows eq. 84, on
// unloading eq. 88 from the residual overlap h0, to 1e-6 relative (of
// F_max on unloading). The chapter's printed sigma_0 (800, 1480, 1375,
// 2363 MPa) put the plastic curve above the Hertz curve over the loading
// range (eq. 88 would give h0 < 0): those runs are refused before they start.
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
      const std::string scene = prm + "/compression_storakers.prm";
      const double      E = 200e9, nu = 0.3, sigma_Y = 200e6, r_star = 0.005;
      const double      e_star = E / (2. * (1. - nu * nu));
      const double      K      = 4. / 3. * e_star * std::sqrt (r_star);
      const std::vector<std::pair<double, double>> chapter = {
        {0., 800e6}, {0.05, 1480e6}, {0.1, 1375e6}, {0.2, 2363e6}};
      for (const auto &[m, sigma_0_chapter] : chapter)
      {
        const std::string tag     = "m = " + core::format_number (m) + ": ";
        const double      sigma_0 = sigma_Y * std::pow (E / sigma_Y, m);
        const double      c2      = 1.43 * std::exp (-0.97 * m); // eq. 85
        const auto        eq_84   = [&] (const double h)
        {
          return std::pow (2., 1. - m / 2.) * std::pow (3., 1. - m) * M_PI *
                 std::pow (c2, 1. + m / 2.) * sigma_0 *
                 std::pow (r_star, 1. - m / 2.) * std::pow (h, 1. + m / 2.);
        };
        const std::string    dir = out + "/m_" + core::format_number (m);
        const nlohmann::json s   = testing::run_scene<3> (
          scene,
          dir,
          {{"Contact law/Hardening exponent", core::format_number (m)},
             {"Output/History interval", "1"}});
        const auto   history = testing::read_history (dir + "/history.csv");
        const double h_max =
          s["contacts"]["c0_1"]["max_overlap"].get<double> ();
        const double f_max         = eq_84 (h_max);
        const double h_0           = h_max - std::pow (f_max / K, 2. / 3.);
        double       loading_error = 0., unloading_error = 0., below_h0 = 0.;
        unsigned int n_loading = 0, n_unloading = 0, n_apart = 0;
        for (std::size_t r = 0; r < history.at ("time").size (); ++r)
        {
          const double h = -history.at ("c0_1_gap")[r];
          const double f = -history.at ("c0_1_fn_elastic")[r];
          if (h <= 0.)
            continue;
          if (history.at ("time")[r] <= 1e-3)
          {
            loading_error =
              std::max (loading_error, std::abs (f / eq_84 (h) - 1.));
            ++n_loading;
          }
          else if (h > h_0)
          {
            const double hertz = K * std::pow (h - h_0, 1.5); // eq. 88
            unloading_error =
              std::max (unloading_error, std::abs (f - hertz) / f_max);
            ++n_unloading;
          }
          else
          {
            below_h0 = std::max (below_h0, std::abs (f));
            ++n_apart;
          }
        }
        check.is_true (tag + "loading, unloading and apart rows present (" +
                         std::to_string (n_loading) + ", " +
                         std::to_string (n_unloading) + ", " +
                         std::to_string (n_apart) + ")",
                       n_loading > 100 && n_unloading > 100 && n_apart > 10);
        check.at_most (
          tag + "loading: max |F / F_eq84 - 1|", loading_error, 1e-6);
        check.at_most (
          tag + "unloading: max |F - F_eq88| / F_max", unloading_error, 1e-6);
        check.absolute (
          tag + "no force below the residual overlap", below_h0, 0., 0.);
        check.is_true (
          tag + "residual overlap h0 = " + core::format_number (h_0) + " m > 0",
          h_0 > 0.);

        bool        refused = false;
        std::string message;
        try
        {
          dem::Simulation<3> simulation (dem::read_scene_parameters<3> (
            scene,
            {{"Contact law/Hardening exponent", core::format_number (m)},
             {"Contact law/Hollomon constant",
              core::format_number (sigma_0_chapter)},
             {"Output/Directory", dir + "_chapter_sigma_0"}}));
        }
        catch (const std::exception &exc)
        {
          message = core::message_of (exc);
          refused =
            message.find ("negative residual overlap") != std::string::npos;
        }
        check.is_true (
          tag + "chapter's sigma_0 = " + core::format_number (sigma_0_chapter) +
            " Pa refused before the run: " + message,
          refused);
      }
    });
}
