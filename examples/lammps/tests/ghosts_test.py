#!/usr/bin/env python3
"""ctest lammps.ghosts: compute rollkin/contacts reads the ghosts' positions as LAMMPS
communicated them when no fix changed the box since, and communicates its own copy when one did
(fix deform, here of rate 0, so that both see the same state): at step 0 of the fixture's final
state the local array and the vector are bitwise the same both ways, 1 and 2 ranks. With fix
deform every 3 steps the ghosts are stale at the end of every third step only: at every step the
branch vectors equal those of the atoms' current positions. Standard library only; the helpers
and the fixture (setup3d) are lammps_fixture.py's.

  ghosts_test.py --work DIR --lmp rollkin-lmp [--mpirun mpirun]
"""
import argparse
import os

from lammps_fixture import *  # noqa: F401,F403  (helpers, CASES, ARGS)


def case_ghosts():
    """The ghosts' positions as LAMMPS communicated them (no box change) and the compute's own
    copy (a fix deform, here of rate 0, changes the box at the end of the step): at step 0 of the
    same state the local array and the vector are bitwise equal, 1 and 2 ranks."""
    d = workdir("ghosts")
    for label, fix in (("lammps", ""), ("copy", "fix def all deform 1 x erate 0 remap x\n")):
        s = (header(3) + "read_data ../setup3d/final.data\n" + CASES[3]["pair"] +
             "neighbor 0.2 bin\ntimestep 0.001\nfix nve all nve/sphere\n" + fix +
             "compute r all rollkin/contacts rate 0.1 modes yes\n" +
             vector_fix("r", "vec.${tag}.txt") +
             "dump r all local 1 insitu.${tag}.dump c_r[*]\ndump_modify r format float %.17g\n"
             "run 0\n")
        with open(os.path.join(d, "in." + label), "w") as f:
            f.write(s)
    for np in (1, 2):
        got = {}
        for label in ("lammps", "copy"):
            tag = "%s_np%d" % (label, np)
            lammps("in." + label, d, np=np, extra=["-var", "tag", tag])
            got[label] = (read_vector(os.path.join(d, "vec.%s.txt" % tag), 0),
                          sorted(read_dump(os.path.join(d, "insitu.%s.dump" % tag), 0)[1]))
        check(got["lammps"][0] == got["copy"][0], "np %d: the vectors differ" % np)
        check(got["lammps"][1] == got["copy"][1], "np %d: the local arrays differ" % np)
        check(len(got["copy"][1]) > 100, "np %d: %d contacts" % (np, len(got["copy"][1])))
        print("ghosts np %d: %d contacts, vector and local array bitwise the same with LAMMPS's "
              "ghost positions and with the compute's copy" % (np, len(got["copy"][1])))


def read_boxes(path):
    """Box edge lengths per step of a LAMMPS text dump (orthogonal box)."""
    boxes, lines = {}, open(path).read().split("\n")
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
        elif line.startswith("ITEM: BOX BOUNDS"):
            check("xy" not in line, "%s: a triclinic box" % path)
            boxes[step] = [float(lines[k + 1 + a].split()[1]) - float(lines[k + 1 + a].split()[0])
                           for a in range(3)]
    return boxes


def case_ghosts_every_third_step():
    """fix deform every 3 steps (remap x, a non-zero rate) changes the box at the end of steps
    3 and 6 only: there the ghosts' positions are those of the old box and the compute must use
    its own copy, at steps 1, 2, 4, 5 LAMMPS's. At every step each contact's branch vector equals
    x_q - x_p of the atoms' current positions (minimum image) to rounding; stale ghosts would be
    off by about the box change (1e-3), 1 and 2 ranks."""
    d = workdir("ghosts_every_third_step")
    s = (header(3) + "read_data ../setup3d/final.data\n" + CASES[3]["pair"] +
         "neighbor 0.2 bin\ntimestep 0.001\nfix nve all nve/sphere\n"
         "fix def all deform 3 x erate -0.05 y erate -0.05 z erate -0.05 remap x\n"
         "compute r all rollkin/contacts rate 0.1\n"
         "dump a all custom 1 atoms.${tag}.dump id x y z\n"
         "dump_modify a format float %.17g sort id\n"
         "dump r all local 1 insitu.${tag}.dump c_r[1] c_r[2] c_r[3] c_r[4] c_r[5]\n"
         "dump_modify r format float %.17g\nrun 6\n")
    with open(os.path.join(d, "in.every3"), "w") as f:
        f.write(s)
    for np in (1, 2):
        tag = "np%d" % np
        lammps("in.every3", d, np=np, extra=["-var", "tag", tag])
        boxes = read_boxes(os.path.join(d, "atoms.%s.dump" % tag))
        check(boxes[2] == boxes[1] and boxes[3] != boxes[2], "np %d: the box did not change at "
              "step 3 only" % np)
        worst, count = 0.0, 0
        for step in range(1, 7):
            _, atoms = read_dump(os.path.join(d, "atoms.%s.dump" % tag), step)
            x = {int(a[0]): a[1:4] for a in atoms}
            _, rows = read_dump(os.path.join(d, "insitu.%s.dump" % tag), step)
            for r in rows:
                xp, xq = x[int(r[0])], x[int(r[1])]
                for a in range(3):
                    L = boxes[step][a]
                    dl = xq[a] - xp[a]
                    dl -= L * round(dl / L)
                    worst = max(worst, abs(dl - r[2 + a]))
            count += len(rows)
        check(count > 600, "np %d: %d contacts" % (np, count))
        check(worst < 1e-12, "np %d: a branch vector differs from the current positions' by "
              "%.3g" % (np, worst))
        print("ghosts every third step np %d: %d contacts over 6 steps, branch vectors equal to the "
              "current positions' to %.2g" % (np, count, worst))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--work", required=True)
    ap.add_argument("--lmp", required=True, help="rollkin-lmp")
    ap.add_argument("--mpirun", default="mpirun")
    ARGS.__dict__.update(vars(ap.parse_args()))
    os.environ.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")  # as lammps_tests.py
    case_ghosts()
    case_ghosts_every_third_step()
    print("ok")


if __name__ == "__main__":
    main()
