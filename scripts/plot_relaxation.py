#!/usr/bin/env python3
"""Residual history of a quasi-static coupled run, one colour per load
increment: `plot_relaxation.py <history.csv> <out.png>`."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(history, out):
    with open(history) as f:
        rows = list(csv.DictReader(f))
    increments = sorted({int(float(r["increment"])) for r in rows})
    fig, ax = plt.subplots(figsize=(7, 4))
    for k in increments:
        # Row 0 is the unloaded start (residuals not yet measured).
        mine = [r for r in rows
                if int(float(r["increment"])) == k and float(r["fe_step"]) > 0]
        step = [float(r["fe_step"]) for r in mine]
        factor = float(mine[0]["load_factor"])
        ax.semilogy(step, [float(r["fe_residual"]) for r in mine], "-",
                    color=f"C{k - 1}", label=f"increment {k}: FE (factor {factor:.3g})")
        ax.semilogy(step, [float(r["dem_residual"]) for r in mine], "--",
                    color=f"C{k - 1}", label=f"increment {k}: DEM")
    ax.set_xlabel("FE step")
    ax.set_ylabel("relative unbalanced force")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main(*sys.argv[1:3])
