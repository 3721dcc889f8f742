"""Run demfe-dem on a scene with a few settings changed, for the check_*.py tests.

run(exe, scene, work, name, sections) writes <work>/<name>.prm, which
includes the scene (an absolute path) and sets `sections`, a dict of
section -> {parameter: value}, with the output directory <work>/out. It
runs the program (at most 300 s), echoes the end of its output, and
returns the completed process and its summary.json (None when the run
wrote none).
"""
import json
import os
import subprocess


def run(exe, scene, work, name, sections):
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "out")
    sections = dict(sections)
    sections["Output"] = dict(sections.get("Output", {}), Directory=out)
    prm = os.path.join(work, name + ".prm")
    with open(prm, "w") as f:
        f.write("include %s\n" % os.path.abspath(scene))
        for section, values in sections.items():
            f.write("subsection %s\n" % section)
            for key, value in values.items():
                f.write("  set %s = %s\n" % (key, value))
            f.write("end\n")
    path = os.path.join(out, "summary.json")
    if os.path.exists(path):  # a failed run must not leave the last one's
        os.remove(path)
    result = subprocess.run([exe, prm], capture_output=True, text=True, timeout=300)
    print(result.stdout[-2000:], result.stderr[-2000:])
    summary = json.load(open(path)) if os.path.exists(path) else None
    return result, summary
