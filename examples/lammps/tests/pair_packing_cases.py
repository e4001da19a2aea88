"""The pair_style rollkin/granular cases on pair_inputs.py's packing (pair_tests.py's docstring
says what each checks): pair_faithful and pair_hertz (the compatible mode reproduces pair
granular), pair_restart (restart and data files), pair_with_compute (the trajectory with compute
rollkin/contacts). Standard library only."""
import math
import os

from lammps_fixture import check, lammps, workdir
from pair_inputs import (COMPATIBLE, DEFAULT, DUMP, EXACT1, GRANULAR, MOTION, STEPS, differences, fmt,
                         header, neighbor_builds, pack_input, read_atoms)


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


def case_with_compute():
    """The trajectory is bitwise the same with and without compute rollkin/contacts (evaluated
    and dumped every step), 1 and 2 ranks; and with compute()'s law in two lanes
    (ROLLKIN_SIMD=generic: SSE2) and four (avx2) instead of the widest the CPU has."""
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
    with open(os.path.join(d, "in.plain"), "w") as f:
        f.write(header() + DEFAULT + MOTION + "run 200\n" + DUMP.format(out="plain.dump"))
    for simd in ("generic", "avx2"):
        lammps("in.plain", d, env=dict(os.environ, ROLLKIN_SIMD=simd))
        check(open(os.path.join(d, "plain.dump")).read() == open(os.path.join(d, "without_np1.dump")).read(),
              "the law's lanes of ROLLKIN_SIMD=%s change the trajectory" % simd)
        print("pair_with_compute: bitwise the same with ROLLKIN_SIMD=%s" % simd)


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
