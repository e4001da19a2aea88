#!/usr/bin/env python3
"""LAMMPS runs of pair_style rollkin/granular (ctest lammps.pair_*).

  pair_faithful  with rolling_measure type1 transport project the style reproduces pair granular
                 (hooke, damping mass_velocity, limit_damping, tangential linear_history, rolling
                 sds, twisting marshall) on a small packing compressed by fix deform (re-neighbouring
                 and atom sorting included): positions, velocities, spins, forces and torques after
                 3000 steps to 1e-9 of their largest value (rounding: 1e-11 measured), on 1 and 2
                 ranks with newton on and off, and 100 disks in 2D; the default mode (type3,
                 exact) differs (> 1e-6)
  pair_restart   write_restart / read_restart continue the run with the stored springs (to 1e-9;
                 a fresh pair style, springs lost, differs); write_data writes pair_coeff lines
                 that read_data reads back to the same forces
  pair_errors    every bad coefficient or missing requirement stops the run with its message
  pair_objectivity
                 two pressed spheres with loaded springs turned rigidly by 90 degrees (fix move):
                 spun about n, the default mode's force and torque turn with the pair to 1e-12,
                 project's and pair granular's stay fixed in space (1.41); tumbled about a
                 transverse axis, the default mode's defect falls as dt^2 (fix move's velocity is
                 not its step's chord), project's and pair granular's stays (5.3)
  pair_slip      a ball launched sliding without spin on a fixed sphere of radius 10^4: slip falls
                 as v0 (1 - t/t*), stops at t* = 2 v0/(7 mu g), the ball rolls on at 5 v0/7 (exact
                 and project)
  pair_with_compute
                 the trajectory is bitwise the same with and without compute rollkin/contacts
                 (every step, dump local), 1 and 2 ranks
  pair_size_ratio
                 a ball launched sliding round a fixed sphere ten times larger (gravity towards its
                 centre): exact, project and pair granular all end rolling at 5 v0/7 (reported;
                 checked for exact)
  pair_single    single() (compute pair/local force p1-p9) rebuilds the force and torque compute()
                 applied on a pair with loaded sliding, rolling and twisting springs
  pair_hertz     hertz normal force: with type1 / project the style reproduces pair granular hertz
                 (its default damping, viscoelastic, and velocity; tangential linear_history, rolling
                 sds, twisting marshall) on pair_faithful's packing, 1 and 2 ranks, to 1e-9; and
                 two pressed approaching spheres give F_n = kn a delta + eta_n d v_n (a = sqrt(R_eff
                 delta), d = a m_eff, 1 or m_eff) to 1e-12 for each damping
Standard library only; the helpers are lammps_fixture.py's.
"""
import math
import os

from lammps_fixture import ARGS, check, lammps, main_with, run, workdir

STEPS = 3000
GRANULAR = ("pair_style granular\n"
            "pair_coeff * * hooke 1000 5 damping mass_velocity limit_damping tangential "
            "linear_history 800 0.5 0.5 rolling sds 500 10 0.2 twisting marshall\n")
ROLLKIN_COEFF = ("hooke 1000 5 damping mass_velocity tangential linear_history 800 0.5 0.5 "
                 "rolling sds 500 10 0.2 twisting marshall")
COMPATIBLE = ("pair_style rollkin/granular\npair_coeff * * " + ROLLKIN_COEFF +
              " rolling_measure type1 transport project\n")
EXACT1 = COMPATIBLE.replace("project", "exact")  # Type 1 rolling, exact transport
DEFAULT = "pair_style rollkin/granular\npair_coeff * * " + ROLLKIN_COEFF + "\n"
DUMP = ("write_dump all custom {out} id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz "
        "modify sort id format float %.17g\n")


def header(newton="on", atom_style="sphere", comm="comm_modify vel yes\n", types=1):
    """125 polydisperse spheres on a jiggled cubic lattice, overlapping (a dense start), at rest."""
    return ("units lj\natom_style %s\nboundary p p p\n%snewton %s\nneighbor 0.05 bin\n"
            "atom_modify sort 200 1.0\nlattice sc 1.0\nregion box block 0 5 0 5 0 5\n"
            "create_box %d box\ncreate_atoms 1 box\n"
            "%s"
            "displace_atoms all random 0.08 0.08 0.08 4928459 units box\n" %
            (atom_style, comm, newton, types, SIZES if atom_style == "sphere" else "mass 1 1.0\n"))


SIZES = ("variable d atom 1.0+0.1*((id*7919)%101)/101\n"
         "set group all diameter v_d\nset group all density 1.9\n")


MOTION = ("fix 1 all nve/sphere\n"
          "fix 2 all deform 1 x erate -0.03 y erate -0.03 z erate -0.03 remap x\n"
          "timestep 0.0005\nthermo 1000\n")


def pack_input(pair, steps, out, newton="on"):
    return header(newton) + pair + MOTION + "run %d\n" % steps + DUMP.format(out=out)


def read_atoms(path):
    lines = open(path).read().splitlines()
    start = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
    return {int(l.split()[0]): [float(v) for v in l.split()[1:]] for l in lines[start:] if l.strip()}


QUANTITIES = ("x", "v", "omega", "f", "torque")


def differences(a, b):
    """Largest |a - b| of each quantity over its largest |a| (ids must match)."""
    check(sorted(a) == sorted(b), "the two runs have different atoms")
    out = []
    for q in range(5):
        scale = max(abs(v) for r in a.values() for v in r[3 * q:3 * q + 3]) or 1.0
        out.append(max(abs(a[i][k] - b[i][k]) for i in a for k in range(3 * q, 3 * q + 3)) / scale)
    return out


def fmt(d):
    return " ".join("%s %.1e" % (n, v) for n, v in zip(QUANTITIES, d))


def neighbor_builds(log):
    for line in open(log):
        if line.startswith("Neighbor list builds"):
            return int(line.split("=")[1])
    return 0


def case_faithful():
    d = workdir("pair_faithful")
    worst = 0.0
    for np, newton in ((1, "on"), (1, "off"), (2, "on"), (2, "off")):
        tag = "np%d_%s" % (np, newton)
        for name, pair in (("granular", GRANULAR), ("compatible", COMPATIBLE)):
            with open(os.path.join(d, "in.%s_%s" % (name, tag)), "w") as f:
                f.write(pack_input(pair, STEPS, "%s_%s.dump" % (name, tag), newton))
            lammps("in.%s_%s" % (name, tag), d, np=np)
        diff = differences(read_atoms(os.path.join(d, "granular_%s.dump" % tag)),
                           read_atoms(os.path.join(d, "compatible_%s.dump" % tag)))
        builds = neighbor_builds(os.path.join(d, "log.in.compatible_%s.%d" % (tag, np)))
        check(builds >= 10, "%s: only %d neighbour list builds" % (tag, builds))
        check(max(diff) <= 1e-9, "%s: rollkin/granular (type1, project) vs pair granular after %d "
              "steps: %s (> 1e-9)" % (tag, STEPS, fmt(diff)))
        worst = max(worst, max(diff))
        print("pair_faithful %s: %d steps, %d neighbour builds, %s" % (tag, STEPS, builds, fmt(diff)))
    # 2D: 100 disks (atom_style sphere, enforce2d), 1 rank
    for name, pair in (("granular", GRANULAR), ("compatible", COMPATIBLE)):
        inp = pack_input(pair, 2000, "%s_2d.dump" % name)
        inp = inp.replace("units lj\n", "units lj\ndimension 2\n").replace("lattice sc", "lattice sq")
        inp = inp.replace("block 0 5 0 5 0 5", "block 0 10 0 10 -0.5 0.5").replace("0.08 0.08 0.08", "0.08 0.08 0")
        inp = inp.replace("fix 1 all nve/sphere\n", "fix 1 all nve/sphere\nfix 2d all enforce2d\n")
        inp = inp.replace("z erate -0.03 ", "")
        with open(os.path.join(d, "in.%s_2d" % name), "w") as f:
            f.write(inp)
        lammps("in.%s_2d" % name, d)
    diff = differences(read_atoms(os.path.join(d, "granular_2d.dump")), read_atoms(os.path.join(d, "compatible_2d.dump")))
    check(max(diff) <= 1e-9, "2D: rollkin/granular (type1, project) vs pair granular: %s (> 1e-9)" % fmt(diff))
    print("pair_faithful 2D: 2000 steps, %s" % fmt(diff))
    # the control: the default mode is another law, visibly
    with open(os.path.join(d, "in.default"), "w") as f:
        f.write(pack_input(DEFAULT, STEPS, "default.dump"))
    lammps("in.default", d)
    diff = differences(read_atoms(os.path.join(d, "granular_np1_on.dump")),
                       read_atoms(os.path.join(d, "default.dump")))
    check(max(diff) > 1e-6, "the default mode equals pair granular: %s" % fmt(diff))
    print("pair_faithful: worst %.1e; default mode (type3, exact) vs pair granular: %s" % (worst, fmt(diff)))


def case_restart():
    d = workdir("pair_restart")
    half = STEPS // 2
    first = header() + EXACT1 + MOTION
    with open(os.path.join(d, "in.whole"), "w") as f:
        f.write(first + "run %d\nwrite_restart half.restart\nwrite_data half.data pair ij\n"
                "run %d\n" % (half, half) + DUMP.format(out="whole.dump"))
    lammps("in.whole", d)
    cont = ("read_restart half.restart\ncomm_modify vel yes\nneighbor 0.05 bin\n"
            "atom_modify sort 200 1.0\n{pair}" + MOTION + "run %d\n" % half + DUMP.format(out="{out}"))
    with open(os.path.join(d, "in.restart"), "w") as f:
        f.write(cont.format(pair="", out="restart.dump"))
    # the control: the same state from the data file, which has no springs
    with open(os.path.join(d, "in.fresh"), "w") as f:
        f.write(cont.replace("read_restart half.restart\n", "units lj\natom_style sphere\nboundary p p p\n"
                             "pair_style rollkin/granular\nread_data half.data\n").format(pair="", out="fresh.dump"))
    for name in ("restart", "fresh"):
        lammps("in." + name, d)
    whole = read_atoms(os.path.join(d, "whole.dump"))
    rs = differences(whole, read_atoms(os.path.join(d, "restart.dump")))
    fr = differences(whole, read_atoms(os.path.join(d, "fresh.dump")))
    check(max(rs) <= 1e-9, "restarted run vs the whole run: %s" % fmt(rs))  # bitwise measured
    check(max(fr) > 1e-6, "the run from the data file (springs lost) equals the whole run: %s" % fmt(fr))
    print("pair_restart: read_restart continues to %s; with the springs lost %s" % (fmt(rs), fmt(fr)))
    text = open(os.path.join(d, "half.data")).read()
    check("PairIJ Coeffs" in text and "rolling_measure type1 transport exact" in text,
          "write_data: no PairIJ Coeffs lines with the keywords")
    # read_data of those lines and the same state: the forces of a fresh style, bitwise
    run0 = ("units lj\natom_style sphere\nboundary p p p\ncomm_modify vel yes\n"
            "{read}\n{pair}timestep 0.0005\nfix 1 all nve/sphere\nrun 0\n" + DUMP.format(out="{out}"))
    with open(os.path.join(d, "in.data"), "w") as f:
        f.write(run0.format(read="pair_style rollkin/granular\nread_data half.data", pair="", out="data.dump"))
    with open(os.path.join(d, "in.coeff"), "w") as f:
        f.write(run0.format(read="pair_style rollkin/granular\nread_data half.data nocoeff",
                            pair=EXACT1.split("\n", 1)[1], out="coeff.dump"))
    lammps("in.data", d)
    lammps("in.coeff", d)
    dd = differences(read_atoms(os.path.join(d, "coeff.dump")), read_atoms(os.path.join(d, "data.dump")))
    check(max(dd) == 0, "read_data's coefficients give other forces: %s" % fmt(dd))
    print("pair_restart: write_data / read_data: the same forces (bitwise)")


ERRORS = [
    ("atom_style atomic", dict(atom_style="atomic"), DEFAULT, "requires atom_style sphere"),
    ("no comm_modify vel yes", dict(comm=""), DEFAULT, "comm_modify vel yes"),
    ("pair_style argument", {}, "pair_style rollkin/granular 2.0\npair_coeff * * " + ROLLKIN_COEFF + "\n",
     "takes no arguments"),
    ("negative kn", {}, DEFAULT.replace("hooke 1000", "hooke -1000"), "hooke kn must be > 0"),
    ("kn not a number", {}, DEFAULT.replace("hooke 1000", "hooke 1e3x"), "must be a finite number"),
    ("negative mu", {}, DEFAULT.replace("0.5 0.5 rolling", "0.5 -0.5 rolling"), "tangential mu must be >= 0"),
    ("zero kr", {}, DEFAULT.replace("sds 500", "sds 0"), "rolling kr must be > 0"),
    ("tsuji damping", {}, DEFAULT.replace("mass_velocity", "tsuji"),
     "damping 'tsuji' is not supported; mass_velocity, velocity or viscoelastic"),
    ("no normal model", {}, DEFAULT.replace("hooke 1000 5 ", ""), "a normal model, 'hooke kn eta_n' or 'hertz"),
    ("no tangential", {}, DEFAULT.replace("tangential linear_history 800 0.5 0.5 ", ""),
     "'tangential linear_history kt x_gamma_t mu' is required"),
    ("hertz/material", {}, DEFAULT.replace("hooke 1000 5", "hertz/material 1000 5 0.3"),
     "normal model 'hertz/material' is not supported"),
    ("negative hertz kn", {}, DEFAULT.replace("hooke 1000", "hertz -1000"), "hertz kn must be > 0"),
    ("mindlin", {}, DEFAULT.replace("linear_history", "mindlin"), "only linear_history"),
    ("truncated", {}, "pair_style rollkin/granular\npair_coeff * * hooke 1000\n", "'hooke' needs 2 value(s)"),
    ("bad transport", {}, DEFAULT.replace("marshall", "marshall transport lammps"),
     "transport takes exact, classical or project"),
    ("bad measure", {}, DEFAULT.replace("marshall", "marshall rolling_measure type2"),
     "rolling_measure takes type3 or type1"),
    ("unknown keyword", {}, DEFAULT.replace("marshall", "marshall cohesion 1"), "unknown keyword 'cohesion'"),
    ("zero timestep", {}, DEFAULT + "timestep 0\n", "positive finite timestep"),
    ("infinite velocity", {}, DEFAULT + "variable big equal 1e300*1e300\ngroup one id 1\n"
     "velocity one set v_big 0 0\n", "atoms 1 and 26: an input is NaN or infinite"),
    ("overflowing damping", {}, "set group all density 1e-150\n" +
     DEFAULT.replace("hooke 1000 5 damping mass_velocity", "hooke 1000 1e300 damping velocity"),
     "a contact-law coefficient (stiffness, damping, friction) is negative or not finite"),
    ("overflowing mixing", dict(types=2), "pair_style rollkin/granular\n" + "".join(
        "pair_coeff %d %d %s\n" % (t, t, ROLLKIN_COEFF.replace("hooke 1000", "hooke 1e200")) for t in (1, 2)),
     "the coefficients of types 1 and 2 are not finite (mixing overflowed?)"),
]


def case_errors():
    d = workdir("pair_errors")
    for k, (name, hdr, pair, message) in enumerate(ERRORS):
        inp = "in.err%d" % k
        with open(os.path.join(d, inp), "w") as f:
            f.write(header(**hdr) + pair + "fix 1 all nve\nrun 0\n")
        p = run([ARGS.lmp, "-in", inp, "-log", "none", "-echo", "none"], d, expect_ok=False)
        check(p.returncode != 0, "%s: the run did not fail" % name)
        check(message in p.stdout, "%s: the output\n%s\nlacks '%s'" % (name, p.stdout[-2000:], message))
        print("pair_errors %s: %s" % (name, [l for l in p.stdout.splitlines() if "ERROR" in l][-1]))



def rotation(axis, angle):
    """The rotation matrix about the unit axis x, y or z by angle (rows)."""
    c, s = math.cos(angle), math.sin(angle)
    return {"x": [[1, 0, 0], [0, c, -s], [0, s, c]], "y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
            "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]


def turn(m, v):
    return [sum(m[r][k] * v[k] for k in range(3)) for r in range(3)]


def rel(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b))) / math.sqrt(sum(y * y for y in b))


PAIR2 = ("units lj\natom_style sphere\nboundary f f f\ncomm_modify vel yes\n"
         "region box block -2 2 -2 2 -2 2\ncreate_box 1 box\n"
         "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0 0 0.95\n"
         "set group all diameter 1.0\nset group all density 1.9\n{pair}timestep {dt}\n"
         "# load the springs: q (atom 2) spins about y on a still p: it slides and rolls\n"
         "set atom 2 omega 0 0.5 0\nfix hold all move linear 0 0 0\nrun {load}\n"
         "# at rest (no dashpot forces): the state to turn\nset atom 2 omega 0 0 0\nrun 10\n" +
         DUMP.format(out="{tag}_0.dump") +
         "unfix hold\n# then the pair turns rigidly by 90 degrees about {axis} through its midpoint\n"
         "fix turn all move rotate 0 0 0.475 {ax} 0.4\nrun {steps}\n" + DUMP.format(out="{tag}_1.dump"))


def case_objectivity():
    """Two pressed spheres, springs loaded, then turned rigidly by 90 degrees: the default mode's
    force and torques turn with the pair, the project mode's and pair granular's do not."""
    d = workdir("pair_objectivity")
    styles = (("default", DEFAULT), ("project", COMPATIBLE), ("granular", GRANULAR))
    defect = {}
    # spin about n; tumble about a transverse axis (fix move sets v = the end-of-step velocity,
    # not the chord of the step that the law takes as v dt: the default mode's defect is then
    # the integration's, falling with dt, not the law's)
    for axis, ax in (("z", "0 0 1"), ("y", "0 1 0")):
        for name, pair in styles:
            for k, dt in enumerate((1e-4, 5e-5) if name == "default" else (1e-4,)):
                tag = "%s_%s_%d" % (name, axis, k)
                steps = int(round(0.1 / dt))
                with open(os.path.join(d, "in." + tag), "w") as f:
                    f.write(PAIR2.format(pair=pair, tag=tag, axis=axis, ax=ax, dt=dt, steps=steps,
                                         load=int(round(0.02 / dt))))
                lammps("in." + tag, d)
                a, b = (read_atoms(os.path.join(d, "%s_%d.dump" % (tag, s))) for s in (0, 1))
                a, b = a[2], b[2]
                rot = rotation(axis, math.pi / 2)
                n0, n1 = [0, 0, 1], turn(rot, [0, 0, 1])
                ft = [[f[i] - sum(f[m] * n[m] for m in range(3)) * n[i] for i in range(3)]
                      for f, n in ((a[9:12], n0), (b[9:12], n1))]
                defect[(name, axis, k)] = (rel(ft[1], turn(rot, ft[0])), rel(b[12:15], turn(rot, a[12:15])))
            (f0, t0), (f1, t1) = defect[(name, axis, 0)], defect.get((name, axis, 1), (math.nan, math.nan))
            print("pair_objectivity %-8s turned 90 deg about %s: tangential force changes by %.2e (dt 1e-4), "
                  "%.2e (dt 5e-5) of itself; torque on q by %.2e, %.2e" % (name, axis, f0, f1, t0, t1))
    f0, t0 = defect[("default", "z", 0)]
    check(max(f0, t0) <= 1e-12, "default mode, spin about n: not turned with the pair (%.2e, %.2e)" % (f0, t0))
    f0, f1 = defect[("default", "y", 0)][0], defect[("default", "y", 1)][0]
    check(f1 <= 0.3 * f0 and f0 <= 1e-3, "default mode, tumble: %.2e at dt, %.2e at dt/2 (not falling)" % (f0, f1))
    for name in ("project", "granular"):
        f0 = defect[(name, "z", 0)][0]
        check(f0 > 1.0, "%s, spin about n: the spring turned with the pair (%.2e)" % (name, f0))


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


def case_with_compute():
    """The trajectory is bitwise the same with and without compute rollkin/contacts (evaluated
    and dumped every step), 1 and 2 ranks; and with compute()'s plain loop (ROLLKIN_SIMD=generic)
    instead of its VEX clone (the default where the CPU has AVX)."""
    d = workdir("pair_with_compute")
    extra = ("compute rk all rollkin/contacts\nthermo_style custom step c_rk[1] c_rk[4]\nthermo 1\n"
             "dump dl all local 1 pairs.dump c_rk[*]\n")
    for np in (1, 2):
        for name, x in (("without", ""), ("with", extra)):
            tag = "%s_np%d" % (name, np)
            with open(os.path.join(d, "in." + tag), "w") as f:
                f.write(header() + DEFAULT + MOTION + x + "run 200\n" + DUMP.format(out=tag + ".dump"))
            lammps("in." + tag, d, np=np)
        a = open(os.path.join(d, "without_np%d.dump" % np)).read()
        b = open(os.path.join(d, "with_np%d.dump" % np)).read()
        check(a == b, "np %d: the trajectory changes with compute rollkin/contacts" % np)
        check(os.path.getsize(os.path.join(d, "pairs.dump")) > 0, "no dump local written")
        print("pair_with_compute np %d: 200 steps, bitwise the same with the compute every step" % np)
    env = dict(os.environ, ROLLKIN_SIMD="generic")
    with open(os.path.join(d, "in.plain"), "w") as f:
        f.write(header() + DEFAULT + MOTION + "run 200\n" + DUMP.format(out="plain.dump"))
    lammps("in.plain", d, env=env)
    check(open(os.path.join(d, "plain.dump")).read() == open(os.path.join(d, "without_np1.dump")).read(),
          "the VEX clone of compute() changes the trajectory")
    print("pair_with_compute: bitwise the same with the plain loop (ROLLKIN_SIMD=generic)")


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def case_single():
    """single() (compute pair/local) against compute(): on a loaded pair (sliding, rolling and
    twist springs) its normal force, tangential force, rolling force and twisting moment rebuild
    the force and the torque that the run applied."""
    d = workdir("pair_single")
    inp = PAIR2.split("# then")[0].format(pair=DEFAULT, tag="single", dt=1e-4, load=200)
    inp = inp.replace("set atom 2 omega 0 0.5 0\n", "set atom 2 omega 0.3 0.5 0.4\n")
    inp = inp.replace("set atom 2 omega 0 0 0\nrun 10\n", "run 0\n")  # the loaded state, dashpots on
    inp = inp.replace("run 0\n", "compute pl all pair/local force p1 p2 p3 p4 p5 p6 p7 p8 p9\n"
                      "compute pp all property/local patom1 patom2\n"
                      "dump dl all local 1 single.local c_pp[*] c_pl[*]\n"
                      "dump_modify dl format float %.17g\nrun 0\n", 1)
    with open(os.path.join(d, "in.single"), "w") as f:
        f.write(inp)
    lammps("in.single", d)
    atoms = read_atoms(os.path.join(d, "single_0.dump"))
    lines = open(os.path.join(d, "single.local")).read().splitlines()
    row = [float(v) for v in lines[lines.index(next(l for l in lines if l.startswith("ITEM: ENTRIES"))) + 1].split()]
    i, j = int(row[0]), int(row[1])
    fn, ft, fr, mtw = row[2], row[3:6], row[7:10], row[11]
    xi, xj = atoms[i][0:3], atoms[j][0:3]
    dist = math.sqrt(sum((a - b) ** 2 for a, b in zip(xi, xj)))
    n = [(a - b) / dist for a, b in zip(xi, xj)]
    arm = 0.5 - 0.5 * (1.0 - dist)  # radius 0.5 each
    force = [fn * n[k] + ft[k] for k in range(3)]
    torque = [-arm * c + 0.25 * r + mtw * m for c, r, m in zip(cross(n, force), cross(n, fr), n)]  # R_eff = 0.25
    df, dt = rel(force, atoms[i][9:12]), rel(torque, atoms[i][12:15])
    print("pair_single: |F| %.4g, |f_t| %.3g, |f_r| %.3g, M_tw %.3g; force rebuilt to %.1e, torque to %.1e"
          % (fn, row[6], row[10], mtw, df, dt))
    check(row[6] > 0 and row[10] > 0 and abs(mtw) > 0, "a spring is not loaded: %r" % row)
    check(df <= 1e-12 and dt <= 1e-12, "single() does not rebuild compute(): force %.2e, torque %.2e" % (df, dt))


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


HERTZ_COEFF = ("hertz 5000 30 tangential linear_history 800 0.5 0.5 rolling sds 500 10 0.2 "
               "twisting marshall")


def case_hertz():
    """hertz: pair granular's, to rounding (compatible mode); and the closed form on one pair."""
    d = workdir("pair_hertz")
    # the closed form: radii 0.5, distance 0.95 (delta 0.05, R_eff 0.25), q approaching at 0.1
    m = 1.9 * math.pi / 6
    meff, delta = m / 2, 0.05
    a = math.sqrt(0.25 * delta)
    for damping, eta, dfac in (("viscoelastic", 30.0, a * meff), ("velocity", 3.0, 1.0),
                               ("mass_velocity", 5.0, meff)):
        coeff = "hertz 5000 %g damping %s tangential linear_history 800 0.5 0.5" % (eta, damping)
        inp = ("units lj\natom_style sphere\nboundary f f f\ncomm_modify vel yes\n"
               "region box block -2 2 -2 2 -2 2\ncreate_box 1 box\n"
               "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0 0 0.95\n"
               "set group all diameter 1.0\nset group all density 1.9\nset atom 2 vz -0.1\n"
               "pair_style rollkin/granular\npair_coeff * * %s\ntimestep 1e-4\nfix 1 all nve/sphere\n"
               "run 0\n" % coeff + DUMP.format(out="closed_%s.dump" % damping))
        with open(os.path.join(d, "in.closed_" + damping), "w") as f:
            f.write(inp)
        lammps("in.closed_" + damping, d)
        fz = read_atoms(os.path.join(d, "closed_%s.dump" % damping))[2][11]
        want = 5000 * a * delta + eta * dfac * 0.1
        print("pair_hertz closed form, damping %s: F_n %.15g, kn a delta + eta_n d v_n %.15g" % (damping, fz, want))
        check(abs(fz - want) <= 1e-12 * want, "hertz, damping %s: F_n %.17g, not %.17g" % (damping, fz, want))
    # pair granular hertz on pair_faithful's packing (its default damping viscoelastic, then velocity)
    runs = (("visco_np1", 1, ""), ("visco_np2", 2, ""), ("velocity_np1", 1, " damping velocity"))
    for tag, np, extra in runs:
        coeff = HERTZ_COEFF.replace("hertz 5000 30", "hertz 5000 %s%s" % ("30" if not extra else "3", extra))
        for name, pair in (("granular", "pair_style granular\npair_coeff * * %s limit_damping\n" % coeff),
                           ("compatible", "pair_style rollkin/granular\npair_coeff * * %s rolling_measure type1 "
                            "transport project\n" % coeff)):
            with open(os.path.join(d, "in.%s_%s" % (name, tag)), "w") as f:
                f.write(pack_input(pair, STEPS, "%s_%s.dump" % (name, tag)))
            lammps("in.%s_%s" % (name, tag), d, np=np)
        diff = differences(read_atoms(os.path.join(d, "granular_%s.dump" % tag)),
                           read_atoms(os.path.join(d, "compatible_%s.dump" % tag)))
        builds = neighbor_builds(os.path.join(d, "log.in.compatible_%s.%d" % (tag, np)))
        check(builds >= 10, "%s: only %d neighbour list builds" % (tag, builds))
        print("pair_hertz %s: %d steps, %d neighbour builds, %s" % (tag, STEPS, builds, fmt(diff)))
        check(max(diff) <= 1e-9, "hertz %s: rollkin/granular (type1, project) vs pair granular after %d steps: "
              "%s (> 1e-9)" % (tag, STEPS, fmt(diff)))


if __name__ == "__main__":
    main_with(__doc__, {"pair_faithful": case_faithful, "pair_restart": case_restart, "pair_errors": case_errors,
                        "pair_objectivity": case_objectivity, "pair_slip": case_slip,
                        "pair_with_compute": case_with_compute, "pair_single": case_single,
                        "pair_size_ratio": case_size_ratio,
                        "pair_hertz": case_hertz})
