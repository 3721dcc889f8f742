#!/usr/bin/env python3
"""Error against run time of the coupled verification scenes (doc/coupling.md):
the clamped beam of parameter_files/coupled/beam_row.prm on three Q2 meshes
(mid-span deflection against Timoshenko) and the impact of impact_bar.prm at
three steps (largest energy error). Runs build/bin/demfe-coupled on copies of
the prm files with the mesh or step changed, prints a table and writes
doc/img/coupling_work_precision.png. scripts/verify.py calls sweeps() for the
work-precision plot of doc/verification.md.
Usage: coupling_sweeps.py <demfe-coupled> <repository root> <work dir>"""
import csv
import json
import math
import os
import re
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def run(exe, scenes, work, name, coupled, edits):
    """Copy the coupled prm and its two parts, apply {file: (pattern, new)},
    run, return (summary, history rows)."""
    text = open(os.path.join(scenes, coupled)).read()
    for pattern, new in edits.get(coupled, []):
        text, n = re.subn(pattern, new, text)
        assert n == 1, (coupled, pattern)
    for part in re.findall(r"parameter file\s*=\s*(\S+)", text):
        body = open(os.path.join(scenes, part)).read()
        for pattern, new in edits.get(part, []):
            body, n = re.subn(pattern, new, body)
            assert n == 1, (part, pattern)
        target = os.path.join(work, name + "_" + part)
        open(target, "w").write(body)
        text = text.replace("= " + part, "= " + target)
    out = os.path.join(work, name)
    text = text.replace("subsection Output",
                        "subsection Output\n    set Directory = " + out, 1)
    prm = os.path.join(work, name + ".prm")
    open(prm, "w").write(text)
    subprocess.run([exe, prm], check=True, stdout=subprocess.DEVNULL)
    summary = json.load(open(os.path.join(out, "summary.json")))
    rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
    return summary, rows


def sweeps(exe, root, work):
    """(beam, impact): beam rows (nx, ny, dofs, FE steps, wall time, error),
    impact rows (dt_DEM, dt_FE, FE steps, wall time, error)."""
    scenes = os.path.join(root, "parameter_files", "coupled")
    os.makedirs(work, exist_ok=True)
    # Beam: Timoshenko for the distributed load w = W / L (beam_row*.prm).
    W = 10 * 7800 * math.pi * 0.04 ** 2 * 9.81
    L, H, E = 2.0, 0.1, 1e9
    w, I = W / L, H ** 3 / 12
    reference = w * L ** 4 / (384 * E * I) + w * L * L / (8 * 5 / 6 * E / 2 * H)
    beam = []
    for nx, ny in [(20, 1), (40, 2), (80, 4)]:
        s, rows = run(exe, scenes, work, "beam_%dx%d" % (nx, ny), "beam_row.prm",
                      {"beam_row_fem.prm": [(r"Subdivisions = 40, 2",
                                             "Subdivisions = %d, %d" % (nx, ny))]})
        u = -float(rows[-1]["probe_uy"])
        beam.append((nx, ny, s["fe_dofs"], s["fe_steps"], s["wall_time"],
                     abs(u - reference) / reference))
    # Impact: energy of ball plus bar (impact_bar*.prm), 4 DEM steps per FE step.
    m = 1000 * math.pi * 0.005 ** 2
    e0 = 0.5 * m
    impact = []
    for dt in [2e-6, 1e-6, 5e-7]:
        s, rows = run(exe, scenes, work, "impact_%g" % dt, "impact_bar.prm",
                      {"impact_bar_dem.prm": [(r"Time step = \S+",
                                               "Time step = %g" % dt)],
                       "impact_bar.prm": [(r"Sub-steps\s*= 8", "Sub-steps = 4")]})
        error = max(abs(sum(float(r[k]) for k in ("dem_kinetic_energy",
                                                    "dem_contact_energy",
                                                    "fe_kinetic_energy",
                                                    "fe_strain_energy")) - e0) / e0
                    for r in rows)
        impact.append((dt, s["fe_time_step"], s["fe_steps"], s["wall_time"], error))
    return beam, impact


def plot(ax, beam, impact):
    ax.loglog([b[4] for b in beam], [b[5] for b in beam], "o-",
              label="coupled beam, Q2 mesh 20x1 / 40x2 / 80x4 (deflection)")
    ax.loglog([i[3] for i in impact], [i[4] for i in impact], "s-",
              label="coupled impact, dt 2 / 1 / 0.5 us (energy)")


def main():
    exe, root, work = sys.argv[1:4]
    beam, impact = sweeps(exe, root, work)
    print("| beam mesh (Q2) | dofs | FE steps | wall time [s] | deflection error vs Timoshenko |")
    print("|---|---|---|---|---|")
    for nx, ny, dofs, steps, t, e in beam:
        print("| %d x %d | %d | %d | %.2f | %.2e |" % (nx, ny, dofs, steps, t, e))
    print()
    print("| impact dt_DEM [s] | dt_FE [s] | FE steps | wall time [s] | max energy error |")
    print("|---|---|---|---|---|")
    for dt, dtf, steps, t, e in impact:
        print("| %g | %g | %d | %.2f | %.2e |" % (dt, dtf, steps, t, e))

    fig, ax = plt.subplots(figsize=(6, 4.2))
    plot(ax, beam, impact)
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("relative error")
    ax.set_title("Coupled cases: error against run time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="lower left")
    fig.tight_layout()
    figure = os.path.join(root, "doc", "img", "coupling_work_precision.png")
    fig.savefig(figure, dpi=110)
    print(figure)


if __name__ == "__main__":
    main()
