// Threads of the pair loop (issue 4): the settling bed of
// restart_settling_bed.prm, run to 0.12 s so that it has settled (150
// polydisperse spheres, Hertz with Hunt-Crossley damping, Mindlin friction
// with history, rolling resistance, a five-wall box), runs with 1, 2 and 3
// threads. The threaded pair loop adds its forces in the serial (i, j)
// order, so the final positions, half-step velocities, angular velocities,
// forces and torques must be identical bit for bit, and so must the energy
// balance (JSON doubles round-trip exactly); the runs with more than one
// thread must have used the threaded loop at every step. The same for the
// fully periodic gas of periodic_gas.prm (pairs through minimum images) and
// for the spinning drum of rotating_drum.prm (a turning cylinder wall and
// two planes in the threaded wall pass, the force on each wall compared),
// and for the pour into the STL funnel of pour_hopper.prm (the surface
// contacts searched in parallel blocks of particles), and for a bed on an
// STL floor (surface_bed_3d.prm), whose surface contacts are evaluated in
// chunks of whole particles on the threads.
// On one thread the bed with the energy balance off takes the plain loop
// (ContactLoop::compute_pairs<true>, no observers), with it on the general
// one: the two must give the same bits too; so must the drum, whose walls
// the plain loop evaluates after each batch of pairs, and a drum whose walls
// are of a second material (each contact's law from the table).
// Between threaded steps the chunks keep the contacts they found: a
// two-thread bed that records the contact network every 500 steps (those
// steps take the general loop) and a two-thread restart from a checkpoint
// written by a threaded step must both end bitwise as one thread.
#include "../test_tools.h"

using namespace demfe;

namespace
{
  using State = testing::FinalState;

  State
  run (const std::string &prm,
       const std::string &out,
       const unsigned int threads,
       const bool         energy,
       testing::Overrides o = {{"Time/End time", "0.12"}})
  {
    o.insert (
      o.end (),
      {{"Parallel/Threads", std::to_string (threads)},
       {"Output/Energy balance", energy ? "true" : "false"},
       {"Output/Directory", out + "/threads_" + std::to_string (threads)},
       {"Output/Progress interval", "0"}});
    const State s = testing::run_to_final_state (prm, o);
    std::cout << "  " << threads << " thread(s), energy balance "
              << (energy ? "on" : "off") << ": " << s.summary["steps"]
              << " steps, " << s.summary["threaded_pair_steps"]
              << " threaded, wall time " << s.summary["wall_time"] << " s"
              << std::endl;
    return s;
  }

} // namespace

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &prm_dir,
        const std::string &out,
        testing::Checker  &check)
    {
      const std::string prm = prm_dir + "/restart_settling_bed.prm";
      State             observed, plain;
      for (const bool energy : {true, false})
      {
        const std::string tag = energy ? "energy on" : "energy off";
        const State       one = run (prm, out, 1, energy);
        if (energy)
          observed = one;
        else
        {
          plain = one;
          check.is_true (
            "one thread, energy balance off (plain loop) and on (general "
            "loop): positions, velocities, angular velocities, forces and "
            "torques bitwise",
            testing::same_motion (observed, one));
        }
        const auto steps = one.summary["steps"].get<unsigned long> ();
        check.is_true (tag + ": one thread never uses the threaded loop",
                       one.summary["threaded_pair_steps"] == 0);
        check.is_true (tag + ": the bed has contacts at the end",
                       one.summary["final_contacts"]["particle_particle"] >
                         100);
        for (const unsigned int threads : {2u, 3u})
        {
          const State       many = run (prm, out, threads, energy);
          const std::string what =
            tag + ", " + std::to_string (threads) + " threads: ";
          check.is_true (what + "the threaded loop ran at every step",
                         many.summary["threaded_pair_steps"] == steps + 1);
          check.is_true (what + "positions bitwise as with one thread",
                         testing::same_bits (one.position, many.position));
          check.is_true (what + "velocities bitwise",
                         testing::same_bits (one.velocity, many.velocity));
          check.is_true (
            what + "angular velocities bitwise",
            testing::same_bits (one.angular_velocity, many.angular_velocity));
          check.is_true (what + "forces bitwise",
                         testing::same_bits (one.force, many.force));
          check.is_true (what + "torques bitwise",
                         testing::same_bits (one.torque, many.torque));
          if (energy)
            check.is_true (what + "energy balance identical",
                           one.summary["energy"] == many.summary["energy"]);
        }
      }
      // Between threaded steps each chunk keeps the contacts it found
      // (ContactLoop::join_chunk_contacts): the steps that record the
      // contact network (general loop) and a checkpoint must read them all.
      {
        const unsigned long steps    = plain.summary["steps"];
        const State         network  = run (prm,
                                   out + "/network",
                                   2,
                                   false,
                                   {{"Time/End time", "0.12"},
                                             {"Output/Snapshot interval", "500"},
                                             {"Output/Contact network", "true"}});
        const unsigned long threaded = network.summary["threaded_pair_steps"];
        check.is_true ("bed, 2 threads, contact network every 500 steps: " +
                         std::to_string (threaded) + " of " +
                         std::to_string (steps + 1) +
                         " steps threaded; motion bitwise that of one thread",
                       threaded > 0 && threaded < steps + 1 &&
                         testing::same_motion (plain, network));
        const std::string half = out + "/threaded_half";
        const State       first_half =
          run (prm,
               half,
               2,
               false,
               {{"Time/End time", "0.06"},
                {"Output/Checkpoint interval", std::to_string (steps / 6)}});
        check.is_true ("bed, 2 threads: the run to the checkpoint at step " +
                         std::to_string (steps / 2) + " is threaded throughout",
                       first_half.summary["threaded_pair_steps"] ==
                         first_half.summary["steps"].get<unsigned long> () + 1);
        const State restarted =
          run (prm,
               out + "/threaded_restarted",
               2,
               false,
               {{"Time/End time", "0.12"},
                {"Restart/File", half + "/threads_2/checkpoint.bin"}});
        check.is_true ("bed, 2 threads: restarted from that checkpoint, "
                       "motion bitwise that of one thread uninterrupted",
                       testing::same_motion (plain, restarted));
      }

      // Pairs across the faces of a fully periodic box (periodic_gas.prm).
      const State one  = run (prm_dir + "/periodic_gas.prm", out, 1, true, {});
      const State many = run (prm_dir + "/periodic_gas.prm", out, 2, true, {});
      check.is_true ("periodic gas, 2 threads: threaded at every step",
                     many.summary["threaded_pair_steps"] ==
                       one.summary["steps"].get<unsigned long> () + 1);
      check.is_true ("periodic gas, 2 threads: positions, velocities, angular "
                     "velocities, forces and torques bitwise, energy balance "
                     "identical",
                     testing::same_motion (one, many) &&
                       one.summary["energy"] == many.summary["energy"]);

      // Moving walls: the drum spins up over its first 0.2 s.
      const testing::Overrides drum_time{{"Time/End time", "0.25"}};
      const State              drum =
        run (prm_dir + "/rotating_drum.prm", out, 1, true, drum_time);
      const State drum2 =
        run (prm_dir + "/rotating_drum.prm", out, 2, true, drum_time);
      check.is_true ("drum: the beads touch the walls at the end",
                     drum.summary["final_contacts"]["particle_wall"] > 20);
      check.is_true ("drum, 2 threads: threaded at every step",
                     drum2.summary["threaded_pair_steps"] ==
                       drum.summary["steps"].get<unsigned long> () + 1);
      check.is_true ("drum, 2 threads: positions, velocities, angular "
                     "velocities, forces, torques and the forces on the "
                     "walls bitwise, energy balance identical",
                     testing::same_motion (drum, drum2) &&
                       drum.summary["walls"] == drum2.summary["walls"] &&
                       drum.summary["energy"] == drum2.summary["energy"]);

      // A copy of the drum whose walls are of a second material: the batch
      // loops take each contact's law from the table (evaluate_batch<false>).
      const std::string two =
        std::string (DEMFE_TEST_SCENES) + "/drum_two_materials_3d.prm";
      const State general = run (two, out, 1, true, drum_time);
      check.is_true ("two-material drum: the beads touch the walls at the "
                     "end, whose material changed the forces on them",
                     general.summary["final_contacts"]["particle_wall"] > 20 &&
                       general.summary["walls"] != drum.summary["walls"]);

      // Without the energy balance a drum's pairs are batched and its wall
      // contacts (the turning cylinder from inside, two planes) are
      // evaluated by add_walls: on one thread after each batch of pairs, on
      // two and three (four and six chunks) in the second pass. With it,
      // both go one by one in the general loop.
      const std::vector<std::pair<std::string, const State *>> drums{
        {prm_dir + "/rotating_drum.prm", &drum}, {two, &general}};
      for (const auto &[scene, reference] : drums)
        for (const unsigned int threads : {1u, 2u, 3u})
        {
          const State plain = run (scene, out, threads, false, drum_time);
          check.is_true (
            (reference == &drum ? "drum, " : "two-material drum, ") +
              std::to_string (threads) +
              " thread(s), energy balance off (plain loop): positions, "
              "velocities, angular velocities, forces, torques and the forces "
              "on the walls bitwise those of one thread with it on",
            testing::same_motion (*reference, plain) &&
              reference->summary["walls"] == plain.summary["walls"]);
        }

      // STL surfaces: the funnel of pour_hopper.prm, whose contacts are
      // searched in blocks of particles on the threads.
      const testing::Overrides pour_time{{"Time/End time", "0.15"},
                                         {"Output/Snapshot interval", "0"}};
      const State              hopper =
        run (prm_dir + "/pour_hopper.prm", out, 1, true, pour_time);
      const State hopper2 =
        run (prm_dir + "/pour_hopper.prm", out, 2, true, pour_time);
      check.is_true (
        "hopper: " +
          hopper.summary["final_contacts"]["particle_surface"].dump () +
          " sphere-funnel contacts at the end (> 50)",
        hopper.summary["final_contacts"]["particle_surface"] > 50);
      check.is_true ("hopper, 2 threads: positions, velocities, angular "
                     "velocities, forces and torques bitwise, energy balance "
                     "identical",
                     testing::same_motion (hopper, hopper2) &&
                       hopper.summary["energy"] == hopper2.summary["energy"]);

      // A bed on a flat STL floor of 128 facets: enough surface contacts
      // for their evaluation to run on the threads too.
      const std::string bed_on_stl =
        std::string (DEMFE_TEST_SCENES) + "/surface_bed_3d.prm";
      const State bed1 = run (bed_on_stl, out + "/surface_bed", 1, true, {});
      const State bed2 = run (bed_on_stl, out + "/surface_bed", 2, true, {});
      const unsigned long on_floor =
        bed1.summary["final_contacts"]["particle_surface"];
      check.is_true ("surface bed: " + std::to_string (on_floor) +
                       " sphere-floor contacts at the end (>= 256, where "
                       "threads take them)",
                     on_floor >= 256);
      check.is_true ("surface bed: surface contacts on the threads in " +
                       bed2.summary["threaded_surface_steps"].dump () + " of " +
                       bed2.summary["steps"].dump () +
                       " steps with 2 threads, none with 1",
                     bed2.summary["threaded_surface_steps"] > 0 &&
                       bed1.summary["threaded_surface_steps"] == 0);
      check.is_true ("surface bed, 2 threads: positions, velocities, angular "
                     "velocities, forces and torques bitwise, energy balance "
                     "identical",
                     testing::same_motion (bed1, bed2) &&
                       bed1.summary["energy"] == bed2.summary["energy"]);
    });
}
