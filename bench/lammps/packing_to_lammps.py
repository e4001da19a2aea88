#!/usr/bin/python3
"""Convert a DEM-driver state (state_<label>.json + particles_<label>.csv, 3D) into a LAMMPS
data file for atom_style sphere, so that LAMMPS can be timed on exactly our packing.

Usage: packing_to_lammps.py RUN_DIR LABEL OUT.data [DENSITY]
Positions are wrapped into the (orthogonal) cell; velocities and spins start at zero, as at
the start of our loading.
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
    if int(meta["dim"]) != 3:
        sys.exit("packing_to_lammps.py: only 3D states are supported")
    cell = meta["cell"]
    if any(abs(cell[a][b]) > 0 for a in range(3) for b in range(3) if a != b):
        sys.exit("packing_to_lammps.py: the cell is not orthogonal")
    L = [cell[a][a] for a in range(3)]
    with open(os.path.join(run, "particles_%s.csv" % label), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit("packing_to_lammps.py: no particles")
    with open(out, "w") as f:
        f.write("rollkin DEM driver state '%s' of %s\n\n%d atoms\n1 atom types\n\n" %
                (label, run, len(rows)))
        for a, name in enumerate("xyz"):
            f.write("0 %.17g %slo %shi\n" % (L[a], name, name))
        f.write("\nAtoms # sphere\n\n")
        for k, r in enumerate(rows):
            x = [float(r["x_" + c]) % L[a] for a, c in enumerate("xyz")]
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" %
                    (k + 1, 2 * float(r["radius"]), rho, x[0], x[1], x[2]))
    print("%s: %d spheres, cell %.6g x %.6g x %.6g" % (out, len(rows), L[0], L[1], L[2]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
