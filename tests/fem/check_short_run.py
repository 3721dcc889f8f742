#!/usr/bin/env python3
"""A run shorter than 1e-9 of its time step takes one step of the end time.

  check_short_run.py <demfe-fem> <parameter_files dir> <work dir>

fem_heat_decay.prm (theta scheme) and fem_bar_vibration.prm (explicit
elastodynamics) with End time = 1e-12 s: each must exit 0 with steps = 1
and time_step = 1e-12 s. Before 2026-12-15 the step count was 0, the step
end / 0 = inf, summary.json said "time_step": null, and exit code 0.
"""
import json
import os
import subprocess
import sys

exe, prm_dir, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
os.makedirs(work, exist_ok=True)
failed = False
for name, extra in [("fem_heat_decay", "  set Time step = 0.005\n"),
                    ("fem_bar_vibration", "")]:
    prm = os.path.join(work, name + ".prm")
    out = os.path.join(work, name)
    with open(prm, "w") as f:
        f.write("include %s/%s.prm\nsubsection Time\n  set End time = 1e-12\n"
                "%send\nsubsection Output\n  set Directory = %s\n"
                "  set VTU = false\nend\n" % (prm_dir, name, extra, out))
    result = subprocess.run([exe, prm], capture_output=True, text=True,
                            timeout=120)
    text = open(os.path.join(out, "summary.json")).read() \
        if result.returncode == 0 else ""
    summary = json.loads(text) if text else {}
    ok = (result.returncode == 0 and summary.get("steps") == 1 and
          abs(summary.get("time_step", 0) - 1e-12) <= 1e-27 and
          "null" not in text)
    print("%s %s: exit code %d, steps %s, time_step %s" %
          ("PASS" if ok else "FAIL", name, result.returncode,
           summary.get("steps"), summary.get("time_step")))
    if not ok:
        print(result.stdout[-1500:], result.stderr[-1500:])
    failed = failed or not ok
sys.exit(1 if failed else 0)
