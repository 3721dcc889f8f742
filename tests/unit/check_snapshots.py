"""VTU/PVD snapshots of a run are well-formed VTK XML: the PVD lists one
distinct VTU file per snapshot, with increasing times, and each VTU holds
one point per particle with the documented fields.

usage: check_snapshots.py <demfe-dem> <prm> <work dir>"""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

exe, prm, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
out = os.path.join(work, "snapshots")
lines = open(prm).read().replace("include ", "include " + os.path.dirname(os.path.abspath(prm)) + "/")
scene = os.path.join(work, "snapshots.prm")
with open(scene, "w") as f:
    f.write(lines + f"\nsubsection Output\n  set Directory = {out}\n  set Snapshot interval = 100\nend\n")
subprocess.run([exe, scene], check=True, stdout=subprocess.DEVNULL)

failures = 0
def check(what, ok):
    global failures
    print(("PASS " if ok else "FAIL ") + what)
    failures += 0 if ok else 1

records = ET.parse(os.path.join(out, "particles.pvd")).getroot().find("Collection")
files = [d.get("file") for d in records]
times = [float(d.get("timestep")) for d in records]
check(f"PVD lists {len(files)} distinct files", len(files) == len(set(files)) and len(files) > 1)
check("PVD times increase", all(a < b for a, b in zip(times, times[1:])))
for name in files:
    piece = ET.parse(os.path.join(out, name)).getroot().find("UnstructuredGrid/Piece")
    fields = {a.get("Name") for a in piece.find("PointData")}
    check(f"{name}: 2 points", piece.get("NumberOfPoints") == "2")
    check(f"{name}: fields", {"radius", "velocity", "angular_velocity", "force", "material", "id"} <= fields)
print("all checks passed" if failures == 0 else f"{failures} check(s) failed")
sys.exit(1 if failures else 0)
