#!/usr/bin/python3
"""Plot the thermal time-step sweep of verification.thermal: error of the
pair's temperature difference at t = tau against the thermal step and
against the stepping wall time."""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("csv", help="thermal_time_step_sweep.csv")
parser.add_argument("png", help="output figure")
args = parser.parse_args()

with open(args.csv) as f:
    rows = list(csv.DictReader(f))
dt = [float(r["thermal_time_step"]) for r in rows]
err = [abs(float(r["error"])) for r in rows]
wall = [float(r["wall_time"]) for r in rows]

fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
a.loglog(dt, err, "o-", label="measured")
a.loglog(dt, [err[0] * d / dt[0] for d in dt], "k--", label="first order")
a.set_xlabel("thermal step [s]")
a.set_ylabel("|rel. error| of theta_i - theta_j at t = tau")
a.legend()
b.semilogy(wall, err, "o")
b.set_xlabel("stepping wall time [s]")
b.set_ylabel("|rel. error|")
b.set_title("wall time is set by the 1e-6 s mechanical step")
fig.tight_layout()
fig.savefig(args.png, dpi=110)
