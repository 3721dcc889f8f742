#!/usr/bin/env python3
"""Write the particles of parameter_files/coupled/showcase_bed_dem.prm: three
staggered rows of hot cylinders (400 K, radii 4.5 to 5.5 mm in a fixed
pseudo-random sequence) 1 cm above the cold beam, at rest."""
import random
import sys

random.seed(4)
rows, per_row, spacing = 3, 18, 0.0215
lines = []
k = 0
for row in range(rows):
    y = 0.02 + 0.016 + row * 0.0125
    x0 = 0.02 + (spacing / 2 if row % 2 else 0.0)
    for i in range(per_row - (row % 2)):
        r = 0.0045 + 0.001 * random.random()
        lines += [f"  subsection Particle {k}",
                  f"    set Position    = {x0 + i * spacing:.6f}, {y:.6f}",
                  f"    set Radius      = {r:.6f}",
                  "    set Material    = 1",
                  "    set Temperature = 400",
                  "  end"]
        k += 1
out = sys.stdout
out.write("subsection Particles\n")
out.write(f"  set Number of particles = {k}\n")
out.write("\n".join(lines) + "\nend\n")
