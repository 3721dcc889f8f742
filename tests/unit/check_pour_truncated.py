"""A pouring that the end time cuts short is announced, not silent.

  check_pour_truncated.py <demfe-dem> <pour_box.prm> <work dir>

pour_box.prm pours 3000 particles in batches of 500 every 0.025 s, the last
at t = 0.125 s. Ended at t = 0.03 s, the run pours the batches due at 0 and
0.025 s: 1000 particles. The start-up lines must say that the pouring ends
at t = 0.125 s, after the run, and pours at most 1000; summary.json must
hold inserted_particles = 1000 and particles_to_insert = 3000. Before
2026-12-15 the run poured 1000 and said nothing.
"""
import json
import os
import subprocess
import sys

exe, scene, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
os.makedirs(work, exist_ok=True)
prm = os.path.join(work, "pour_truncated.prm")
with open(prm, "w") as f:
    f.write("include %s\nsubsection Time\n  set End time = 0.03\nend\n"
            "subsection Output\n  set Directory = %s/out\n"
            "  set Snapshot interval = 0\nend\n" % (scene, work))
result = subprocess.run([exe, prm], capture_output=True, text=True, timeout=300)
print(result.stdout[-2000:], result.stderr[-2000:])
summary = json.load(open(os.path.join(work, "out", "summary.json")))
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
