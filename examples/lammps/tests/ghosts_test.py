#!/usr/bin/env python3
"""ctest lammps.ghosts: compute rollkin/contacts reads the ghosts' positions as LAMMPS
communicated them when no fix changes the box, and communicates its own copy when one does (fix
deform, here of rate 0, so that both see the same state): at step 0 of the fixture's final state
the local array and the vector are bitwise the same both ways, 1 and 2 ranks. Standard library
only; the helpers and the fixture (setup3d) are lammps_fixture.py's.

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


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--work", required=True)
    ap.add_argument("--lmp", required=True, help="rollkin-lmp")
    ap.add_argument("--mpirun", default="mpirun")
    ARGS.__dict__.update(vars(ap.parse_args()))
    os.environ.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")  # as lammps_tests.py
    case_ghosts()
    print("ok")


if __name__ == "__main__":
    main()
