#!/usr/bin/env python3
"""Run demfe-fem on the cantilever and check the VTU output against beam
theory: the bending stress sigma_xx = M (y - H/2) / I, M = P (L - x), on the
top fibre at x = 2, 5, 10 (Saint-Venant: away from the clamp and the loaded
end), read from every piece of the last snapshot (all ranks), plus the rank
field covering all ranks.

  check_stress_vtu.py <output dir> <command...>   (command runs the prm)
"""

import base64
import os
import re
import struct
import subprocess
import sys
import zlib

import numpy as np

L, H, P = 20.0, 1.0, 1.0
TOLERANCE = 0.01


def arrays(path):
    """The binary (zlib, base64) data arrays of a deal.II VTU piece."""
    text = open(path).read()
    out = {}
    pattern = (r'<DataArray type="(\w+)"(?: Name="(\w+)")?'
               r'(?: NumberOfComponents="(\d+)")? format="binary">\s*([^<]*)<')
    for typ, name, components, data in re.findall(pattern, text):
        if typ not in ("Float32", "Float64"):
            continue
        data = data.strip()
        n_blocks = struct.unpack("<I", base64.b64decode(data[:8])[:4])[0]
        header_chars = 4 * ((4 * (3 + n_blocks) + 2) // 3)
        raw = zlib.decompress(base64.b64decode(data[header_chars:]))
        dtype = np.float32 if typ == "Float32" else np.float64
        out[name or "points"] = np.frombuffer(raw, dtype=dtype).reshape(
            -1, int(components or 1))
    return out


def main():
    output, command = sys.argv[1], sys.argv[2:]
    subprocess.run(command, check=True)
    pvtu = sorted(f for f in os.listdir(output) if f.endswith(".pvtu"))[-1]
    pieces = re.findall(r'Source="([^"]+)"', open(os.path.join(output, pvtu)).read())
    points, stress, ranks = [], [], []
    for piece in pieces:
        a = arrays(os.path.join(output, piece))
        points.append(a["points"])
        stress.append(a["stress"])
        ranks.append(a["rank"])
    points, stress = np.vstack(points), np.vstack(stress)
    ranks = np.concatenate(ranks).ravel()
    failures = 0
    print(f"{len(pieces)} piece(s), ranks {sorted(set(ranks.astype(int)))}")
    if sorted(set(ranks.astype(int))) != list(range(len(pieces))):
        print("FAIL rank field does not cover the pieces")
        failures += 1
    for x in (2.0, 5.0, 10.0):
        top = (np.abs(points[:, 0] - x) < 1e-6) & (np.abs(points[:, 1] - H) < 1e-6)
        computed = float(stress[top, 0].mean())
        reference = P * (L - x) * (H / 2) / (H**3 / 12)
        error = abs(computed - reference) / reference
        ok = error <= TOLERANCE
        failures += not ok
        print(f"{'PASS' if ok else 'FAIL'} sigma_xx at x = {x}, top fibre: computed "
              f"{computed:.6g}, beam theory {reference:.6g}, rel. error {error:.3g} "
              f"(tolerance {TOLERANCE})")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
