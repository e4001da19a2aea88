#!/usr/bin/python3
"""The aspect-ratio study of docs/shapes-study.md, from finished driver runs.

Usage:  /usr/bin/python3 docs/shapes_study.py RUNS [--results DIR] [--figures DIR] [--tables] [--seed]
        /usr/bin/python3 docs/shapes_study.py --cases [--seed]

RUNS holds one driver run per case (CASES below: RUNS/<case>/2d or RUNS/<case>/3d, each with
history.csv and table.csv, as `docs/reproduce.sh shapes` makes them). Writes DIR/summary.csv
(dim, case, key, value: the strength and the measured states' rows that the page quotes) and
the figures (q/p0 and volumetric strain against the axial strain per aspect ratio, one per
dimension; the ratio |Type 3| / (R_eff |Type 1 × n|) and the Type 2–Type 3 angle at the zero,
peak and steady states). --tables prints the page's tables from the summary. --cases prints
one line per case, "case dim driver-options", for docs/reproduce.sh (the cases' one home).
--seed: the cases at the seed sizes (SEED_CASES) instead of the committed study's.
Needs numpy and matplotlib (Debian's python3-numpy, python3-matplotlib).
"""
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from contact_law_study import (STATES, STRENGTH, fmt, plot_q_vol, read_csv,  # noqa: E402
                               run_summary, study_main)

# (dim, case, aspect, size, shape options): aspect 1 runs the driver's disk / sphere path; an
# oval of aspect 1 is a circle, run through the ovals' path (oval-a1.0: the disks to rounding,
# so a second realisation of them). Each oval beside the ellipse of its aspect ratio.
CASES = [("2d", "a1.0", 1.0, "quick", ""),
         ("2d", "oval-a1.0", 1.0, "quick", "--shape oval --aspect 1"),
         ("2d", "a1.25", 1.25, "quick", "--shape ellipse --aspect 1.25"),
         ("2d", "oval-a1.25", 1.25, "quick", "--shape oval --aspect 1.25"),
         ("2d", "a1.5", 1.5, "quick", "--shape ellipse --aspect 1.5"),
         ("2d", "oval-a1.5", 1.5, "quick", "--shape oval --aspect 1.5"),
         ("3d", "a1.0", 1.0, "quick", ""),
         ("3d", "a1.5", 1.5, "quick", "--shape ellipsoid --aspect 1.5"),
         ("3d", "tiny-a1.0", 1.0, "tiny", ""),
         ("3d", "tiny-a1.5", 1.5, "tiny", "--shape ellipsoid --aspect 1.5")]
# the same study at the seed sizes (docs/reproduce.sh shapes-seed; not committed)
# (without oval-a1.0, the disks' rounding check)
SEED_CASES = [(d, c, a, "seed", o) for d, c, a, size, o in CASES
              if size == "quick" and c != "oval-a1.0"]
# the driver's options of each size and dimension
SIZES = {("quick", "2d"): "--preset quick --dim 2 --final-strain -0.3",
         ("quick", "3d"): "--preset quick --dim 3 --final-strain -0.1 --strain-rate 0.02",
         ("tiny", "3d"): "--preset tiny --dim 3",
         ("seed", "2d"): "--preset seed-2d",
         ("seed", "3d"): "--preset seed-3d"}
# rows of table.csv quoted at the three states (key -> page label, decimals)
ROWS = [("q_over_p0", "q/p0", 2), ("coordination", "2M/N", 2), ("void_ratio", "e", 3),
        ("type3_abs_mean", "\\|Mean(du^roll3)\\|/(D̄dε)", 3),
        ("type3_mean_mag", "Mean(\\|du^roll3\\|)/(D̄dε)", 2),
        ("type3_std_mag", "Std(\\|du^roll3\\|)/(D̄dε)", 2),
        ("type2_abs_mean", "\\|Mean(du^roll2)\\|/(D̄dε)", 3),
        ("type2_mean_mag", "Mean(\\|du^roll2\\|)/(D̄dε)", 2),
        ("type2_std_mag", "Std(\\|du^roll2\\|)/(D̄dε)", 2),
        ("type1_abs_mean", "\\|Mean(dθ^roll1×n)\\|/dε", 3),
        ("type1_mean_mag", "Mean(\\|dθ^roll1×n\\|)/dε", 1),
        ("type1_std_mag", "Std(\\|dθ^roll1×n\\|)/dε", 1),
        ("twist_mean_mag", "Mean(\\|dθ^twist·n\\|)/dε", 1),
        ("t3_t1_ratio", "Σ\\|T3\\| / Σ R_eff\\|T1×n\\|", 3),
        ("t2t3_angle", "angle T2 vs −T3 (deg)", 2),
        ("t2t3_rel", "Σ\\|T2+T3\\| / Σ\\|T3\\|", 4)]
# the 2D shaped cases' contacts by the arcs under their two surface points (arc_split): key ->
# page label, decimals. An ellipse is split where the oval of its a, b has its junctions.
ARCS = ("ss", "es", "ee")
ARC_NAMES = {"ss": "side–side", "es": "end–side", "ee": "end–end"}
ARC_ROWS = [("arcs_%s" % k, "share of contacts, %s" % ARC_NAMES[k], 2) for k in ARCS] + \
    [("t2t3_rel_%s" % k, "Σ\\|T2+T3\\| / Σ\\|T3\\|, %s" % ARC_NAMES[k], 3) for k in ARCS]
ARC_TABLE = "2D arcs: zero · peak · steady"
# strength columns: (key, page header, decimals)
STRENGTH_DEC = {"peak_q": 2, "peak_strain": 4, "steady_q": 2, "vol_peak": 4, "vol_end": 3}
TITLES = {"2d": "Biaxial compression (2D): disks, ellipses and four-arc ovals",
          "3d": "Triaxial compression (3D): spheres and prolate spheroids"}


def shape(case_opts):
    """The shape's name of a case from its driver options: 'oval', 'ellipse', 'ellipsoid' or
    '' (disks, spheres)."""
    words = case_opts.split()
    return words[words.index("--shape") + 1] if "--shape" in words else ""


SHAPES = {(d, c): shape(o) for d, c, _, _, o in CASES + SEED_CASES}
NAMES = {"oval": "ovals", "ellipse": "ellipses", "ellipsoid": "spheroids"}


def label(dim, case, aspect, size=None):
    """The legend's name of a case; with its preset (size) where a dimension has cases of two."""
    sh = SHAPES[(dim, case)]
    name = "%s, aspect %s" % (NAMES[sh], aspect) if sh else "disks" if dim == "2d" else "spheres"
    return name if size is None else "%s (%s preset)" % (name, size)


def style(dim, case, aspect, size, marker=""):
    """A case's matplotlib format: the colour by aspect ratio, dashed for ovals, dotted for the
    3D tiny preset (beside the quick one)."""
    colour = {1.0: "C0", 1.25: "C1", 1.5: "C2"}.get(aspect, "C3")
    line = "--" if SHAPES[(dim, case)] == "oval" else ":" if size == "tiny" else "-"
    return colour + marker + line


def sizes(cases, dim):
    """{case: its size} of the cases of dimension dim if they have more than one size, else {}."""
    of = {case: size for d, case, _, size, _ in cases if d == dim}
    return of if len(set(of.values())) > 1 else {}


def on_end_arc(p, nx, ny):
    """True when the outward normal (nx, ny) of particle p (a row of particles_<state>.csv) lies
    on an end arc: within the junction angle φ0 of the major axis, tan φ0 = (r2 − b)/(a − r1).
    Ovals carry r1, r2; for an ellipse they are those of the driver's oval of its a, b
    (r1 = b²/a, r2 = a (1 + a/b)/2: docs/ovals.md)."""
    a, b = float(p["semi_axis_x"]), float(p["semi_axis_y"])
    r1, r2 = (float(p["r1"]), float(p["r2"])) if p.get("r1") else (b * b / a, (a + a * a / b) / 2)
    psi = math.atan2(ny, nx) - float(p["angle"])
    return abs(math.cos(psi)) > math.cos(math.atan2(r2 - b, a - r1))


def arc_split(folder, whole):
    """{arcs_<k>_<state>, t2t3_rel_<k>_<state>}: per class k of ARCS (how many of a contact's two
    surface points lie on end arcs), its share of the contacts and its Σ|T2 + T3| / Σ|T3|, from
    the state's contacts and particles files (the normal n points from i into j). Self-checks
    (exit with a message): the classes recombine to whole's t2t3_rel_<state> (table.csv), and
    an oval contact's r_eff is 1/(1/r_i + 1/r_j) with the radii of the arcs found."""
    out = {}
    for st in STATES:
        parts = {int(r["id"]): r for r in read_csv(os.path.join(folder, "particles_%s.csv" % st))}
        contacts = read_csv(os.path.join(folder, "contacts_%s.csv" % st))
        n, t3, gap = {k: 0 for k in ARCS}, {k: 0.0 for k in ARCS}, {k: 0.0 for k in ARCS}
        for c in contacts:
            nx, ny = float(c["n_x"]), float(c["n_y"])
            pi, pj = parts[int(c["i"])], parts[int(c["j"])]
            ei, ej = on_end_arc(pi, nx, ny), on_end_arc(pj, -nx, -ny)
            k = ARCS[ei + ej]
            if pi.get("r1"):  # an oval pair: the arcs found must give the contact's r_eff
                ri, rj = (float(p["r1" if e else "r2"]) for p, e in ((pi, ei), (pj, ej)))
                if abs(float(c["r_eff"]) * (1 / ri + 1 / rj) - 1) > 1e-6:
                    sys.exit("shapes_study: %s %s: contact %s-%s: r_eff %s is not that of the "
                             "arcs found" % (folder, st, c["i"], c["j"], c["r_eff"]))
            x2, y2, x3, y3 = (float(c[f]) for f in ("type2_x", "type2_y", "type3_x", "type3_y"))
            n[k] += 1
            t3[k] += math.hypot(x3, y3)
            gap[k] += math.hypot(x2 + x3, y2 + y3)
        total = sum(gap.values()) / sum(t3.values())
        if abs(total / whole["t2t3_rel_%s" % st] - 1) > 1e-6:
            sys.exit("shapes_study: %s %s: the arcs' Σ|T2+T3| / Σ|T3| %r is not table.csv's %r" %
                     (folder, st, total, whole["t2t3_rel_%s" % st]))
        for k in ARCS:
            out["arcs_%s_%s" % (k, st)] = n[k] / len(contacts)
            out["t2t3_rel_%s_%s" % (k, st)] = gap[k] / t3[k] if t3[k] > 0 else float("nan")
    return out


def has_arcs(dim, case):
    """The cases of the arcs table: the 2D ellipses and ovals of aspect above 1."""
    return dim == "2d" and SHAPES.get((dim, case)) in ("ellipse", "oval") and case != "oval-a1.0"


def summarise(runs, cases=CASES):
    """{(dim, case): {key: value}} from the runs (the aspect ratio as key 'aspect'; 'finished'
    0 for a case whose run has no table.csv: said on stderr, left out of tables and figures)."""
    out = {}
    for dim, case, aspect, _, _ in cases:
        folder = os.path.join(runs, case, dim)
        if os.path.isfile(os.path.join(folder, "table.csv")):
            s = run_summary(folder, [(k, h) for k, h, _ in ROWS])
            s["finished"] = 1
            if has_arcs(dim, case):
                s.update(arc_split(folder, s))
        else:
            print("shapes_study: %s %s: no finished run in %s (left out of the tables and "
                  "figures)" % (dim, case, folder), file=sys.stderr)
            s = {"finished": 0}
        s["aspect"] = aspect
        out[(dim, case)] = s
    return out


def finished(summary, d=None):
    """(dim, case, aspect) of the cases of summary whose runs finished (of dimension d, if
    given), in the summary's order."""
    return [(dim, case, s["aspect"]) for (dim, case), s in summary.items()
            if s["finished"] and d in (None, dim)]


def skip(dim, key):
    """The driver's 2D table (the seed's Table 1) has no twist and no Type 1 rows."""
    return dim == "2d" and (key == "twist_mean_mag" or key.startswith("type1_"))


def tables(summary):
    """The page's tables (markdown): the strength, then per dimension the rows at the three
    states (zero · peak · steady), one column per case."""
    lines = ["| dim | case | aspect | " + " | ".join(h for _, h in STRENGTH) + " |",
             "|---|---|---|" + "---|" * len(STRENGTH)]
    for dim, case, aspect in finished(summary):
        s = summary[(dim, case)]
        cells = [fmt(s[k], STRENGTH_DEC[k]) for k, _ in STRENGTH]
        lines.append("| %s | %s | %s | %s |" % (dim.upper(), case, aspect, " | ".join(cells)))
    for d in ("2d", "3d"):
        cases = [(case, aspect) for _, case, aspect in finished(summary, d)]
        lines += ["", "| %s: zero · peak · steady | " % d.upper() +
                  " | ".join(case for case, _ in cases) + " |",
                  "|---|" + "---|" * len(cases)]
        for key, head, dec in ROWS:
            if skip(d, key):
                continue
            cells = [" · ".join(fmt(summary[(d, case)]["%s_%s" % (key, st)], dec) for st in STATES)
                     for case, _ in cases]
            lines.append("| %s | %s |" % (head, " | ".join(cells)))
    arcs = [case for _, case, _ in finished(summary, "2d") if has_arcs("2d", case)]
    lines += ["", "| %s | " % ARC_TABLE + " | ".join(arcs) + " |", "|---|" + "---|" * len(arcs)]
    for key, head, dec in ARC_ROWS:
        cells = [" · ".join(fmt(summary[("2d", case)]["%s_%s" % (key, st)], dec) for st in STATES)
                 for case in arcs]
        lines.append("| %s | %s |" % (head, " | ".join(cells)))
    return "\n".join(lines)


def figures(runs, summary, folder, cases=CASES):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(folder, exist_ok=True)
    for d in ("2d", "3d"):
        of = sizes(cases, d)
        curves = [(os.path.join(runs, case, dim), label(dim, case, aspect, of.get(case)),
                   style(dim, case, aspect, of.get(case)))
                  for dim, case, aspect in finished(summary, d)]
        plot_q_vol(curves, TITLES[d], os.path.join(folder, "q_vol_%s.png" % d))
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    x = range(len(STATES))
    for dim, case, aspect in finished(summary):
        s = summary[(dim, case)]
        size = sizes(cases, dim).get(case)
        fmt_ = style(dim, case, aspect, size, "o" if dim == "2d" else "s")
        lab = "%s %s" % (dim.upper(), label(dim, case, aspect, size))
        a.plot(x, [s["t3_t1_ratio_%s" % st] for st in STATES], fmt_, label=lab)
        b.plot(x, [s["t2t3_angle_%s" % st] for st in STATES], fmt_, label=lab)
    for ax, what in ((a, "Σ|T3| / Σ R_eff |T1 × n|"), (b, "angle between T2 and −T3 (deg, |T3|-weighted)")):
        ax.set_xticks(list(x))
        ax.set_xticklabels(STATES)
        ax.set_xlabel("measured state")
        ax.set_ylabel(what)
    a.axhline(1, color="k", lw=0.5)
    b.axhline(0, color="k", lw=0.5)
    a.legend(fontsize=8)
    fig.suptitle("Where the three rolling types part ways (disks and spheres: about 1 and 0)")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "ratio_angle.png"), dpi=110)
    plt.close(fig)


def main(argv):
    args = list(argv)
    seed = "--seed" in args
    if seed:
        args.remove("--seed")
    cases = SEED_CASES if seed else CASES
    if args == ["--cases"]:
        for dim, case, _, size, opts in cases:
            print(case, dim, SIZES[(size, dim)], opts)
        return 0
    return study_main(args, __doc__, lambda runs: summarise(runs, cases), tables,
                      lambda runs, summary, folder: figures(runs, summary, folder, cases))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
