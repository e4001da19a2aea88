#!/usr/bin/env python3
"""Cost of compute rollkin/contacts inside a LAMMPS run (docs/lammps.md, "Performance").

Builds a dense frictional packing of 4,096 spheres (the test suite's seeded generator, then a
compression with fix deform), then times runs of N steps on it, serially and with 2 ranks:
  none     the compute is defined but never invoked (the plain LAMMPS step)
  every 1  its global vector is evaluated every step (fix ave/time 1 1 1), timing yes
  every 100 the same every 100 steps
Each run is repeated (--repeat, default 3) and the median repetition is reported (the machine
may be shared; the fastest too, for comparison with earlier rounds). For each run: LAMMPS's
loop time, the compute's own time inside the loop (its last vector entry with `timing yes`, the
maximum over the ranks, at the last step minus at step 0, whose evaluation is in the setup), the
time per particle-step, the compute's share of the rest of the step (compute / (loop - compute),
same run) and the loop time over the same-rank-count "none" loop time (same invocation of this
script). With --before OTHER_LMP the two binaries run in turn, repetition by repetition (before,
then --lmp), on the same inputs, and each is reported; --taskset CPUS pins the 1-rank runs
(`taskset -c CPUS`), --reuse keeps a packing already in --work.

  python3 overhead.py --lmp build/release/examples/lammps/rollkin-lmp [--steps 1000] [--repeat 3]
                      [--work DIR] [--ranks 1,2] [--before OTHER_LMP] [--taskset 1] [--reuse]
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


def lammps(args, lmp, inp, work, np):
    cmd = [lmp, "-in", inp, "-log", "log.%s.np%d" % (inp, np), "-echo", "none", "-screen", "none"]
    if np > 1:
        cmd = [args.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(np)] + cmd
    elif args.taskset:
        cmd = ["taskset", "-c", args.taskset] + cmd
    # Open MPI's ranks poll while they wait; on shared cores yielding keeps them from starving
    env = dict(os.environ)
    env.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")
    subprocess.run(cmd, cwd=work, check=True, env=env)
    with open(os.path.join(work, "log.%s.np%d" % (inp, np))) as f:
        return f.read()


def median(values):
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--before", help="a second rollkin-lmp, run in turn with --lmp")
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--work", default="overhead_work")
    ap.add_argument("--ranks", default="1,2", help="rank counts to run, comma-separated")
    ap.add_argument("--taskset", help="CPU list for the 1-rank runs (taskset -c)")
    ap.add_argument("--reuse", action="store_true", help="keep --work's packed.data if there is one")
    args = ap.parse_args()
    if args.steps <= 0 or args.steps % 100:
        ap.error("--steps must be a positive multiple of 100 (thermo and fix ave/time 100)")
    binaries = ([("before", os.path.abspath(args.before))] if args.before else []) + \
        [("after" if args.before else "", os.path.abspath(args.lmp))]  # the runs start in --work
    os.makedirs(args.work, exist_ok=True)
    n = 16
    if not (args.reuse and os.path.exists(os.path.join(args.work, "packed.data"))):
        lammps_fixture.write_data(os.path.join(args.work, "start.data"), 3, n, n, n, seed=4096)
        with open(os.path.join(args.work, "in.pack"), "w") as f:
            f.write(HEADER + "read_data start.data\n" + PAIR + "neighbor 0.2 bin\n"
                    "timestep 0.001\nfix nve all nve/sphere\n"
                    "fix def all deform 1 x erate -0.05 y erate -0.05 z erate -0.05 remap x\n"
                    "thermo 1000\nrun 3000\nwrite_data packed.data\n")
        lammps(args, binaries[-1][1], "in.pack", args.work, 1)
    runs = {}  # (binary, np, label) -> [(loop, compute, contacts)] per repetition
    configs = (("none", 0), ("every 1", 1), ("every 100", 100))
    ranks = [int(r) for r in args.ranks.split(",")]
    for np in ranks:
        for label, every in configs:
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
            for _ in range(max(1, args.repeat)):
                for name, lmp in binaries:
                    log = lammps(args, lmp, inp, args.work, np)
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
                    runs.setdefault((name, np, label), []).append((loop, comp, contacts))
    natoms = n ** 3
    print("spheres %d, %d steps per run, median (and fastest) of %d%s" %
          (natoms, args.steps, args.repeat, ", binaries in turn" if args.before else ""))
    print("%-6s %5s %-10s %9s %9s %11s %9s %8s %9s %8s" %
          ("binary", "ranks", "compute", "loop s", "compute s", "ns/(p*step)", "contacts", "share",
           "loop/none", "fastest"))
    for name, _ in binaries:
        for np in ranks:
            base = median([r[0] for r in runs[(name, np, "none")]])
            for label, _ in configs:
                reps = runs[(name, np, label)]
                loop, comp = median([r[0] for r in reps]), median([r[1] for r in reps])
                shares = [c / (l - c) if l > c else float("nan") for l, c, _ in reps]
                best = min(reps)
                fastest = best[1] / (best[0] - best[1]) if best[0] > best[1] else float("nan")
                contacts = reps[-1][2]
                print("%-6s %5d %-10s %9.3f %9.3f %11.1f %9s %7.1f%% %9.2f %7.1f%%" %
                      (name or "-", np, label, loop, comp, loop / (natoms * args.steps) * 1e9,
                       contacts if contacts else "-", 100 * median(shares), loop / base,
                       100 * fastest))

if __name__ == "__main__":
    main()
