"""pair_errors (pair_tests.py): every bad coefficient or missing requirement of pair_style
rollkin/granular stops the run with its message. Standard library only."""
import os

from lammps_fixture import ARGS, check, run, workdir
from pair_inputs import DEFAULT, ROLLKIN_COEFF, header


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
