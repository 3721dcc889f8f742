"""summary.json times the setup apart from the steps.

  check_run_timers.py <demfe-dem> <scene prm> <work dir>

The rate of a run (particle_steps_per_second) is its particle-steps over
the wall time of the steps alone, as LIGGGHTS's "Loop time" is: the setup
before the first step (the first contact detection and forces) is
setup_wall_time, not part of stepping_wall_time. The scene keeps its
number of particles, so the rate must be N x steps / stepping_wall_time
(relative difference below 1e-9), both times positive, and the two
together no longer than the run's wall_time. Before 2026-12-17 the
stepping time included the setup (and summary.json had no
setup_wall_time). A stepping time that counted the setup in again would
exceed wall_time here, since this scene's setup (the insertion of 400
discs and their first contacts: 4.7 ms measured) outlasts all that the run
does before it (0.3 ms).
"""
import sys

from scene_run import run

exe, scene, work = sys.argv[1], sys.argv[2], sys.argv[3]
result, s = run(exe, scene, work, "timers",
                {"Time": {"End time": "0.01"}, "Output": {"Progress interval": "0"}})
if result.returncode != 0 or s is None:
    print("demfe-dem exited with %d: FAIL" % result.returncode)
    sys.exit(1)
n, steps = s["number_of_particles"], s["steps"]
setup, stepping, wall = s["setup_wall_time"], s["stepping_wall_time"], s["wall_time"]
rate = s["particle_steps_per_second"]
expected = n * steps / stepping
checks = [
    ("run completed", s["status"] == "completed"),
    ("setup_wall_time %r s > 0" % setup, setup > 0),
    ("stepping_wall_time %r s > 0" % stepping, stepping > 0),
    ("setup + stepping %r s <= wall_time %r s" % (setup + stepping, wall),
     setup + stepping <= wall * (1 + 1e-12)),
    ("rate %r = N x steps / stepping_wall_time = %d x %d / %r = %r"
     % (rate, n, steps, stepping, expected),
     abs(rate - expected) <= 1e-9 * expected),
]
for what, ok in checks:
    print("%s: %s" % (what, "PASS" if ok else "FAIL"))
sys.exit(0 if all(ok for _, ok in checks) else 1)
