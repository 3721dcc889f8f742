#!/usr/bin/env python3
"""Write the conical hopper of parameter_files/pour_hopper.prm as an ASCII
STL: a funnel about the z axis from the orifice (radius r_o at z_o) up to
the rim (radius r_t at z_t), made of `segments` triangles pairs around and
`rings` bands along the slant; open at both ends. Lengths in metres.

    scripts/make_hopper_stl.py [output.stl]
"""
import math
import sys

r_o, z_o = 0.005, 0.025  # orifice: 10 mm across, 25 mm above the floor
r_t, z_t = 0.02, 0.05  # rim: 40 mm across
segments, rings = 48, 4


def point(ring, k):
    s = ring / rings
    r = r_o + s * (r_t - r_o)
    a = 2. * math.pi * (k % segments) / segments
    return (r * math.cos(a), r * math.sin(a), z_o + s * (z_t - z_o))


def facets():
    for j in range(rings):
        for k in range(segments):
            a, b = point(j, k), point(j, k + 1)
            c, d = point(j + 1, k + 1), point(j + 1, k)
            yield a, b, c
            yield a, c, d


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
         u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in n))
    return [x / length for x in n]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else \
        'parameter_files/meshes/hopper.stl'
    with open(out, 'w') as f:
        f.write('solid hopper\n')
        for t in facets():
            n = normal(*t)
            f.write('  facet normal %.9e %.9e %.9e\n    outer loop\n' % tuple(n))
            for p in t:
                f.write('      vertex %.9e %.9e %.9e\n' % p)
            f.write('    endloop\n  endfacet\n')
        f.write('endsolid hopper\n')


if __name__ == '__main__':
    main()
