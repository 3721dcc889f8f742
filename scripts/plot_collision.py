#!/usr/bin/env python3
"""Plot the normal-contact history of one or more demfe collision runs.

Each RUN_DIR is a demfe output directory holding ``history.csv`` and
``summary.json``.  One curve is drawn per run; the loading part of each curve
(up to the overlap maximum) is solid and the unloading part dashed, as in
Rojek's chapter "Contact modeling in the DEM".

Figures written to the output directory:

* ``gap_velocity.png`` -- gap and particle velocity vs time (chapter Figs. 11-12);
* ``forces.png`` -- elastic, damping and total normal force vs time and total
  normal force vs gap (chapter Figs. 13-14).

Example::

    plot_collision.py --output figs --contact c0_1 -- output/run_a output/run_b
"""

import argparse
import csv
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

plt.rcParams.update({"font.size": 11, "axes.titlesize": 12, "legend.fontsize": 9})


def load_run(run_dir, contact, particle):
    """Return (history columns as dict of arrays, summary entry of the contact)."""
    run_dir = Path(run_dir)
    with open(run_dir / "history.csv", newline="") as f:
        header = next(csv.reader(f))
    data = np.loadtxt(run_dir / "history.csv", delimiter=",", skiprows=1, ndmin=2)
    columns = dict(zip(header, data.T))
    with open(run_dir / "summary.json") as f:
        info = json.load(f).get("contacts", {}).get(contact, {})
    if f"{contact}_gap" not in columns:
        raise SystemExit(f"{run_dir}: contact '{contact}' is not in history.csv")
    if f"p{particle}_vx" not in columns:
        raise SystemExit(f"{run_dir}: particle {particle} is not in history.csv")
    return columns, info


def contact_mask(time, gap, info):
    """Rows in contact, widened by one row on each side so curves close at zero."""
    if "contact_start_time" in info:
        end = info.get("contact_end_time", time[-1])
        mask = (time >= info["contact_start_time"]) & (time <= end)
    else:
        mask = gap < 0
    wide = mask.copy()
    wide[1:] |= mask[:-1]
    wide[:-1] |= mask[1:]
    return wide


def plot_split(ax, x, y, peak, color, label):
    """Plot y(x) solid up to row `peak` and dashed after it."""
    if peak is None:
        ax.plot(x, y, "-", color=color, label=label)
        return
    ax.plot(x[: peak + 1], y[: peak + 1], "-", color=color, label=label)
    ax.plot(x[peak:], y[peak:], "--", color=color)


def style_axes(axes):
    for ax in axes:
        ax.grid(True, alpha=0.4)
        ax.axhline(0.0, color="0.5", lw=0.6)


def legend(ax, split=True):
    handles, _ = ax.get_legend_handles_labels()
    handles += [] if not split else [
        Line2D([], [], color="k", ls="-", label="loading (overlap increasing)"),
        Line2D([], [], color="k", ls="--", label="unloading (after max. overlap)"),
    ]
    ax.legend(handles=handles, loc="best", framealpha=0.9)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR", help="demfe output directories")
    parser.add_argument("--output", required=True, type=Path, help="directory for the PNGs")
    parser.add_argument("--contact", default="c0_1", help="contact label (default: c0_1)")
    parser.add_argument("--particle", type=int, default=0, help="particle for the velocity plot")
    parser.add_argument("--labels", nargs="+", help="legend labels (default: run dir names)")
    parser.add_argument("--title-prefix", default="", help="text put before the figure titles")
    parser.add_argument("--end-time", type=float, help="plot only up to this time [s]")
    parser.add_argument("--sustained", action="store_true",
                        help="sustained load: no loading/unloading split of the curves")
    args = parser.parse_args()

    labels = args.labels or [Path(r).resolve().name for r in args.runs]
    if len(labels) != len(args.runs):
        parser.error("--labels needs one label per run directory")
    runs = [load_run(r, args.contact, args.particle) for r in args.runs]
    if args.end_time is not None:
        runs = [({k: v[cols["time"] <= args.end_time] for k, v in cols.items()}, info)
                for cols, info in runs]

    t_end = max(cols["time"][-1] for cols, _ in runs)
    t_scale, t_label = (1e6, r"time [$\mu$s]") if t_end < 1e-3 else (1.0, "time [s]")
    c = args.contact

    fig_gv, ax_gv = plt.subplots(1, 2, figsize=(11, 4.2))
    fig_f, ax_f = plt.subplots(2, 2, figsize=(11, 8))
    ax_f = ax_f.ravel()

    for i, ((cols, info), label) in enumerate(zip(runs, labels)):
        color = f"C{i}"
        t = cols["time"] * t_scale
        gap = cols[f"{c}_gap"] * 1e6
        mask = contact_mask(cols["time"], gap, info)
        peak = int(np.argmin(np.where(mask, gap, np.inf))) if mask.any() else None
        if args.sustained:
            peak = None

        plot_split(ax_gv[0], t, gap, peak, color, label)
        plot_split(ax_gv[1], t, cols[f"p{args.particle}_vx"], peak, color, label)

        for ax, key in zip(ax_f, ("fn_elastic", "fn_damping", "fn")):
            plot_split(ax, t, cols[f"{c}_{key}"] * 1e-3, peak, color, label)
        fn_contact = np.where(mask, cols[f"{c}_fn"] * 1e-3, np.nan)
        plot_split(ax_f[3], gap, fn_contact, peak, color, label)

    ax_gv[0].set(title="(a) gap", xlabel=t_label, ylabel=r"gap [$\mu$m]")
    ax_gv[1].set(title=f"(b) velocity of particle {args.particle}", xlabel=t_label,
                 ylabel=r"$v_x$ [m/s]")
    titles = ("(a) elastic normal force", "(b) damping normal force", "(c) total normal force")
    for ax, title in zip(ax_f, titles):
        ax.set(title=title, xlabel=t_label, ylabel="force [kN]")
    ax_f[3].set(title="(d) total normal force vs gap", xlabel=r"gap [$\mu$m]",
                ylabel="force [kN]")
    style_axes(ax_gv)
    style_axes(ax_f)
    legend(ax_gv[0], not args.sustained)
    legend(ax_f[0], not args.sustained)

    prefix = f"{args.title_prefix}: " if args.title_prefix else ""
    fig_gv.suptitle(f"{prefix}contact {c} -- gap and velocity")
    fig_f.suptitle(f"{prefix}contact {c} -- normal forces (compression negative)")

    args.output.mkdir(parents=True, exist_ok=True)
    for fig, name in ((fig_gv, "gap_velocity.png"), (fig_f, "forces.png")):
        path = args.output / name
        fig.tight_layout()
        fig.savefig(path, dpi=120)
        plt.close(fig)
        print(path)


if __name__ == "__main__":
    main()
