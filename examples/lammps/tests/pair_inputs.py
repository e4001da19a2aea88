"""The inputs and readers the pair_style rollkin/granular cases share (pair_tests.py): the
coefficients of pair granular and of the style's modes, the 125-sphere packing compressed by fix
deform, the final-state dump, and the comparison of two such dumps. Standard library only."""
from lammps_fixture import check

STEPS = 3000
GRANULAR = ("pair_style granular\n"
            "pair_coeff * * hooke 1000 5 damping mass_velocity limit_damping tangential "
            "linear_history 800 0.5 0.5 rolling sds 500 10 0.2 twisting marshall\n")
ROLLKIN_COEFF = ("hooke 1000 5 damping mass_velocity tangential linear_history 800 0.5 0.5 "
                 "rolling sds 500 10 0.2 twisting marshall")
COMPATIBLE = ("pair_style rollkin/granular\npair_coeff * * " + ROLLKIN_COEFF +
              " rolling_measure type1 transport project\n")
EXACT1 = COMPATIBLE.replace("project", "exact")  # Type 1 rolling, exact transport
DEFAULT = "pair_style rollkin/granular\npair_coeff * * " + ROLLKIN_COEFF + "\n"
DUMP = ("write_dump all custom {out} id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz "
        "modify sort id format float %.17g\n")


def header(newton="on", atom_style="sphere", comm="comm_modify vel yes\n", types=1):
    """125 polydisperse spheres on a jiggled cubic lattice, overlapping (a dense start), at rest."""
    return ("units lj\natom_style %s\nboundary p p p\n%snewton %s\nneighbor 0.05 bin\n"
            "atom_modify sort 200 1.0\nlattice sc 1.0\nregion box block 0 5 0 5 0 5\n"
            "create_box %d box\ncreate_atoms 1 box\n"
            "%s"
            "displace_atoms all random 0.08 0.08 0.08 4928459 units box\n" %
            (atom_style, comm, newton, types, SIZES if atom_style == "sphere" else "mass 1 1.0\n"))


SIZES = ("variable d atom 1.0+0.1*((id*7919)%101)/101\n"
         "set group all diameter v_d\nset group all density 1.9\n")


MOTION = ("fix 1 all nve/sphere\n"
          "fix 2 all deform 1 x erate -0.03 y erate -0.03 z erate -0.03 remap x\n"
          "timestep 0.0005\nthermo 1000\n")


def pack_input(pair, steps, out, newton="on"):
    return header(newton) + pair + MOTION + "run %d\n" % steps + DUMP.format(out=out)


def read_atoms(path):
    lines = open(path).read().splitlines()
    start = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
    return {int(l.split()[0]): [float(v) for v in l.split()[1:]] for l in lines[start:] if l.strip()}


QUANTITIES = ("x", "v", "omega", "f", "torque")


def differences(a, b):
    """Largest |a - b| of each quantity over its largest |a| (ids must match)."""
    check(sorted(a) == sorted(b), "the two runs have different atoms")
    out = []
    for q in range(5):
        scale = max(abs(v) for r in a.values() for v in r[3 * q:3 * q + 3]) or 1.0
        out.append(max(abs(a[i][k] - b[i][k]) for i in a for k in range(3 * q, 3 * q + 3)) / scale)
    return out


def fmt(d):
    return " ".join("%s %.1e" % (n, v) for n, v in zip(QUANTITIES, d))


def neighbor_builds(log):
    for line in open(log):
        if line.startswith("Neighbor list builds"):
            return int(line.split("=")[1])
    return 0
