#!/usr/bin/env python3
"""Plot the accuracy and cost of a demfe time-step sweep.

INPUT.csv has the columns
``cor,dt_over_critical,time_step,cor_error,duration_error,wall_time``
(relative errors of the coefficient of restitution and of the contact
duration, wall time in seconds).  The figure has two panels:

(a) |relative error| vs dt/dt_critical, log-log, with a slope-1 reference;
(b) work-precision: |COR error| vs wall time, log-log.

This is a convergence study supporting the collision examples of Rojek's
chapter "Contact modeling in the DEM" (Figs. 11-14); the chapter itself has
no such figure.
"""

import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

plt.rcParams.update({"font.size": 11, "axes.titlesize": 12, "legend.fontsize": 9})

FIELDS = ("dt_over_critical", "cor_error", "duration_error", "wall_time")


def read_cases(path):
    """Return {case: {field: array sorted by dt_over_critical}}, in file order."""
    rows = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            rows.setdefault(f"COR = {float(row['cor']):g}", []).append([float(row[k]) for k in FIELDS])
    cases = {}
    for case, values in rows.items():
        values = np.array(sorted(values))
        cases[case] = dict(zip(FIELDS, values.T))
    return cases


def loglog_positive(ax, x, y, fmt, **kwargs):
    """Log-log plot of |y| vs x, leaving out exact zeros."""
    y = np.abs(y)
    keep = (y > 0) & (x > 0)
    ax.loglog(x[keep], y[keep], fmt, **kwargs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("input", metavar="INPUT.csv", help="sweep results")
    parser.add_argument("output", metavar="OUTPUT.png", help="figure to write")
    args = parser.parse_args()

    cases = read_cases(args.input)
    fig, (ax_err, ax_work) = plt.subplots(1, 2, figsize=(11, 4.5))

    for i, (case, d) in enumerate(cases.items()):
        color = f"C{i}"
        loglog_positive(ax_err, d["dt_over_critical"], d["cor_error"], "o-", color=color)
        loglog_positive(ax_err, d["dt_over_critical"], d["duration_error"], "s--",
                        color=color, mfc="none")
        loglog_positive(ax_work, d["wall_time"], d["cor_error"], "o-", color=color, label=case)

    # slope-1 reference through the log-centre of all plotted errors
    x = np.concatenate([d["dt_over_critical"] for d in cases.values()] * 2)
    y = np.abs(np.concatenate([d["cor_error"] for d in cases.values()]
                              + [d["duration_error"] for d in cases.values()]))
    keep = (x > 0) & (y > 0)
    x_ref = np.array([x[keep].min(), x[keep].max()])
    centre = np.exp(np.mean(np.log(x[keep]))), np.exp(np.mean(np.log(y[keep])))
    ax_err.loglog(x_ref, centre[1] * x_ref / centre[0], ":", color="0.3", lw=1.5)

    handles = [Line2D([], [], color=f"C{i}", label=case) for i, case in enumerate(cases)]
    handles += [
        Line2D([], [], color="k", marker="o", ls="-", label="COR error"),
        Line2D([], [], color="k", marker="s", mfc="none", ls="--", label="duration error"),
        Line2D([], [], color="0.3", ls=":", label="slope 1"),
    ]
    ax_err.legend(handles=handles, loc="best", framealpha=0.9)
    ax_err.set(title="(a) error vs time step", xlabel=r"$\Delta t / \Delta t_{cr}$",
               ylabel="|relative error|")
    ax_work.legend(loc="best", framealpha=0.9)
    ax_work.set(title="(b) work-precision", xlabel="wall time [s]", ylabel="|COR error|")
    for ax in (ax_err, ax_work):
        ax.grid(True, which="major", alpha=0.5)
        ax.grid(True, which="minor", alpha=0.15)

    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(args.output)


if __name__ == "__main__":
    main()
