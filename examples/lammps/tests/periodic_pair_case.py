"""lammps.periodic_pair (lammps_tests.py): two spheres touching across the periodic boundary of
a deforming box, compute rollkin/contacts and rollkin-analyze against the closed form. Standard
library only."""
import math
import os

from lammps_fixture import ARGS, check, close, lammps, read_csv, read_dump, run, workdir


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
