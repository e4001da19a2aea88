"""The lammps.* cases of compute rollkin/contacts in LAMMPS runs (lammps_tests.py's docstring
says what each checks): mpi3d / mpi2d, pair_local3d / pair_local2d, pair_styles, trajectory and
route_a, on the fixture runs' states (lammps_fixture.py). Standard library only."""
import math
import os

from lammps_fixture import (ARGS, CASES, TRAJECTORY_STEPS, check, close, computes, header, lammps,
                            read_dump, read_vector, rerun_input, workdir)


def insitu_rows(path, step):
    """Per-contact rows of the compute's dump local, keyed by (id_p, id_q)."""
    cols, rows = read_dump(path, step)
    return {(int(r[0]), int(r[1])): r for r in rows}


def case_mpi(dim):
    d = workdir("mpi%dd" % dim)
    for newton in ("on", "off"):
        with open(os.path.join(d, "in.%s" % newton), "w") as f:
            f.write(rerun_input(dim, newton))
    # np1_on is the fixture's rerun; serial newton off is in pair_styles (every style)
    runs = [("np2_on", 2, "on"), ("np2_off", 2, "off")] if dim == 3 else [("np2_off", 2, "off")]
    vec = {}
    for tag, np, newton in runs:
        lammps("in.%s" % newton, d, np=np, extra=["-var", "tag", tag])
        for cid in ("r", "ra"):
            vec[(cid, tag)] = read_vector(os.path.join(d, "vec_%s_%s.txt" % (cid, tag)), 0)
    setup_dir = os.path.join(ARGS.work, "setup%dd" % dim)
    runs.append(("np1_on", 1, "on"))
    for cid in ("r", "ra"):
        vec[(cid, "np1_on")] = read_vector(os.path.join(setup_dir, "vec_%s_np1_on.txt" % cid), 0)
    for cid in ("r", "ra"):
        ref = read_vector(os.path.join(ARGS.work, "setup%dd" % dim, "vec_%s.txt" % cid))
        for tag, np, newton in runs:
            v = vec[(cid, tag)]
            for k in (0, 1, 2, 12):
                check(v[k] == ref[k], "%s %s: entry %d is %r, the fixture run's %r" %
                      (cid, tag, k + 1, v[k], ref[k]))
            for k in range(3, 12):
                check(close(v[k], ref[k], 1e-12, 1e-13),
                      "%s %s: entry %d = %.17g, fixture run %.17g (not summation order)" %
                      (cid, tag, k + 1, v[k], ref[k]))
        worst = max(abs(vec[(cid, t)][k] - ref[k]) / max(abs(ref[k]), 1e-300)
                    for t, _, _ in runs for k in range(3, 12) if ref[k] != 0)
        print("mpi%dd %s: 1 and 2 ranks, newton on and off, and the fixture run agree; "
              "largest relative difference %.2e" % (dim, cid, worst))


def case_pair_local(dim):
    d = os.path.join(ARGS.work, "setup%dd" % dim)  # the fixture's rerun at step 0
    _, atoms = read_dump(os.path.join(d, "rerun_atoms.dump"), 0)
    omega = {int(a[0]): a[8:11] for a in atoms}
    _, pl = read_dump(os.path.join(d, "rerun_pl.dump"), 0)
    mine = insitu_rows(os.path.join(d, "rerun_insitu.dump"), 0)
    check(len(pl) == len(mine), "pair/local has %d contacts, rollkin/contacts %d" % (len(pl), len(mine)))
    worst = 0.0
    for row in pl:
        i, j = int(row[0]), int(row[1])  # patom1 = i, patom2 = j: p = j, q = i
        if (j, i) in mine:
            m, sign = mine[(j, i)], 1.0
        else:
            check((i, j) in mine, "pair %d-%d of pair/local is missing" % (i, j))
            m, sign = mine[(i, j)], -1.0
        l = [sign * m[2 + a] for a in range(3)]  # x_i - x_j
        dist = math.sqrt(sum(x * x for x in l))
        pairs = [(dist, row[-1])]
        if dim == 2:  # pair granular: p10-p12 = x_i - x_j
            pairs += [(l[a], row[2 + a]) for a in range(3)]
        else:  # gran/hooke/history: p5-p7 = vn, p8-p10 = vt (v_i - v_j, no rotation)
            n = [x / dist for x in l]  # from j to i
            pairs += [(m[6] * n[a], row[2 + a]) for a in range(3)]
            # vt = def_t + (a_i w_i + a_j w_j) x n, lever lengths a = r - overlap/2 (theory §3.6)
            delta = m[5]
            radius = {int(a[0]): a[1] for a in atoms}
            ai, aj = radius[i] - delta / 2, radius[j] - delta / 2
            w = [ai * omega[i][k] + aj * omega[j][k] for k in range(3)]
            wxn = [w[1] * n[2] - w[2] * n[1], w[2] * n[0] - w[0] * n[2], w[0] * n[1] - w[1] * n[0]]
            pairs += [(sign * m[7 + a] + wxn[a], row[5 + a]) for a in range(3)]
        for a, b in pairs:
            check(close(a, b, 1e-12, 1e-13), "%dD contact %d-%d: rollkin %.17g, pair/local %.17g" %
                  (dim, i, j, a, b))
            worst = max(worst, abs(a - b))
    print("pair_local%dd: %d contacts, %s: largest difference %.1e" %
          (dim, len(pl), "branch vector and distance" if dim == 2 else
           "normal and tangential relative velocity, distance", worst))


def case_pair_styles():
    d = workdir("pair_styles")
    styles = [("gran/hooke", "pair_style gran/hooke 2000 NULL 50 NULL 0.5 0\npair_coeff * *\n"),
              ("gran/hooke/history", CASES[3]["pair"]),
              ("gran/hertz/history", "pair_style gran/hertz/history 2000 NULL 50 NULL 0.5 0\n"
                                     "pair_coeff * *\n"),
              ("granular", "pair_style granular\npair_coeff * * hertz/material 1e4 0.3 0.3 "
                           "tangential mindlin NULL 1.0 0.5\n")]
    for newton in ("on", "off"):
        s = (header(3, newton) + "read_data ../setup3d/final.data\nneighbor 0.2 bin\n"
             "timestep 0.001\nfix nve all nve/sphere\n"
             "compute r all rollkin/contacts\ncompute ca all contact/atom\n"
             "compute cs all reduce sum c_ca\n"
             "thermo_style custom step c_r[1] c_cs\nthermo_modify norm no\n")
        for name, pair in styles:
            s += pair + "run 0\nprint \"%s $(c_r[1]) $(c_cs)\" append counts_${tag}.txt screen no\n" % name
        with open(os.path.join(d, "in.%s" % newton), "w") as f:
            f.write(s)
    # mpi3d has gran/hooke/history on 1 rank newton on and 2 ranks newton on and off; here every
    # style on 1 rank newton off (a pair with a periodic image is then listed twice) and 2 ranks
    # newton on
    for np, newton in ((1, "off"), (2, "on")):
        tag = "np%d_%s" % (np, newton)
        lammps("in.%s" % newton, d, np=np, extra=["-var", "tag", tag])
        with open(os.path.join(d, "counts_%s.txt" % tag)) as f:
            lines = [line.split() for line in f if line.strip()]
        check(len(lines) == 4, "%s: %d styles ran" % (tag, len(lines)))
        for name, m, two_m in lines:
            check(float(m) * 2 == float(two_m),
                  "%s %s: %s contacts, compute contact/atom counts %s/2" % (tag, name, m, two_m))
        print("pair_styles %s: %s" % (tag, ", ".join("%s %s" % (a, b) for a, b, _ in lines)))


def case_trajectory():
    d = workdir("trajectory")
    for with_compute in (False, True):
        s = (header(3) + "read_data ../setup3d/start.data\n" + CASES[3]["pair"] +
             "neighbor 0.2 bin\nneigh_modify delay 0 every 1 check yes\ntimestep 0.001\n" +
             CASES[3]["fixes"])
        if with_compute:
            s += (computes(3) + "dump r all local 1 insitu.${tag}.dump c_r[*]\n"
                  "fix avg all ave/time 1 1 1 c_r c_ra file vec.${tag}.txt mode vector\n"
                  "thermo_style custom step c_r[1] c_r[6] c_ra[6]\n")
        s += ("thermo 10\ndump a all custom 20 atoms.${tag}.dump id x y z vx vy vz omegax omegay "
              "omegaz fx fy fz tqx tqy tqz\ndump_modify a format float %%.17g sort id\n"
              "run %d\n" % TRAJECTORY_STEPS)
        with open(os.path.join(d, "in.%s" % ("with" if with_compute else "without")), "w") as f:
            f.write(s)
    for np in (1, 2):
        dumps = []
        for label in ("without", "with"):
            tag = "%s_np%d" % (label, np)
            lammps("in." + label, d, np=np, extra=["-var", "tag", tag])
            with open(os.path.join(d, "atoms.%s.dump" % tag)) as f:
                dumps.append(f.read())
        check(dumps[0] == dumps[1], "np %d: the trajectory changes when the compute is on" % np)
        check(len(dumps[0]) > 10000, "np %d: empty trajectory dump" % np)
        with open(os.path.join(d, "vec.with_np%d.txt" % np)) as f:
            # one block per evaluation: "step rows", then rows "index c_r[k] c_ra[k]"
            evaluations = sum(1 for line in f if len(line.split()) == 2 and line[0] != "#")
        check(evaluations == TRAJECTORY_STEPS + 1, "np %d: the compute ran %d times" % (np, evaluations))
        print("trajectory np %d: positions, velocities, spins, forces and torques over %d steps "
              "bitwise identical with and without the compute (evaluated every step: %d times, "
              "with dump local every step)" % (np, TRAJECTORY_STEPS, evaluations))


def case_route_a():
    d = workdir("route_a")
    loader = ('variable rollkin_lib string %s\n' % ARGS.lib +
              'python rollkin_load input 2 SELF v_rollkin_lib format ps here """\n'
              'def rollkin_load(lmpptr, path):\n'
              '    import ctypes\n'
              '    from lammps import lammps\n'
              '    if ctypes.CDLL(path).rollkin_lammps_register(lammps(ptr=lmpptr).lmp) != 0:\n'
              '        raise RuntimeError("rollkin: registration failed")\n'
              '"""\npython rollkin_load invoke\n')
    with open(os.path.join(d, "in.a"), "w") as f:
        f.write(loader + rerun_input(3))
    # lmp's embedded Python finds its library through the first python3 on PATH: Debian's must
    # come first (a pyenv or conda python3 there hides python3-lammps)
    env = dict(os.environ, PATH="/usr/bin:" + os.environ.get("PATH", ""))
    for np in (1, 2):
        lammps("in.a", d, np=np, exe=ARGS.stock_lmp, extra=["-var", "tag", "a%d" % np], env=env)
    for cid in ("r", "ra"):
        a1 = read_vector(os.path.join(d, "vec_%s_a1.txt" % cid), 0)
        b1 = read_vector(os.path.join(ARGS.work, "setup3d", "vec_%s_np1_on.txt" % cid), 0)
        check(a1 == b1, "stock lmp (Route A) %r, rollkin-lmp %r" % (a1, b1))
        a2 = read_vector(os.path.join(d, "vec_%s_a2.txt" % cid), 0)
        for k in range(13):
            check(close(a2[k], b1[k], 1e-12, 1e-13), "Route A on 2 ranks: entry %d %.17g, serial "
                  "%.17g" % (k + 1, a2[k], b1[k]))
    print("route_a: the stock lmp with librollkin_lammps.so gives rollkin-lmp's vectors bit for "
          "bit (serial) and to summation order on 2 ranks")
