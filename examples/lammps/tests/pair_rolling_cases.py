"""The pair_style rollkin/granular cases of a ball launched sliding on a fixed sphere
(pair_tests.py's docstring says what each checks): pair_slip (radius 10^4: the slip stops at
t*, the ball rolls on at 5 v0/7) and pair_size_ratio (a sphere ten times larger). Standard
library only."""
import math
import os

from lammps_fixture import check, lammps, workdir


SLIP = ("units lj\natom_style sphere\natom_modify map array\nboundary f f f\ncomm_modify vel yes\nneighbor 0.1 nsq\n"
        "region box block -2 2 -2 2 -10002 2\ncreate_box 1 box\n"
        "create_atoms 1 single 0 0 -10000\ncreate_atoms 1 single 0 0 {z}\n"
        "set atom 1 diameter 20000\nset atom 2 diameter 1.0\nset group all density 1.0\n"
        "group big id 1\ngroup ball id 2\n{pair}"
        "fix frozen big freeze\nfix 1 ball nve/sphere\nfix g ball gravity 1.0 vector 0 0 -1\n"
        "velocity ball set 0.1 0 0\ntimestep 0.0002\n"
        "compute w ball property/atom omegay\ncompute ws ball reduce sum c_w\n"
        "variable vx equal vx[2]\nvariable wy equal c_ws\nvariable dz equal 0.5-z[2]\n"
        "fix out all ave/time 1 1 1 v_vx v_wy v_dz file {tag}.txt format ' %.17g'\nthermo 1000\nrun 3000\n")
SLIP_COEFF = ("hooke 100000 50 damping mass_velocity tangential linear_history 28571 0.5 0.1")


def case_slip():
    """A ball launched sliding without spin on a fixed sphere of radius 10^4: the slip stops at
    t* = 2 v0 / (7 mu g) and the ball rolls on at 5 v0 / 7 (lever arm a = R - delta/2)."""
    d = workdir("pair_slip")
    m = math.pi / 6  # density 1, diameter 1
    delta0 = m / 1e5  # m g / kn
    for mode in ("exact", "project"):
        pair = "pair_style rollkin/granular\npair_coeff * * %s transport %s\n" % (SLIP_COEFF, mode)
        with open(os.path.join(d, "in." + mode), "w") as f:
            f.write(SLIP.format(z=repr(0.5 - delta0), pair=pair, tag=mode))
        lammps("in." + mode, d)
        rows = [[float(v) for v in l.split()] for l in open(os.path.join(d, mode + ".txt")) if l[0] != "#"]
        a = 0.5 - 0.5 * delta0
        t_star = 0.1 / (0.1 * 1.0 * 3.5)  # v0 / (mu g (1 + m a^2 / I))
        # while it slides the slip s = v - a omega falls linearly, v0 (1 - t / t*)
        slip = {int(r[0]): r[1] - a * r[2] for r in rows}
        half = int(round(0.5 * t_star / 2e-4))
        s_half = slip[half] / 0.1
        t_stick = next(k * 2e-4 for k in sorted(slip) if k > 10 and abs(slip[k]) < 1e-3 * 0.1)
        v_end, w_end = rows[-1][1], rows[-1][2]
        print("pair_slip %s: slip at t*/2 = %.5f v0 (0.5), below 1e-3 v0 from t = %.4f (t* = %.4f), then v = "
              "%.6f v0 (5/7 = %.6f), a omega / v = %.7f" % (mode, s_half, t_stick, t_star, v_end / 0.1, 5 / 7,
                                                             a * w_end / v_end))
        check(abs(s_half - 0.5) <= 1e-3, "%s: slip at t*/2 is %.5f v0, not v0/2" % (mode, s_half))
        check(abs(t_stick - t_star) <= 0.02 * t_star, "%s: slip stops at %.4f, t* %.4f" % (mode, t_stick, t_star))
        check(abs(v_end / 0.1 - 5 / 7) <= 1e-4, "%s: rolls at %.6f v0, not 5/7" % (mode, v_end / 0.1))
        check(abs(a * w_end / v_end - 1) <= 1e-5, "%s: a omega / v = %.7f at the end" % (mode, a * w_end / v_end))


RATIO = ("units lj\natom_style sphere\natom_modify map array\nboundary f f f\ncomm_modify vel yes\n"
         "neighbor 0.1 nsq\nregion box block -8 8 -8 8 -8 8\ncreate_box 1 box\n"
         "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0 0 {z}\n"
         "set atom 1 diameter 10\nset atom 2 diameter 1.0\nset group all density 1.0\n"
         "group big id 1\ngroup ball id 2\n{pair}"
         "fix frozen big freeze\nfix 1 ball nve/sphere\n"
         "# gravity towards the big sphere's centre, m g = m\n"
         "variable r equal sqrt(x[2]^2+y[2]^2+z[2]^2)\nvariable m equal mass[2]\n"
         "variable fx equal -v_m*x[2]/v_r\nvariable fy equal -v_m*y[2]/v_r\nvariable fz equal -v_m*z[2]/v_r\n"
         "fix g ball addforce v_fx v_fy v_fz\n"
         "velocity ball set 1.0 0 0\ntimestep 0.0002\n"
         "compute w ball property/atom omegay\ncompute ws ball reduce sum c_w\n"
         "variable vx equal vx[2]\nvariable vz equal vz[2]\nvariable wy equal c_ws\n"
         "thermo_style custom step v_vx v_vz v_wy\nthermo 5000\nrun 20000\nprint \"final $(v_vx:%.17g) $(v_vz:%.17g) $(v_wy:%.17g) $(x[2]:%.17g) $(z[2]:%.17g)\"\n")


def case_size_ratio():
    """A ball (radius 0.5) launched sliding round a fixed sphere ten times larger, under gravity
    towards its centre: the angular momentum about the contact point is conserved, so every law
    should end rolling at 5 v0/7 (lever arm a = R - delta/2). What each update gives."""
    d = workdir("pair_size_ratio")
    m = math.pi / 6
    delta0 = m / 1e5
    styles = (("exact", "pair_style rollkin/granular\npair_coeff * * %s\n" % SLIP_COEFF),
              ("project", "pair_style rollkin/granular\npair_coeff * * %s rolling_measure type1 transport project\n"
               % SLIP_COEFF),
              ("granular", "pair_style granular\npair_coeff * * %s limit_damping\n" % SLIP_COEFF))
    out = {}
    for name, pair in styles:
        with open(os.path.join(d, "in." + name), "w") as f:
            f.write(RATIO.format(z=repr(5.5 - delta0), pair=pair))
        p = lammps("in." + name, d)
        vals = [float(v) for v in next(l for l in p.stdout.splitlines() if l.startswith("final ")).split()[1:]]
        vx, vz, wy, x, z = vals
        speed = math.hypot(vx, vz)
        a = 0.5 - 0.5 * delta0
        out[name] = (speed, a * abs(wy) / speed, math.degrees(math.atan2(x, z)))
        print("pair_size_ratio %-8s after t = 4: speed %.6f v0 (5/7 = %.6f), a omega / v = %.6f, %.1f degrees "
              "round the big sphere" % ((name, speed, 5 / 7) + out[name][1:]))
    check(abs(out["exact"][0] - 5 / 7) <= 1e-3 and abs(out["exact"][1] - 1) <= 1e-3,
          "exact: speed %.6f, a omega / v %.6f" % out["exact"][:2])
