#!/usr/bin/env python3
"""Plots of a coupled run (demfe-coupled): mid-span deflection of the FE
body, particle and body temperatures, and the heat given to the body, against
time. Usage: plot_coupled.py <run directory> [<figure directory>]"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


run = sys.argv[1]
figures = sys.argv[2] if len(sys.argv) > 2 else run
os.makedirs(figures, exist_ok=True)
c = columns(os.path.join(run, "history.csv"))
dem = columns(os.path.join(run, "dem", "history.csv"))

fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
ax[0].plot(c["time"], [1e3 * u for u in c["probe_uy"]])
ax[0].set_xlabel("t [s]")
ax[0].set_ylabel("mid-span deflection u_y [mm]")
ax[0].set_title("FE beam under the falling bed")

probes = [k for k in dem if k.startswith("p") and k.endswith("_T")]
for k in probes:
    ax[1].plot(dem["time"], dem[k], label="particle " + k[1:-2])
if "fe_heat_content" in c:
    # Mean body temperature: heat content over the capacity of the body,
    # which starts uniform at 300 K (showcase_bed_heat.prm).
    capacity = c["fe_heat_content"][0] / 300.0
    ax[1].plot(c["time"], [q / capacity for q in c["fe_heat_content"]],
               "k--", label="beam (mean)")
ax[1].set_xlabel("t [s]")
ax[1].set_ylabel("temperature [K]")
ax[1].legend()
ax[1].set_title("particles cool, the beam warms")

if "heat_to_body" in c:
    ax[2].plot(c["time"], c["heat_to_body"], label="heat from the particles")
    q0 = c["fe_heat_content"][0]
    ax[2].plot(c["time"], [q - q0 for q in c["fe_heat_content"]], "--",
               label="change of the beam's heat content")
    # Heat through the Dirichlet ends (held at 300 K), trapezoidal in time.
    flows = [k for k in c if k.startswith("fe_heat_flow_")]
    if flows:
        out, total = [0.0], 0.0
        t = c["time"]
        for i in range(1, len(t)):
            rate = sum(c[k][i] + c[k][i - 1] for k in flows) / 2
            total -= rate * (t[i] - t[i - 1])
            out.append(total)
        ax[2].plot(t, out, ":", label="heat out through the clamped ends")
    ax[2].set_xlabel("t [s]")
    ax[2].set_ylabel("heat [J per m of thickness]")
    ax[2].legend()
    ax[2].set_title("heat balance of the beam")
fig.tight_layout()
out = os.path.join(figures, "coupled_showcase.png")
fig.savefig(out, dpi=110)
print(out)
