#!/usr/bin/env python3
"""Refinement sweep of the fem manufactured-solution cases through demfe-fem.

For each of parameter_files/fem_elasticity_mms.prm and fem_heat_mms.prm, Q1
and Q2, global refinements 1..LEVELS (h = 1/8 ... ), a prm that includes the
case and overrides degree and refinement is run; summary.json gives the L2
and H1-seminorm errors, the dofs and the wall time. Writes
<output>/<case>.csv, a Markdown table on stdout, and the figure
<figure> with (a) errors against h (slopes 1, 2, 3 for reference) and
(b) errors against wall time (work-precision).

  /usr/bin/python3 scripts/fem_convergence.py --exe build/bin/demfe-fem \
      --output build/fem_convergence --figure doc/figures/fem/convergence.png
"""

import argparse
import csv
import json
import math
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = {"elasticity": "fem_elasticity_mms.prm", "heat": "fem_heat_mms.prm"}


def run(exe, case, degree, refinement, output):
    directory = os.path.join(output, f"{case}_q{degree}_r{refinement}")
    os.makedirs(directory, exist_ok=True)
    prm = os.path.join(directory, "run.prm")
    with open(prm, "w") as f:
        f.write(f"include {os.path.join(ROOT, 'parameter_files', CASES[case])}\n"
                f"subsection Finite element\n  set Degree = {degree}\nend\n"
                f"subsection Mesh\n  set Global refinements = {refinement}\nend\n"
                f"subsection Output\n  set Directory = {directory}\n"
                f"  set VTU = false\nend\n")
    subprocess.run([exe, prm], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(directory, "summary.json")) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--exe", required=True)
    parser.add_argument("--output", required=True)
    parser.add_argument("--figure", required=True)
    parser.add_argument("--levels", type=int, default=5)
    args = parser.parse_args()

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    markers = {"elasticity": "o", "heat": "s"}
    colours = {1: "tab:blue", 2: "tab:red"}
    anchors = {}
    for case in CASES:
        rows = []
        for degree in (1, 2):
            for refinement in range(1, args.levels + 1):
                s = run(args.exe, case, degree, refinement, args.output)
                rows.append({"degree": degree, "h": 1 / (4 * 2**refinement),
                             "dofs": s["dofs"], "l2_error": s["l2_error"],
                             "h1_error": s["h1_error"],
                             "wall_time": s["wall_time"]})
        with open(os.path.join(args.output, f"{case}.csv"), "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        print(f"\n{case}:\n")
        print("| Q | h | dofs | L2 error | L2 order | H1 error | H1 order | wall time [s] |")
        print("|---|---|---|---|---|---|---|---|")
        for degree in (1, 2):
            sel = [r for r in rows if r["degree"] == degree]
            for i, r in enumerate(sel):
                o2 = o1 = "-"
                if i > 0:
                    o2 = f"{math.log2(sel[i-1]['l2_error'] / r['l2_error']):.3f}"
                    o1 = f"{math.log2(sel[i-1]['h1_error'] / r['h1_error']):.3f}"
                print(f"| {degree} | 1/{round(1 / r['h'])} | {r['dofs']} | "
                      f"{r['l2_error']:.3e} | {o2} | {r['h1_error']:.3e} | {o1} | "
                      f"{r['wall_time']:.4f} |")
            h = [r["h"] for r in sel]
            if case == "elasticity":
                anchors[degree] = sel[0]["h1_error"]
                anchors[degree + 1] = sel[0]["l2_error"]
            for norm, style in (("l2_error", "-"), ("h1_error", "--")):
                label = f"{case} Q{degree} {'L2' if norm == 'l2_error' else 'H1'}"
                axes[0].loglog(h, [r[norm] for r in sel], style,
                               marker=markers[case], color=colours[degree],
                               label=label)
                axes[1].loglog([r["wall_time"] for r in sel],
                               [r[norm] for r in sel], style,
                               marker=markers[case], color=colours[degree],
                               label=label)
    # Reference slopes a factor 3 below the elasticity errors of that order.
    h = [1 / (4 * 2**r) for r in range(1, args.levels + 1)]
    for p, start in anchors.items():
        axes[0].loglog(h, [start / 3 * (x / h[0]) ** p for x in h], ":",
                       color="grey")
        axes[0].annotate(f"slope {p}", (h[-1], start / 3 * (h[-1] / h[0]) ** p),
                         fontsize=8, color="grey", va="top")
    axes[0].set_xlabel("h")
    axes[0].set_ylabel("error")
    axes[0].set_title("(a) error against mesh size")
    axes[1].set_xlabel("wall time of the run [s] (1 rank)")
    axes[1].set_ylabel("error")
    axes[1].set_title("(b) error against run time")
    axes[0].legend(fontsize=7, ncol=2)
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.figure)), exist_ok=True)
    fig.savefig(args.figure, dpi=120)


if __name__ == "__main__":
    main()
