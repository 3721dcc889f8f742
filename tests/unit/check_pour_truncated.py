"""A pouring that the end time cuts short is announced, not silent.

  check_pour_truncated.py <demfe-dem> <pour_box.prm> <work dir>

pour_box.prm pours 3000 particles in batches of 500 every 0.025 s, the last
at t = 0.125 s. Ended at t = 0.03 s, the run pours the batches due at 0 and
0.025 s: 1000 particles. The start-up lines must say that the pouring ends
at t = 0.125 s, after the run, and pours at most 1000; summary.json must
hold inserted_particles = 1000 and particles_to_insert = 3000. Before
2026-12-15 the run poured 1000 and said nothing.
"""
import sys

from scene_run import run

exe, scene, work = sys.argv[1], sys.argv[2], sys.argv[3]
result, summary = run(exe, scene, work, "pour_truncated",
                      {"Time": {"End time": "0.03"}, "Output": {"Snapshot interval": "0"}})
summary = summary or {}
interval, batch, total, end = 0.025, 500, 3000, 0.03
expected = min(total, (int(end / interval) + 1) * batch)
checks = [
    ("exit code 0", result.returncode == 0),
    ("note names the last batch time 0.125 s",
     "ends at t = 0.125 s, after the end of the run" in result.stdout),
    ("note names the count %d" % expected,
     "pours at most %d of them" % expected in result.stdout),
    ("inserted_particles = %d" % expected,
     summary.get("inserted_particles") == expected),
    ("particles_to_insert = %d" % total,
     summary.get("particles_to_insert") == total),
]
for name, ok in checks:
    print(("PASS " if ok else "FAIL ") + name)
sys.exit(0 if all(ok for _, ok in checks) else 1)
