"""The lammps.* cases of rollkin-analyze on LAMMPS dumps (lammps_tests.py's docstring says what
each checks): analyze3d / analyze2d (its tables against the in-situ vectors of the fixture runs)
and broken_cli (broken dumps). Standard library only."""
import os

from compute_cases import insitu_rows
from lammps_fixture import ARGS, CASES, STEPS, check, close, read_csv, read_vector, run, table_csv, workdir


def analyze_cmd(dim, out, extra=()):
    s = os.path.join(ARGS.work, "setup%dd" % dim)
    return [ARGS.analyze, "--out", out, "--quiet", "--strain-rate", str(CASES[dim]["rate"])] + \
        list(extra) + ["lammps", "--atoms", os.path.join(s, "atoms.dump"), "--contacts",
                       os.path.join(s, "pairs.dump"), "--step", str(STEPS)]


VECTOR_KEYS = [(0, "contacts"), (1, "particles"), (2, "effective_particles"), (3, "coordination"),
               (4, "effective_coordination"), (5, "type3_mean_mag"), (6, "type3_std_mag"),
               (7, "type1_mean_mag"), (8, "type1_std_mag"), (9, "twist_mean_mag"),
               (10, "twist_std_mag"), (11, "type3_abs_mean"), (12, "not_ok")]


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
