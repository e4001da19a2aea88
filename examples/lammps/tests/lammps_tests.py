#!/usr/bin/env python3
"""LAMMPS-based tests of compute rollkin/contacts and rollkin-analyze (ctest lammps.*).

Each test case is a sub-command. The cases write their own inputs and data (seeded), run
rollkin-lmp (serial and under mpirun), Debian's stock lmp (Route A) and rollkin-analyze, and
compare the numbers. Standard library only.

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
import argparse
import math
import os
import shutil
import subprocess

from lammps_fixture import *  # noqa: F401,F403  (helpers, CASES, ARGS, setup)


# ---------------------------------------------------------------------------------------------
# the cases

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


def analyze_cmd(dim, out, extra=()):
    s = os.path.join(ARGS.work, "setup%dd" % dim)
    return [ARGS.analyze, "--out", out, "--quiet", "--strain-rate", str(CASES[dim]["rate"])] + \
        list(extra) + ["lammps", "--atoms", os.path.join(s, "atoms.dump"), "--contacts",
                       os.path.join(s, "pairs.dump"), "--step", str(STEPS)]


VECTOR_KEYS = [(0, "contacts"), (1, "particles"), (2, "effective_particles"), (3, "coordination"),
               (4, "effective_coordination"), (5, "type3_mean_mag"), (6, "type3_std_mag"),
               (7, "type1_mean_mag"), (8, "type1_std_mag"), (9, "twist_mean_mag"),
               (10, "twist_std_mag"), (11, "type3_abs_mean"), (12, "not_ok")]


def insitu_rows(path, step):
    """Per-contact rows of the compute's dump local, keyed by (id_p, id_q)."""
    cols, rows = read_dump(path, step)
    return {(int(r[0]), int(r[1])): r for r in rows}


def case_analyze(dim):
    d = workdir("analyze%dd" % dim)
    s = os.path.join(ARGS.work, "setup%dd" % dim)
    c = CASES[dim]
    # The default compute r: the velocities as LAMMPS communicates them. Under remap x that is
    # v with no box rate; under remap v an image moves with v + Hdot m (--box-rate).
    variants = {"r": [] if c["remap"] == "x" else ["--box-rate"] + c["box_rate"],
                "ra": (["--box-rate"] + c["box_rate"] +
                       (["--velocities", "fluctuating"] if c["remap"] == "x" else []))}
    for cid, extra in variants.items():
        out = os.path.join(d, cid)
        run(analyze_cmd(dim, out, extra), d)
        t = table_csv(os.path.join(out, "table.csv"))
        ref = read_vector(os.path.join(s, "vec_%s.txt" % cid))
        for k, key in VECTOR_KEYS:
            if dim == 2 and key.startswith(("twist", "type1")):
                continue  # 3D rows of the table (2D Type 1 is compared contact by contact)
            got = t[key]
            check(close(got, ref[k], 1e-9, 1e-12),
                  "%dD %s: rollkin-analyze %s = %.10g, in-situ c_%s[%d] = %.17g" %
                  (dim, cid, key, got, cid, k + 1, ref[k]))
        # contact by contact (the CSV holds 10 significant digits)
        head, rows = read_csv(os.path.join(out, "contacts_step_%d.csv" % STEPS))
        col = {h: i for i, h in enumerate(head)}
        mine = insitu_rows(os.path.join(s, "insitu_%s.dump" % cid), STEPS)
        check(len(rows) == len(mine), "%d contacts in the CSV, %d in situ" % (len(rows), len(mine)))
        ax = "xyz"[:dim]
        worst = 0.0
        for r in rows:
            p, q = int(r[col["id_p"]]), int(r[col["id_q"]])
            if (p, q) in mine:
                m, sign = mine[(p, q)], 1.0
            else:
                check((q, p) in mine, "contact %d-%d of the CSV is not in situ" % (p, q))
                m, sign = mine[(q, p)], -1.0  # p and q swapped: def_t flips, the rest is order-free
            pairs = [(float(r[col["def_n"]]), m[6])]
            pairs += [(float(r[col["def_t_" + a]]), sign * m[7 + i]) for i, a in enumerate(ax)]
            pairs += [(float(r[col["type1xn_" + a]]), m[10 + i]) for i, a in enumerate(ax)]
            pairs += [(float(r[col["type3_" + a]]), m[14 + i]) for i, a in enumerate(ax)]
            if dim == 3:
                pairs.append((float(r[col["twist"]]), m[13]))
            if cid == "ra" and sign > 0:
                # the objective modes (normal, sliding, rolling, twist; same basis for the same
                # p). The rigid ones depend on which periodic copy of the pair is taken: the
                # compute takes the ghost, the analyser p's copy in the box and q's image.
                modes = [h for h in head if h.startswith("mode_")][:3 if dim == 2 else 6]
                pairs += [(float(r[col[h]]), m[17 + i]) for i, h in enumerate(modes)]
            for a, b in pairs:
                check(close(a, b, 1e-8, 1e-9), "%dD %s contact %d-%d: CSV %.10g, in situ %.17g" %
                      (dim, cid, p, q, a, b))
                worst = max(worst, abs(a - b))
        print("analyze%dd %s: table = in-situ vector (1e-9), %d contacts one by one "
              "(largest difference %.1e)" % (dim, cid, len(rows), worst))
    # increments from two snapshots (steps STEPS-1 -> STEPS) against the rates at STEPS-1
    rates = os.path.join(d, "rates_prev")
    incr = os.path.join(d, "incr")
    sprev = os.path.join(ARGS.work, "setup%dd" % dim)
    base = [ARGS.analyze, "--quiet", "--strain-rate", str(c["rate"])]
    files = ["--atoms", os.path.join(sprev, "atoms.dump"), "--contacts",
             os.path.join(sprev, "pairs.dump"), "--step", str(STEPS - 1)]
    run(base + ["--out", rates] + variants["ra"] + ["lammps"] + files, d)
    run(base + ["--out", incr, "--dt", "0.001", "lammps"] + files + ["--step2", str(STEPS)], d)
    tr = table_csv(os.path.join(rates, "table.csv"))
    ti = table_csv(os.path.join(incr, "table.csv"))
    check(tr["contacts"] == ti["contacts"], "increments and rates: different contacts")
    for key in ("type3_mean_mag",) + (("type1_mean_mag", "twist_mean_mag") if dim == 3 else ()):
        check(close(tr[key], ti[key], 0.02),
              "%dD: %s from increments %.6g, from rates %.6g (dt = 0.001)" %
              (dim, key, ti[key], tr[key]))
    print("analyze%dd: increments over one step / dt agree with the rates: mean |T3| %.6g vs %.6g"
          % (dim, ti["type3_mean_mag"], tr["type3_mean_mag"]))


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


def case_periodic_pair():
    """Two spheres touching across x = 0 in a deforming box; closed-form rates (theory §3.6)."""
    d = workdir("periodic_pair")
    r1, r2 = 0.5, 0.4
    x1, x2 = [0.45, 5.0, 5.0], [9.6, 5.05, 4.97]
    v1, v2 = [0.02, -0.01, 0.03], [0.0, 0.1, -0.02]
    w1, w2 = [0.1, -0.2, 0.3], [-0.3, 0.05, 0.2]
    L, vel = 10.0, 0.8  # box edge, fix deform x vel (Hdot_xx)
    with open(os.path.join(d, "two.data"), "w") as f:
        f.write("two spheres across the boundary\n\n2 atoms\n1 atom types\n\n"
                "0 %r xlo xhi\n0 %r ylo yhi\n0 %r zlo zhi\n\nAtoms # sphere\n\n" % (L, L, L))
        f.write("1 1 %r 1.0 %r %r %r\n2 1 %r 1.0 %r %r %r\n" % (2 * r1, *x1, 2 * r2, *x2))
        f.write("\nVelocities\n\n1 %r %r %r %r %r %r\n2 %r %r %r %r %r %r\n" % (*v1, *w1, *v2, *w2))
    for remap, affine in (("v", "no"), ("x", "yes")):
        s = ("units lj\natom_style sphere\nboundary p p p\ncomm_modify vel yes\n"
             "read_data two.data\npair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0\n"
             "pair_coeff * *\ntimestep 0.001\nfix nve all nve/sphere\n"
             "fix def all deform 1 x vel %r remap %s\n" % (vel, remap) +
             "compute r all rollkin/contacts affine %s\n" % affine +
             "compute pa all property/local patom1 patom2 cutoff radius\n"
             "dump r all local 1 insitu.%s.dump c_r[*]\ndump_modify r format float %%.17g\n" % remap +
             "dump c all local 1 pairs.%s.dump c_pa[1] c_pa[2]\n" % remap +
             "dump a all custom 1 atoms.%s.dump id radius x y z vx vy vz omegax omegay omegaz\n" % remap +
             "dump_modify a format float %.17g\nthermo_style custom step c_r[1]\nrun 1\n")
        with open(os.path.join(d, "in." + remap), "w") as f:
            f.write(s)
        lammps("in." + remap, d)
        # closed form with p = atom 2 at x2, q = the image of atom 1 at x1 + (L, 0, 0)
        xq = [x1[0] + L, x1[1], x1[2]]
        l = [xq[k] - x2[k] for k in range(3)]
        ell = math.sqrt(sum(a * a for a in l))
        n = [a / ell for a in l]
        delta = r1 + r2 - ell
        ap, aq = r2 - delta / 2, r1 - delta / 2  # lever lengths (p = atom 2, q = atom 1)
        if remap == "v":  # the image moves with the box: v1 + Hdot (1, 0, 0)
            vq, vp = [v1[0] + vel, v1[1], v1[2]], list(v2)
        else:  # affine yes: every centre moves at v + L x, L = diag(vel / L, 0, 0)
            vq = [v1[0] + vel / L * xq[0], v1[1], v1[2]]
            vp = [v2[0] + vel / L * x2[0], v2[1], v2[2]]
        cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                              a[0] * b[1] - a[1] * b[0]]
        rp = [ap * a for a in n]
        rq = [-aq * a for a in n]
        dv = [vq[k] + cross(w1, rq)[k] - vp[k] - cross(w2, rp)[k] for k in range(3)]
        dn = sum(dv[k] * n[k] for k in range(3))
        dt = [dv[k] - dn * n[k] for k in range(3)]
        wrel = [w1[k] - w2[k] for k in range(3)]
        t1 = cross(wrel, n)
        twist = sum(wrel[k] * n[k] for k in range(3))
        rstar = r2 * r1 / (r2 + r1)
        t3 = [rstar * t1[k] + 0.5 * (r2 - r1) / (r2 + r1) * dt[k] for k in range(3)]
        expect = {"def_n": dn, "def_t": dt, "type1xn": t1, "twist": twist, "type3": t3}
        _, rows = read_dump(os.path.join(d, "insitu.%s.dump" % remap), 0)
        check(len(rows) == 1, "remap %s: %d contacts, expected the one across the boundary" %
              (remap, len(rows)))
        m = rows[0]
        sign = 1.0 if int(m[0]) == 2 else -1.0  # which atom the compute took as p
        got = {"def_n": m[6], "def_t": [sign * a for a in m[7:10]], "type1xn": m[10:13],
               "twist": m[13], "type3": m[14:17]}
        # 1e-10: LAMMPS's h_rate is a difference quotient, (hi_stop - lo_stop - L) / (N dt),
        # which gives 0.8 to about 1e-12 only
        for key, val in expect.items():
            a = val if isinstance(val, list) else [val]
            b = got[key] if isinstance(got[key], list) else [got[key]]
            for u, w in zip(a, b):
                check(close(u, w, 1e-10, 1e-12), "remap %s %s: closed form %.17g, compute %.17g" %
                      (remap, key, u, w))
        dn0 = sum((v1[k] - v2[k]) * n[k] for k in range(3))  # without the box's part
        check(abs(dn - dn0) > 0.05, "remap %s: the box rate should change the normal rate" % remap)
        # rollkin-analyze on the same dumps: the matching convention gives the same numbers
        out = os.path.join(d, "an_" + remap)
        extra = ["--box-rate", str(vel), "0", "0"]
        if remap == "x":
            extra += ["--velocities", "fluctuating"]
        run([ARGS.analyze, "--out", out, "--quiet"] + extra +
            ["lammps", "--atoms", "atoms.%s.dump" % remap, "--contacts", "pairs.%s.dump" % remap,
             "--step", "0"], d)
        head, csv = read_csv(os.path.join(out, "contacts_step_0.csv"))
        col = {h: i for i, h in enumerate(head)}
        row = csv[0]
        s2 = 1.0 if int(row[col["id_p"]]) == 2 else -1.0
        check(close(float(row[col["def_n"]]), dn, 1e-9, 1e-12), "analyze remap %s: def_n" % remap)
        for k, a in enumerate("xyz"):
            check(close(s2 * float(row[col["def_t_" + a]]), dt[k], 1e-9, 1e-12),
                  "analyze remap %s: def_t" % remap)
            check(close(float(row[col["type3_" + a]]), t3[k], 1e-9, 1e-12),
                  "analyze remap %s: type3" % remap)
        print("periodic_pair remap %s (affine %s): compute and rollkin-analyze equal the closed "
              "form; normal rate %.6g (%.6g of it from the box)" % (remap, affine, dn, dn - dn0))
    # affine yes under remap v is refused
    with open(os.path.join(d, "in.v")) as f:
        s = f.read().replace("affine no", "affine yes")
    with open(os.path.join(d, "in.bad"), "w") as f:
        f.write(s)
    p = run([ARGS.lmp, "-in", "in.bad", "-log", "none", "-echo", "none"], d, expect_ok=False)
    check(p.returncode != 0 and "affine yes is for fix deform remap x" in p.stdout,
          "affine yes with remap v was not refused:\n" + p.stdout[-2000:])
    print("periodic_pair: affine yes with remap v is refused")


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


def case_broken_cli():
    d = workdir("broken_cli")
    s = os.path.join(ARGS.work, "setup3d")
    with open(os.path.join(s, "atoms.dump")) as f:
        atoms = f.read().split("\n")
    with open(os.path.join(s, "pairs.dump")) as f:
        pairs = f.read().split("\n")

    def snapshot(lines, step):
        k = lines.index("ITEM: TIMESTEP", 0)
        while int(lines[k + 1]) != step:
            k = lines.index("ITEM: TIMESTEP", k + 1)
        n = int(lines[k + 3])
        return lines[k:k + 9 + n]

    a, c = snapshot(atoms, STEPS), snapshot(pairs, STEPS)
    cases = {
        "missing column": (a[:8] + [a[8].replace(" omegaz", "")] +
                           [" ".join(r.split()[:-1]) for r in a[9:]], c,
                           "atoms.dump:9: no column 'omegaz'"),
        "unknown id": (a, c[:9] + ["1 99999"] + c[10:], "pairs.dump:10: atom id 99999 is not in"),
        "NaN": (a[:11] + [" ".join(a[11].split()[:8] + ["nan"] + a[11].split()[9:])] + a[12:], c,
                "atoms.dump:12: column 'vx' is NaN"),
        "truncated": (a[:-5], c, "atoms.dump:%d: truncated" % (len(a) - 5)),
        "mismatched steps": (a, ["ITEM: TIMESTEP", "299"] + c[2:], "mismatched steps"),
    }
    for name, (atoms_text, pairs_text, message) in cases.items():
        sub = os.path.join(d, name.replace(" ", "_"))
        os.makedirs(sub)
        with open(os.path.join(sub, "atoms.dump"), "w") as f:
            f.write("\n".join(atoms_text) + "\n")
        with open(os.path.join(sub, "pairs.dump"), "w") as f:
            f.write("\n".join(pairs_text) + "\n")
        out = os.path.join(sub, "out")
        p = run([ARGS.analyze, "--out", out, "lammps", "--atoms", "atoms.dump", "--contacts",
                 "pairs.dump"], sub, expect_ok=False)
        check(p.returncode == 2, "%s: exit status %d, expected 2\n%s" % (name, p.returncode, p.stdout))
        check(message in p.stdout, "%s: message\n%s\nlacks '%s'" % (name, p.stdout, message))
        check(not os.path.exists(out), "%s: the output folder was created" % name)
        print("broken_cli %s: %s" % (name, p.stdout.strip().splitlines()[-1]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--work", required=True)
    ap.add_argument("--lmp", required=True, help="rollkin-lmp")
    ap.add_argument("--analyze", required=True, help="rollkin-analyze")
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--stock-lmp", default="lmp")
    ap.add_argument("--lib", default="", help="librollkin_lammps.so")
    ARGS.__dict__.update(vars(ap.parse_args()))
    cases = {"setup3d": lambda: setup(3), "setup2d": lambda: setup(2),
             "mpi3d": lambda: case_mpi(3), "mpi2d": lambda: case_mpi(2),
             "analyze3d": lambda: case_analyze(3), "analyze2d": lambda: case_analyze(2),
             "pair_local3d": lambda: case_pair_local(3), "pair_local2d": lambda: case_pair_local(2),
             "pair_styles": case_pair_styles, "trajectory": case_trajectory,
             "periodic_pair": case_periodic_pair, "route_a": case_route_a,
             "broken_cli": case_broken_cli}
    if ARGS.case not in cases:
        fail("unknown case " + ARGS.case)
    os.makedirs(ARGS.work, exist_ok=True)
    # Open MPI polls while it waits; on a machine whose cores are busy with other jobs two
    # polling ranks crawl (10x). Yielding costs little here (a few hundred atoms).
    os.environ.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")
    cases[ARGS.case]()
    print("ok")


if __name__ == "__main__":
    main()
