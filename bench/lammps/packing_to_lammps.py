#!/usr/bin/python3
"""Convert a DEM-driver state (state_<label>.json + particles_<label>.csv, 2D or 3D) into a
LAMMPS data file for atom_style sphere, so that LAMMPS can be timed on exactly our packing.

Usage: packing_to_lammps.py RUN_DIR LABEL OUT.data [DENSITY]
Positions are wrapped into the (orthogonal) cell; velocities and spins start at zero, as at
the start of our loading. In 2D the disks lie at z = 0 in a slab -0.5 < z < 0.5, and each
particle's data-file density is set so that LAMMPS's sphere mass (4/3 pi r^3 rho') equals our
disk mass (pi r^2 rho, unit thickness): rho' = 3 rho / (4 r).
"""
import csv
import json
import math
import os
import sys


def main(argv):
    if len(argv) not in (4, 5):
        print(__doc__, file=sys.stderr)
        return 2
    run, label, out = argv[1], argv[2], argv[3]
    rho = float(argv[4]) if len(argv) == 5 else 1.0
    with open(os.path.join(run, "state_%s.json" % label)) as f:
        meta = json.load(f)
    dim = int(meta["dim"])
    if dim not in (2, 3):
        sys.exit("packing_to_lammps.py: dim must be 2 or 3")
    cell = meta["cell"]
    if any(abs(cell[a][b]) > 0 for a in range(dim) for b in range(dim) if a != b):
        sys.exit("packing_to_lammps.py: the cell is not orthogonal")
    L = [cell[a][a] for a in range(dim)]
    with open(os.path.join(run, "particles_%s.csv" % label), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit("packing_to_lammps.py: no particles")
    with open(out, "w") as f:
        f.write("rollkin DEM driver state '%s' of %s\n\n%d atoms\n1 atom types\n\n" %
                (label, run, len(rows)))
        for a, name in enumerate("xyz"[:dim]):
            f.write("0 %.17g %slo %shi\n" % (L[a], name, name))
        if dim == 2:
            f.write("-0.5 0.5 zlo zhi\n")
        f.write("\nAtoms # sphere\n\n")
        for k, r in enumerate(rows):
            x = [float(r["x_" + c]) % L[a] for a, c in enumerate("xyz"[:dim])] + [0.0]
            rad = float(r["radius"])
            dens = rho if dim == 3 else 3.0 * rho / (4.0 * rad)
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" %
                    (k + 1, 2 * rad, dens, x[0], x[1], x[2]))
    print("%s: %d %s, cell %s" % (out, len(rows), "spheres" if dim == 3 else "disks",
                                   " x ".join("%.6g" % v for v in L)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
