#!/usr/bin/env python3
"""Critical step of central difference with Rayleigh damping C = alpha M +
beta K: dt_c = (2 / omega)(sqrt(1 + xi^2) - xi), xi = alpha / (2 omega) +
beta omega / 2, omega = 2 / dt_c(undamped). Runs demfe-fem on the bar of
fem_bar_vibration.prm undamped and with three damping levels (up to beta =
1e6, where the textbook form cancels to 0 in double precision) and checks the
reported critical step against the formula evaluated in 50-digit decimal
arithmetic; each damped run must complete with finite energies.

  check_rayleigh_step.py <demfe-fem> <fem_bar_vibration.prm> <work dir>
"""

import decimal
import json
import math
import os
import subprocess
import sys

TOLERANCE = 1e-12

exe, base_prm, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
base = open(base_prm).read()


def run(name, alpha, beta):
    """Run the bar for 1e-8 s with the given damping; its summary."""
    prm = os.path.join(work, name + ".prm")
    out = os.path.join(work, name)
    with open(prm, "w") as f:
        f.write(base)
        f.write("subsection Material\n"
                f"  set Rayleigh mass coefficient      = {alpha}\n"
                f"  set Rayleigh stiffness coefficient = {beta}\n"
                "end\n"
                "subsection Time\n  set End time = 1e-8\nend\n"
                f"subsection Output\n  set Directory = {out}\n"
                "  set VTU = false\nend\n")
    result = subprocess.run([exe, prm], capture_output=True, text=True)
    if result.returncode != 0:
        print(result.stdout, result.stderr)
        print(f"FAIL {name}: exit code {result.returncode}")
        sys.exit(1)
    return json.load(open(os.path.join(out, "summary.json")))


decimal.getcontext().prec = 50
undamped = run("undamped", 0, 0)
omega = decimal.Decimal(2) / decimal.Decimal(undamped["critical_time_step"])
failed = False
for name, alpha, beta in [("mass", 10, 0), ("stiffness", 0, 1e-3),
                          ("stiff_1e6", 0, 1e6)]:
    summary = run(name, alpha, beta)
    xi = (decimal.Decimal(alpha) / (2 * omega) +
          decimal.Decimal(beta) * omega / 2)
    expected = float(2 / omega * ((1 + xi * xi).sqrt() - xi))
    computed = summary["critical_time_step"]
    error = abs(computed - expected) / expected
    ok = error <= TOLERANCE
    energies = [summary["energy"][k] for k in ("kinetic", "strain",
                                               "damping_dissipated")]
    ok = ok and all(math.isfinite(e) for e in energies)
    ok = ok and summary["time_step"] <= computed
    print(f"{'PASS' if ok else 'FAIL'} {name} (alpha {alpha}, beta {beta}, "
          f"xi {float(xi):.6g}): critical step {computed:.15g}, "
          f"formula {expected:.15g}, rel. error {error:.2e} "
          f"(tolerance {TOLERANCE}), {summary['steps']} steps")
    failed = failed or not ok
sys.exit(1 if failed else 0)
