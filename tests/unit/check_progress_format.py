"""Progress lines leave the output format alone.

  check_progress_format.py <demfe-dem> <scene prm> <work dir>

The scene runs with a progress line every 1024 steps (Progress interval
1e-9 s). The last line, "done in <wall time> s", must print the wall time of
summary.json with the default 6 significant digits (relative difference
below 5e-6). Before 2026-12-15 the progress line left std::cout at one
digit: "done in 2e+01 s".
"""
import re
import sys

from scene_run import run

exe, scene, work = sys.argv[1], sys.argv[2], sys.argv[3]
result, summary = run(exe, scene, work, "progress", {"Output": {"Progress interval": "1e-9"}})
summary = summary or {"wall_time": float("nan")}
progress = [line for line in result.stdout.splitlines() if line.startswith("  t = ")]
done = re.search(r"done in (\S+) s", result.stdout)
printed = float(done.group(1)) if done else float("nan")
wall = summary["wall_time"]
ok = result.returncode == 0 and len(progress) >= 1 and abs(printed - wall) <= 5e-6 * wall
print("%d progress lines; printed wall time %s s against %r s in summary.json: %s"
      % (len(progress), done.group(1) if done else "?", wall, "PASS" if ok else "FAIL"))
sys.exit(0 if ok else 1)
