#!/usr/bin/env python3
"""Cost of compute rollkin/contacts inside a LAMMPS run (docs/lammps.md, "Performance").

Builds a dense frictional packing of 4,096 spheres (the test suite's seeded generator, then a
compression with fix deform), then times runs of N steps on it, serially and with 2 ranks:
  none     the compute is defined but never invoked (the plain LAMMPS step)
  every 1  its global vector is evaluated every step (fix ave/time 1 1 1), timing yes
  every 100 the same every 100 steps
Each run is repeated (--repeat, default 3) and the fastest repetition is kept: the machine may
be shared. For each run: LAMMPS's loop time, the compute's own time inside the loop (its last
vector entry with `timing yes`, the maximum over the ranks, at the last step minus at step 0,
whose evaluation is in the setup), the time per particle-step, the compute's share of
the rest of the step (compute / (loop - compute), same run) and the loop time over the
same-rank-count "none" loop time (same invocation of this script).

  python3 overhead.py --lmp build/release/examples/lammps/rollkin-lmp [--steps 1000] [--repeat 3]
                      [--work DIR] [--ranks 1,2]
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
import lammps_fixture  # noqa: E402  (write_data: the seeded packing)

HEADER = "units lj\natom_style sphere\nboundary p p p\ncomm_modify vel yes\n"
PAIR = "pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0\npair_coeff * *\n"


def lammps(args, inp, work, np):
    cmd = [args.lmp, "-in", inp, "-log", "log.%s.np%d" % (inp, np), "-echo", "none",
           "-screen", "none"]
    if np > 1:
        cmd = [args.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(np)] + cmd
    # Open MPI's ranks poll while they wait; on shared cores yielding keeps them from starving
    env = dict(os.environ)
    env.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")
    subprocess.run(cmd, cwd=work, check=True, env=env)
    with open(os.path.join(work, "log.%s.np%d" % (inp, np))) as f:
        return f.read()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--work", default="overhead_work")
    ap.add_argument("--ranks", default="1,2", help="rank counts to run, comma-separated")
    args = ap.parse_args()
    args.lmp = os.path.abspath(args.lmp)  # the runs start in --work
    if args.steps <= 0 or args.steps % 100:
        ap.error("--steps must be a positive multiple of 100 (thermo and fix ave/time 100)")
    os.makedirs(args.work, exist_ok=True)
    n = 16
    lammps_fixture.write_data(os.path.join(args.work, "start.data"), 3, n, n, n, seed=4096)
    with open(os.path.join(args.work, "in.pack"), "w") as f:
        f.write(HEADER + "read_data start.data\n" + PAIR + "neighbor 0.2 bin\n"
                "timestep 0.001\nfix nve all nve/sphere\n"
                "fix def all deform 1 x erate -0.05 y erate -0.05 z erate -0.05 remap x\n"
                "thermo 1000\nrun 3000\nwrite_data packed.data\n")
    lammps(args, "in.pack", args.work, 1)
    rows = []
    for np in [int(r) for r in args.ranks.split(",")]:
        for label, every in (("none", 0), ("every 1", 1), ("every 100", 100)):
            inp = "in.%s" % label.replace(" ", "")
            s = (HEADER + "read_data packed.data\n" + PAIR + "neighbor 0.2 bin\n"
                 "timestep 0.001\nfix nve all nve/sphere\n"
                 "fix def all deform 1 x erate -0.01 y erate -0.01 z erate -0.01 remap x\n"
                 "compute r all rollkin/contacts rate 0.01 timing yes\nthermo_style custom step\n"
                 "thermo %d\n" % args.steps)
            if every:
                s += "fix avg all ave/time %d 1 %d c_r[1] c_r[14]\n" % (every, every)
                s += "thermo_style custom step f_avg[1] f_avg[2]\n"
            s += "run %d\n" % args.steps
            with open(os.path.join(args.work, inp), "w") as f:
                f.write(s)
            best = None
            for _ in range(max(1, args.repeat)):
                log = lammps(args, inp, args.work, np)
                loop = float(re.search(r"Loop time of ([0-9.eE+-]+) on", log).group(1))
                comp, contacts = 0.0, 0
                if every:
                    def at(step):
                        return [l.split() for l in log.splitlines()
                                if re.match(r"^\s+%d\s" % step, l)][-1]
                    # the compute's seconds at the last step minus those at step 0: the first
                    # evaluation (allocating the buffers) is in LAMMPS's setup, outside the loop
                    last, first = at(args.steps), at(0)
                    contacts, comp = int(float(last[1])), float(last[2]) - float(first[2])
                if best is None or loop < best[2]:
                    best = (np, label, loop, comp, contacts)
            rows.append(best)
    natoms = n ** 3
    print("spheres %d, %d steps per run, fastest of %d" % (natoms, args.steps, args.repeat))
    print("%5s %-10s %9s %9s %11s %9s %8s %9s" % ("ranks", "compute", "loop s", "compute s",
                                                 "ns/(p*step)", "contacts", "share",
                                                 "loop/none"))
    base = {np: loop for np, label, loop, _, _ in rows if label == "none"}
    for np, label, loop, comp, contacts in rows:
        share = comp / (loop - comp) if loop > comp else float("nan")
        print("%5d %-10s %9.3f %9.3f %11.1f %9s %7.1f%% %9.2f" %
              (np, label, loop, comp, loop / (natoms * args.steps) * 1e9,
               contacts if contacts else "-", 100 * share, loop / base[np]))


if __name__ == "__main__":
    main()
