"""Plane walls in the walls.pvd snapshots (doc/walls.md, Moving planes): a
plane is drawn as the rectangle of it that covers the projection of the
particles' bounding box (centres +- the largest radius), two triangles
with the wall index as cell data and the wall's velocity at each vertex.

- plane_piston_3d.prm (a plane moving at 0.5 m/s along +z under one ball
  of R = 0.01 m): at every snapshot time t the corners lie at
  z = -0.02 + 0.5 t (1e-12), span the ball's x and y extent, and move at
  (0, 0, 0.5);
- plane_turntable_3d.prm (the plane z = 0 turning at 2 rad/s about z under
  a held ball): the corners move at omega x r = (-2 y, 2 x, 0) (1e-12).

usage: check_wall_snapshots.py <demfe-dem> <scenes dir> <work dir>"""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

exe, scenes, work = sys.argv[1:4]
scenes = os.path.abspath(scenes)
failures = 0


def check(what, ok):
    global failures
    print(("PASS " if ok else "FAIL ") + what)
    failures += 0 if ok else 1


def run(name):
    out = os.path.join(work, name)
    scene = os.path.join(work, name + ".prm")
    os.makedirs(work, exist_ok=True)
    with open(scene, "w") as f:
        f.write(f"include {os.path.join(scenes, name)}.prm\n"
                f"subsection Output\n  set Directory = {out}\n"
                f"  set Snapshot interval = 5000\nend\n")
    subprocess.run([exe, scene], check=True, stdout=subprocess.DEVNULL)
    records = ET.parse(os.path.join(out, "walls.pvd")).getroot().find("Collection")
    particles = ET.parse(os.path.join(out, "particles.pvd")).getroot().find("Collection")
    check(f"{name}: walls.pvd lists the times of particles.pvd ({len(records)})",
          [d.get("timestep") for d in records] == [d.get("timestep") for d in particles]
          and len(records) > 2)
    snapshots = []
    for d in records:
        piece = ET.parse(os.path.join(out, d.get("file"))).getroot().find("UnstructuredGrid/Piece")
        arrays = {a.get("Name"): [float(v) for v in a.text.split()] for a in piece.iter("DataArray")}
        points = [arrays["points"][3 * k:3 * k + 3] for k in range(int(piece.get("NumberOfPoints")))]
        velocity = [arrays["velocity"][3 * k:3 * k + 3] for k in range(len(points))]
        snapshots.append((float(d.get("timestep")), points, velocity, arrays["wall"], arrays["connectivity"]))
    return snapshots


piston = run("plane_piston_3d")
worst_z = worst_v = 0.0
spans = True
for t, points, velocity, wall, cells in piston:
    worst_z = max([worst_z] + [abs(p[2] - (-0.02 + 0.5 * t)) for p in points])
    worst_v = max([worst_v] + [abs(v[0]) + abs(v[1]) + abs(v[2] - 0.5) for v in velocity])
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    spans = spans and len(points) == 4 and wall == [0.0, 0.0] and len(cells) == 6 \
        and min(xs) <= -0.01 and max(xs) >= 0.01 and min(ys) <= -0.01 and max(ys) >= 0.01
check(f"piston: corners at z = -0.02 + 0.5 t (worst {worst_z:.2e} m, tolerance 1e-12)", worst_z <= 1e-12)
check(f"piston: corners move at (0, 0, 0.5) m/s (worst {worst_v:.2e}, tolerance 1e-12)", worst_v <= 1e-12)
check("piston: one rectangle (2 triangles of wall 0) covering the ball's x and y extent", spans)

turntable = run("plane_turntable_3d")
worst = 0.0
for t, points, velocity, wall, cells in turntable:
    for p, v in zip(points, velocity):
        worst = max(worst, abs(v[0] + 2 * p[1]) + abs(v[1] - 2 * p[0]) + abs(v[2]))
check(f"turntable: corners move at omega x r (worst {worst:.2e} m/s, tolerance 1e-12)", worst <= 1e-12)
print("all checks passed" if failures == 0 else f"{failures} check(s) failed")
sys.exit(1 if failures else 0)
