#!/usr/bin/env python3
"""Critical step of a damped linear contact, dt = (2 / omega_n)(sqrt(1 +
zeta^2) - zeta) (eqs. 14-16, 59), omega_n = sqrt(k_n / m*), for damping
ratios from 0.5 to 1e200. collision_linear.prm with a given k_n = 1e6 N/m,
no tangential law and the spheres at rest (they never touch): the normal
limit is the only one. The reported critical step must equal the formula in
500-digit arithmetic. Before
2026-12-15 the textbook form cancelled to 0 from zeta = 1e8 on (the run was
refused for "inf steps of 0 s") and zeta^2 overflowed from 1.3e154 on (the
normal limit became inf, the tangential one ruled, the run blew up).

  check_damping_ratio_step.py <demfe-dem> <collision_linear.prm> <work dir>
"""
import decimal
import json
import math
import os
import subprocess
import sys

TOLERANCE = 1e-12
exe, scene, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
os.makedirs(work, exist_ok=True)
# sqrt(1 + zeta^2) - zeta ~ 1/(2 zeta) cancels 2 log10(zeta) digits.
decimal.getcontext().prec = 500
D = decimal.Decimal
k_n, rho, radius = D(10) ** 6, D(8000), D("0.01")
mass = rho * 4 * D("3.14159265358979323846264338327950288419716939937510") \
    * radius ** 3 / 3
omega = (k_n / (mass / 2)).sqrt()
failed = False
for zeta in ["0.5", "1e8", "1e200"]:
    z = D(zeta)
    expected = 2 / omega * ((1 + z * z).sqrt() - z)
    name = "zeta_" + zeta
    prm = os.path.join(work, name + ".prm")
    with open(prm, "w") as f:
        f.write("include %s\n"
                "subsection Time\n  set End time = %r\nend\n"
                "subsection Particles\n"
                "  subsection Particle 0\n    set Velocity = 0, 0, 0\n  end\n"
                "  subsection Particle 1\n    set Velocity = 0, 0, 0\n  end\n"
                "end\n"
                "subsection Contact law\n  set Normal stiffness = 1e6\n"
                "  set Damping input = ratio\n  set Damping ratio = %s\nend\n"
                "subsection Output\n  set Directory = %s\n"
                "  set Snapshot interval = 0\nend\n"
                % (scene, float(2 * expected), zeta,
                   os.path.join(work, name)))
    result = subprocess.run([exe, prm], capture_output=True, text=True,
                            timeout=120)
    if result.returncode != 0:
        print(result.stdout[-1500:], result.stderr[-1500:])
        print("FAIL %s: exit code %d" % (name, result.returncode))
        failed = True
        continue
    summary = json.load(open(os.path.join(work, name, "summary.json")))
    computed = summary["critical_time_step"]
    error = abs(computed - float(expected)) / float(expected)
    ok = error <= TOLERANCE and math.isfinite(computed)
    print("%s zeta %s: critical step %.15g, formula %.15g, rel. error %.2e "
          "(tolerance %g)" % ("PASS" if ok else "FAIL", zeta, computed,
                              float(expected), error, TOLERANCE))
    failed = failed or not ok
sys.exit(1 if failed else 0)
