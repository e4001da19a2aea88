"""The pair_style rollkin/granular cases on one pair of pressed spheres with loaded springs
(pair_tests.py's docstring says what each checks): pair_objectivity (the pair turned rigidly by
90 degrees) and pair_single (single() against compute()). Standard library only."""
import math
import os

from lammps_fixture import check, lammps, workdir
from pair_inputs import COMPATIBLE, DEFAULT, DUMP, GRANULAR, read_atoms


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
