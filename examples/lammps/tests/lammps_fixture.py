#!/usr/bin/env python3
"""Helpers and fixture runs of lammps_tests.py (ctest lammps.*): running LAMMPS and
rollkin-analyze, reading dumps and vectors, the seeded packings (write_data, also used by
../bench/overhead.py), the two test cases (CASES) and their fixture runs setup3d / setup2d.
Standard library only."""
import argparse
import math
import os
import random
import shutil
import subprocess
import sys

# The command line of lammps_tests.py (its main fills it in; one object for both modules)
ARGS = argparse.Namespace()


# ---------------------------------------------------------------------------------------------
# helpers

def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def close(a, b, rel, absolute=0.0):
    return abs(a - b) <= max(absolute, rel * max(abs(a), abs(b)))


def workdir(name, fresh=True):
    d = os.path.join(ARGS.work, name)
    if fresh and os.path.isdir(d):
        shutil.rmtree(d)
    os.makedirs(d, exist_ok=True)
    return d


def run(cmd, cwd, expect_ok=True, env=None):
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, env=env)
    if expect_ok and p.returncode != 0:
        print(p.stdout[-4000:])
        fail("command failed (%d): %s" % (p.returncode, " ".join(cmd)))
    return p


def lammps(inp, cwd, np=1, exe=None, extra=(), env=None):
    exe = exe or ARGS.lmp
    cmd = [exe, "-in", inp, "-log", "log.%s.%d" % (os.path.basename(inp), np),
           "-echo", "none"] + list(extra)
    if np > 1:
        cmd = [ARGS.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(np)] + cmd
    return run(cmd, cwd, env=env)


def read_vector(path, step=None):
    """A vector written by print_vector, or the block of `step` in a fix ave/time mode vector
    file."""
    with open(path) as f:
        lines = [line for line in f.read().split("\n") if line.strip()]
    if step is None:
        return [float(x) for x in " ".join(lines).split()]
    body = [line.split() for line in lines if not line.startswith("#")]
    k = 0
    while k < len(body):
        st, n = int(body[k][0]), int(body[k][1])
        if st == step:
            return [float(r[1]) for r in body[k + 1:k + 1 + n]]
        k += 1 + n
    fail("no step %d in %s" % (step, path))


def vector_fix(cid, fname):
    """fix ave/time writing the compute's global vector every step (step 0 included)."""
    return ('fix v_%s all ave/time 1 1 1 c_%s file %s mode vector format " %%.17g"\n' %
            (cid, cid, fname))


def print_vector(cid, fname, n=13):
    """LAMMPS print command writing the compute's global vector at full precision."""
    items = " ".join("$(c_%s[%d]:%%.17g)" % (cid, k) for k in range(1, n + 1))
    return 'print "%s" file %s screen no\n' % (items, fname)


def read_dump(path, step):
    """Columns and rows (as floats) of the snapshot of `step` in a LAMMPS text dump."""
    with open(path) as f:
        lines = f.read().split("\n")
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            st = int(lines[k + 1])
            k += 2
            n = None
            while not lines[k].startswith(("ITEM: ATOMS", "ITEM: ENTRIES")):
                if lines[k].startswith("ITEM: NUMBER OF"):
                    n = int(lines[k + 1])
                k += 1
            cols = lines[k].split()[2:]
            rows = [[float(x) for x in lines[k + 1 + r].split()] for r in range(n)]
            k += 1 + n
            if st == step:
                return cols, rows
        else:
            k += 1
    fail("no step %d in %s" % (step, path))


def read_csv(path):
    with open(path) as f:
        head = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    return head, rows


def table_csv(path):
    """key -> value of the first state column of rollkin-analyze's table.csv."""
    out = {}
    with open(path) as f:
        f.readline()
        for line in f:
            key = line.split(",")[0]
            out[key] = float(line.rstrip("\n").rsplit(",", 1)[1])
    return out


# ---------------------------------------------------------------------------------------------
# the packings (seeded)

def write_data(path, dim, nx, ny, nz, seed, spacing=1.0, dmin=0.85, dmax=1.15, tilt=False):
    rng = random.Random(seed)
    atoms = []
    k = 0
    for ix in range(nx):
        for iy in range(ny):
            for iz in (range(nz) if dim == 3 else [0]):
                k += 1
                d = rng.uniform(dmin, dmax)
                x = (ix + 0.5) * spacing + rng.uniform(-0.05, 0.05)
                y = (iy + 0.5) * spacing + rng.uniform(-0.05, 0.05)
                z = (iz + 0.5) * spacing + rng.uniform(-0.05, 0.05) if dim == 3 else 0.0
                v = [rng.uniform(-0.1, 0.1) for _ in range(3)]
                w = [rng.uniform(-0.3, 0.3) for _ in range(3)]
                if dim == 2:
                    v[2] = 0.0
                    w[0] = w[1] = 0.0
                atoms.append((k, d, x, y, z, v, w))
    with open(path, "w") as f:
        f.write("rollkin test packing (seed %d)\n\n%d atoms\n1 atom types\n\n" % (seed, len(atoms)))
        f.write("0 %r xlo xhi\n0 %r ylo yhi\n" % (nx * spacing, ny * spacing))
        f.write("0 %r zlo zhi\n" % (nz * spacing) if dim == 3 else "-0.5 0.5 zlo zhi\n")
        if tilt:
            f.write("0.0 0.0 0.0 xy xz yz\n")
        f.write("\nAtoms # sphere\n\n")
        for (k, d, x, y, z, v, w) in atoms:
            f.write("%d 1 %r 1.0 %r %r %r\n" % (k, d, x, y, z))
        f.write("\nVelocities\n\n")
        for (k, d, x, y, z, v, w) in atoms:
            f.write("%d %r %r %r %r %r %r\n" % (k, v[0], v[1], v[2], w[0], w[1], w[2]))


# The cases. Box rates are constant (fix deform ... vel), so that a rerun from the final data file
# has the same h_rate as the run that wrote it.
CASES = {
    3: dict(
        header="dimension 3\n",
        pair="pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0\npair_coeff * *\n",
        fixes="fix nve all nve/sphere\n"
              "fix def all deform 1 x vel -0.7 y vel -0.7 z vel -0.7 remap x\n",
        box_rate=["-0.7", "-0.7", "-0.7"],
        remap="x",
        rate=0.1,
        pair_local="p5 p6 p7 p8 p9 p10 dist",
    ),
    2: dict(
        header="dimension 2\n",
        pair="pair_style granular\npair_coeff * * hooke 2000 50 tangential linear_history 571 "
             "1.0 0.5 rolling sds 500 20 0.2\n",
        fixes="fix nve all nve/sphere\nfix e2d all enforce2d\n"
              "fix def all deform 1 xy vel 0.5 y vel -0.4 remap v\n",
        box_rate=["0", "-0.4", "0", "0", "0", "0.5"],
        remap="v",
        rate=0.1,
        pair_local="p10 p11 p12 dist",
    ),
}
STEPS = 300  # the fixture runs STEPS - 2 steps, then 2 with dumps every step
TRAJECTORY_STEPS = 60


def header(dim, newton="on"):
    return ("units lj\natom_style sphere\n" + CASES[dim]["header"] +
            "boundary p p p\nnewton %s\ncomm_modify vel yes\n" % newton)


def computes(dim):
    c = CASES[dim]
    s = "compute r all rollkin/contacts rate %g\n" % c["rate"]
    if c["remap"] == "x":
        s += "compute ra all rollkin/contacts rate %g affine yes modes yes\n" % c["rate"]
    else:
        s += "compute ra all rollkin/contacts rate %g modes yes\n" % c["rate"]
    return s


def thermo():
    return ("thermo_style custom step atoms c_r[1] c_r[4] c_r[6] c_ra[1]\n"
            "thermo_modify norm no\nthermo 100\n")


def setup(dim):
    d = workdir("setup%dd" % dim)
    c = CASES[dim]
    if dim == 3:
        write_data(os.path.join(d, "start.data"), 3, 7, 7, 8, seed=20261212)
    else:
        write_data(os.path.join(d, "start.data"), 2, 20, 20, 1, seed=20261213, tilt=True)
    inp = (header(dim) + "read_data start.data\n" + c["pair"] +
           "neighbor 0.2 bin\nneigh_modify delay 0 every 1 check yes\ntimestep 0.001\n" +
           c["fixes"] + computes(dim) +
           "compute pa all property/local patom1 patom2 cutoff radius\n" + thermo() +
           "run %d\n" % (STEPS - 2) +
           "dump a all custom 1 atoms.dump id radius x y z ix iy iz vx vy vz omegax omegay omegaz\n"
           "dump_modify a format float %.17g\n"
           "dump c all local 1 pairs.dump c_pa[1] c_pa[2]\n"
           "dump r all local 1 insitu_r.dump c_r[*]\ndump_modify r format float %.17g\n"
           "dump ra all local 1 insitu_ra.dump c_ra[*]\ndump_modify ra format float %.17g\n"
           "run 2\n" + print_vector("r", "vec_r.txt") + print_vector("ra", "vec_ra.txt") +
           "write_data final.data\n")
    with open(os.path.join(d, "in.setup"), "w") as f:
        f.write(inp)
    lammps("in.setup", d)
    with open(os.path.join(d, "case.txt"), "w") as f:  # for the direct library check (C++)
        f.write("rate %r\nremap %s\nbox_rate %s\n" % (c["rate"], c["remap"],
                                                      " ".join((c["box_rate"] + ["0"] * 6)[:6])))
    v = read_vector(os.path.join(d, "vec_r.txt"))
    check(v[0] > 300, "the fixture run has only %d contacts" % v[0])
    print("setup%dd: %d contacts among %d particles, 2M/N = %.4f, mean |T3|/(D e) = %.5g" %
          (dim, v[0], v[1], v[3], v[5]))
    # The final state again, serially, with LAMMPS's compute pair/local beside ours: the
    # reference of mpi*, pair_local* and route_a. At the end of a step LAMMPS's ghosts hold
    # half-step velocities (pair/local would use them); at step 0 of a run they are current.
    extra = ("compute pl all pair/local %s cutoff radius\n" % c["pair_local"] +
             "dump p all local 1 rerun_pl.dump c_pa[1] c_pa[2] c_pl[*]\n"
             "dump_modify p format float %.17g\n"
             "dump r all local 1 rerun_insitu.dump c_r[*]\ndump_modify r format float %.17g\n"
             "dump a all custom 1 rerun_atoms.dump id radius x y z vx vy vz omegax omegay omegaz\n"
             "dump_modify a format float %.17g\n")
    with open(os.path.join(d, "in.rerun"), "w") as f:
        f.write(rerun_input(dim, extra=extra))
    lammps("in.rerun", d, extra=["-var", "tag", "np1_on"])


def rerun_input(dim, newton="on", extra="", vector_files=True):
    """The fixture's final state again, evaluated at step 0 of a 1-step run (run 0 would leave
    fix deform's box rate h_rate at 0: it divides by the run's length)."""
    c = CASES[dim]
    data = os.path.join(ARGS.work, "setup%dd" % dim, "final.data")
    s = (header(dim, newton) + "read_data %s\n" % data + c["pair"] +
         "neighbor 0.2 bin\ntimestep 0.001\n" + c["fixes"] + computes(dim) +
         "compute pa all property/local patom1 patom2 cutoff radius\n" + extra + thermo())
    if vector_files:
        s += vector_fix("r", "vec_r_${tag}.txt") + vector_fix("ra", "vec_ra_${tag}.txt")
    return s + "run 1\n"


def main_with(doc, cases, options=()):
    """Parse the command line (the case, --work, --lmp, --mpirun and `options`: (flag, default,
    help) triples) into ARGS and run the case."""
    ap = argparse.ArgumentParser(description=doc.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--work", required=True)
    ap.add_argument("--lmp", required=True, help="rollkin-lmp")
    ap.add_argument("--mpirun", default="mpirun")
    for flag, default, text in options:
        ap.add_argument(flag, required=default is None, default=default, help=text)
    ARGS.__dict__.update(vars(ap.parse_args()))
    if ARGS.case not in cases:
        fail("unknown case " + ARGS.case)
    os.makedirs(ARGS.work, exist_ok=True)
    # Open MPI polls while it waits; on a machine whose cores are busy with other jobs two
    # polling ranks crawl (10x). Yielding costs little here (a few hundred atoms).
    os.environ.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")
    cases[ARGS.case]()
    print("ok")
