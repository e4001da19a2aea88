#!/usr/bin/env python3
"""LAMMPS-based tests of compute rollkin/contacts and rollkin-analyze (ctest lammps.*).

Each test case is a sub-command. The cases write their own inputs and data (seeded), run
rollkin-lmp (serial and under mpirun), Debian's stock lmp (Route A) and rollkin-analyze, and
compare the numbers. Standard library only. The cases are in compute_cases.py, analyze_cases.py
and periodic_pair_case.py; the helpers and the fixture runs in lammps_fixture.py.

  setup3d / setup2d     the fixture runs: a frictional granular packing of a few hundred spheres
                        (3D: gran/hooke/history, fix deform compression, remap x) or disks (2D:
                        pair granular with rolling resistance, shear and compression of a
                        triclinic box, remap v); dumps of the last steps, the in-situ vectors,
                        and the final state as a data file for the reruns
  mpi3d / mpi2d         in-situ statistics of the same state on 1 rank, 2 ranks (newton on and
                        off), and at the end of the fixture run: equal to summation order
  analyze3d / analyze2d rollkin-analyze on the fixture's dumps: its table equals the in-situ
                        vector, contact by contact too; increments from two snapshots agree with
                        the rates to O(dt)
  pair_local3d / pair_local2d
                        LAMMPS's compute pair/local (velocities of gran/hooke/history; branch
                        vector of pair granular) against the compute's per-contact output
  pair_styles           the contact count equals compute contact/atom's for the four granular
                        pair styles, 1 rank newton off and 2 ranks newton on
  trajectory            the trajectory is bitwise the same with and without the compute
                        (evaluated every step, dump local every step), 1 and 2 ranks
  periodic_pair         two spheres touching across the periodic boundary of a deforming box:
                        closed-form values, remap v (image velocity) and remap x (affine yes)
  route_a               the stock lmp loading librollkin_lammps.so through its python command
  broken_cli            rollkin-analyze on broken dumps: exit status 2, file:line in the
                        message, nothing written
"""
from analyze_cases import case_analyze, case_broken_cli
from compute_cases import case_mpi, case_pair_local, case_pair_styles, case_route_a, case_trajectory
from lammps_fixture import main_with, setup
from periodic_pair_case import case_periodic_pair


def main():
    main_with(__doc__, {
        "setup3d": lambda: setup(3), "setup2d": lambda: setup(2),
        "mpi3d": lambda: case_mpi(3), "mpi2d": lambda: case_mpi(2),
        "analyze3d": lambda: case_analyze(3), "analyze2d": lambda: case_analyze(2),
        "pair_local3d": lambda: case_pair_local(3), "pair_local2d": lambda: case_pair_local(2),
        "pair_styles": case_pair_styles, "trajectory": case_trajectory,
        "periodic_pair": case_periodic_pair, "route_a": case_route_a,
        "broken_cli": case_broken_cli},
        [("--analyze", None, "rollkin-analyze"), ("--stock-lmp", "lmp", "Debian's lmp"),
         ("--lib", "", "librollkin_lammps.so")])


if __name__ == "__main__":
    main()
