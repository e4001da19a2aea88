"""LAMMPS from Python (Debian's python3-lammps) with rollkin: a small periodic packing of
frictional spheres compressed by fix deform (remap x), the atoms and the touching pairs gathered
through the lammps module's numpy access, and rollkin.statistics of them beside the global vector
of compute rollkin/contacts in the same run (loaded from librollkin_lammps.so).

    python3 lammps_compress.py /path/to/librollkin_lammps.so [--check]

--check (ctest python.lammps): exit 1 unless every entry of the compute's vector equals
rollkin.statistics to 1e-10 (relative).
"""
import ctypes
import sys

import numpy as np
from lammps import LMP_STYLE_GLOBAL, LMP_STYLE_LOCAL, LMP_TYPE_ARRAY, LMP_TYPE_VECTOR, lammps

import rollkin

ERATE = -0.05  # fix deform erate on every axis (compression)

SETUP = f"""
units           lj
atom_style      sphere
boundary        p p p
comm_modify     vel yes
lattice         sc 1.0
region          box block 0 6 0 6 0 6
create_box      1 box
create_atoms    1 box
set             type 1 diameter 1.0
set             type 1 density 1.0
variable        small atom "(id % 2) == 0"
group           small variable small
set             group small diameter 0.85
displace_atoms  all random 0.05 0.05 0.05 4321 units box
velocity        all create 0.01 5678 loop geom
pair_style      gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff      * *
neighbor        0.2 bin
neigh_modify    delay 0
timestep        0.001
fix             integrate all nve/sphere
fix             compress all deform 1 x erate {ERATE} y erate {ERATE} z erate {ERATE} remap x
compute         rk all rollkin/contacts rate {abs(ERATE)} affine yes
compute         pairs all property/local patom1 patom2 cutoff radius
thermo_style    custom step atoms c_rk[1] c_rk[6]
thermo          100
"""


def gather(L):
    """Atoms (ordered by id) and the touching pairs with q's nearest periodic image."""
    n = L.get_natoms()
    ids = L.numpy.extract_atom("id")[:n]
    order = np.argsort(ids)
    x = np.ascontiguousarray(L.numpy.extract_atom("x")[:n][order])
    v = np.ascontiguousarray(L.numpy.extract_atom("v")[:n][order])
    w = np.ascontiguousarray(L.numpy.extract_atom("omega")[:n][order])
    r = np.ascontiguousarray(L.numpy.extract_atom("radius")[:n][order])
    index = {int(i): k for k, i in enumerate(ids[order])}
    pairs = L.numpy.extract_compute("pairs", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY)
    # LAMMPS's normal points from j (patom2) to i (patom1): j is rollkin's p (docs/lammps.md)
    contacts = np.array([(index[int(b)], index[int(a)]) for a, b in pairs], dtype=np.int64).reshape(-1, 2)
    lo, hi = L.extract_box()[:2]
    box = np.diag(np.array(hi) - np.array(lo))
    d = x[contacts[:, 1]] - x[contacts[:, 0]]
    images = -np.rint(d @ np.linalg.inv(box).T).astype(np.int64)  # nearest image of q
    return x, v, w, r, contacts, images, box


def main(argv):
    lib, check = argv[1], "--check" in argv
    L = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    if ctypes.CDLL(lib).rollkin_lammps_register(L.lmp) != 0:
        raise RuntimeError("rollkin: registration of compute rollkin/contacts failed")
    L.commands_string(SETUP)
    L.command("run 300")
    x, v, w, r, contacts, images, box = gather(L)
    # remap x: v is the velocity without the affine part; the full rate of a branch vector is
    # dv + L l with L = diag(erate), i.e. full velocities v + L x and the image moving at L H.
    rate = np.diag([ERATE] * 3)
    s = rollkin.statistics(x, np.ascontiguousarray(v + x @ rate.T), w, r, contacts, images=images,
                           box=box, box_rate=rate @ box, strain_rate=abs(ERATE)).as_dict()
    vec = L.numpy.extract_compute("rk", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)
    keys = ["contacts", "particles", "effective_particles", "coordination", "effective_coordination",
            "type3_mean_mag", "type3_std_mag", "type1_mean_mag", "type1_std_mag", "twist_mean_mag",
            "twist_std_mag", "type3_abs_mean", "not_ok"]
    worst = 0.0
    for k, key in enumerate(keys):
        a, b = vec[k], s[key]
        rel = abs(a - b) / max(abs(a), abs(b), 1e-300)
        worst = max(worst, rel if a != b else 0.0)
        print(f"c_rk[{k + 1:2d}] {a:.10g}  rollkin.statistics {key} {b:.10g}")
    print(f"{len(contacts)} contacts; worst relative difference {worst:.3g}")
    L.close()
    if check and not (worst < 1e-10 and len(contacts) > 100):
        print("FAILED: the in-situ vector and rollkin.statistics differ")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
