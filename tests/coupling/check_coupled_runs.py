"""Coupled runs end where they should and record what they say.

  check_coupled_runs.py <demfe-coupled> <parameter_files/coupled> <work dir>

- A dynamic run (impact_bar, FE step 1e-5 s) ends with a whole FE step, the
  first at or after Coupling/End time: 1.5e-5 s ends at 2e-5 s after 2 FE
  steps (before, the DEM ran 12 steps and the last 4 never reached the FE).
- Quasi-static/Max FE steps limits quasi-static runs only: the dynamic run
  to 1e-4 s with Max FE steps = 5 takes its 10 FE steps; beam_row
  (dynamic relaxation) with Max FE steps = 5 stops after 5, not converged.
- The FE probe of a heat-only run records the temperature: the heat column
  (1 W into its top, bottom at 300 K, k = 50 W/m/K, A = 1e-3 m^2) is
  steady at 0.4 s (slowest mode e^-19), so at y = L/2 = 0.025 m
  probe_T = 300 + Q (L/2) / (k A) = 300.5 K.
- A boundary id no particle touches is named: the heat column's side (id 1)
  next to its top (id 3) gets 0 contact steps and a note on stderr, the
  top one contact at every DEM step (the particle rests on it).
- particle_0_temperature follows the particle of global id 0: once it is
  removed its cells are empty, not another particle's temperature, and
  every row has the header's number of cells.
"""
import csv
import json
import os
import subprocess
import sys

exe, scenes, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
failed = []
LAST_STDERR = [""]


def check(what, good):
    print(("ok   " if good else "FAIL ") + what)
    if not good:
        failed.append(what)


def run(name, coupling, dem_extra="", base="impact_bar", dem_file=None):
    """Runs base.prm with the Coupling lines and the DEM scene (the shipped
    one, with dem_extra appended); returns exit code, summary, history."""
    directory = os.path.join(work, name)
    os.makedirs(directory, exist_ok=True)
    dem = dem_file or os.path.join(scenes, base + "_dem.prm")
    if dem_extra:
        dem = os.path.join(directory, "dem.prm")
        with open(dem, "w") as f:
            f.write("include %s\n%s\n" % (os.path.join(scenes, base + "_dem.prm"), dem_extra))
    prm = os.path.join(directory, "run.prm")
    with open(prm, "w") as f:
        f.write("include %s\nsubsection Coupling\n  set DEM parameter file = %s\n"
                "%s\n  subsection Output\n    set Directory = %s/out\n  end\nend\n"
                % (os.path.join(scenes, base + ".prm"), dem, coupling, directory))
        fe = "Mechanics" if base != "heat_column" else "Heat"
        f.write("subsection Coupling\n  set %s parameter file = %s\nend\n"
                % (fe, os.path.join(scenes, base + "_fem.prm")))
    result = subprocess.run([exe, prm], capture_output=True, text=True, timeout=600)
    LAST_STDERR[0] = result.stderr
    print("%s: exit code %d%s" % (name, result.returncode,
                                  ("; " + result.stderr.strip()) if result.stderr else ""))
    summary = json.load(open(os.path.join(directory, "out", "summary.json")))
    with open(os.path.join(directory, "out", "history.csv")) as f:
        rows = list(csv.reader(row for row in f if not row.startswith("#")))
    return result.returncode, summary, rows


rc, s, _ = run("partial_fe_step", "  set End time = 1.5e-5")
check("End time 1.5e-5 s: exit code 0, ends at 2e-5 s after 2 FE steps (%s s, %s)"
      % (s["end_time"], s["fe_steps"]),
      rc == 0 and abs(s["end_time"] - 2e-5) <= 1e-15 and s["fe_steps"] == 2)

rc, s, _ = run("dynamic_max_fe", "  set End time = 1e-4\n  subsection Quasi-static\n"
               "    set Max FE steps = 5\n  end")
check("dynamic run, Max FE steps = 5: all 10 FE steps to 1e-4 s (%s, %s s)"
      % (s["fe_steps"], s["end_time"]),
      rc == 0 and s["fe_steps"] == 10 and abs(s["end_time"] - 1e-4) <= 1e-15)

rc, s, _ = run("relaxation_max_fe", "  subsection Quasi-static\n    set Max FE steps = 5\n  end",
               base="beam_row")
check("dynamic relaxation, Max FE steps = 5: stops after 5 FE steps, not converged "
      "(exit code %d, %s steps)" % (rc, s["fe_steps"]),
      rc == 1 and s["fe_steps"] == 5 and not s["quasi_static"]["converged"])

rc, s, rows = run("heat_probe", "  subsection Output\n    set Probe point = 0.0005, 0.025\n  end",
                  base="heat_column")
header, last = rows[0], rows[-1]
probe = float(last[header.index("probe_T")]) if "probe_T" in header else float("nan")
check("heat column: probe_T at y = L/2 after 0.4 s = %.9g K, 300.5 K within 1e-4 K" % probe,
      rc == 0 and abs(probe - 300.5) <= 1e-4)

rc, s, rows = run("heat_removed", "", base="heat_column", dem_extra="""subsection Time
  set End time = 0.02
end
subsection Particles
  set Number of particles = 2
  subsection Particle 1
    set Position    = 0.5, 0.5
    set Radius      = 0.005
    set Temperature = 500
  end
end
subsection Removal
  set Box = 0.2, 0.2; 2, 2
end""")
header = rows[0]
column = [row[header.index("particle_0_temperature")] for row in rows[1:]]
check("removed particle 0: %d rows, each with the header's %d cells"
      % (len(rows) - 1, len(header)),
      rc == 0 and len(rows) > 2 and all(len(row) == len(header) for row in rows))
check("removed particle 0: its temperature cells are empty (never particle 1's 500 K)",
      all(cell == "" for cell in column))

rc, s, _ = run("untouched_id", "  set End time = 0.02\n  set Boundary ids = 1, 3",
               base="heat_column")
steps = s.get("contact_steps_per_boundary_id", {})
check("heat column, Boundary ids 1, 3: the particle on the top (id 3) touches it "
      "at every one of the %d DEM steps, the side (id 1) never: %s"
      % (s["fe_steps"] * s["sub_steps"] + 1, steps),
      rc == 0 and steps.get("1") == 0
      and steps.get("3") == s["fe_steps"] * s["sub_steps"] + 1)
check("heat column, Boundary ids 1, 3: stderr names id 1 as untouched",
      "boundary id 1 of 'Coupling/Boundary ids' had no particle contact" in LAST_STDERR[0]
      and "boundary id 3" not in LAST_STDERR[0])

print("PASS" if not failed else "FAILED: %d checks" % len(failed))
sys.exit(1 if failed else 0)
