#!/usr/bin/python3
"""The tables of the LAMMPS triaxial study (bench/lammps/pair_study.sh; docs/pair-style.md,
"Triaxial study"), computed from its CSVs: q/p0 at matched strain, and the means of
`compute rollkin/contacts` over the last quarter of the strain.

Usage:  /usr/bin/python3 bench/lammps/pair_study_report.py OUT [--strains S1,S2,...]
        OUT: the folder of <case>_mu<mu_r>.csv; S: the strains of the first table (default
        STRAINS; only those the LAMMPS runs reach are printed).

Standard library only. docs/check_pair_study.py imports Study, Q_COLUMNS and STAT_COLUMNS, so
that the page's numbers and the printed tables come from one definition.
"""
import csv
import os
import sys

STRAINS = (-1.7e-3, -3.4e-3, -0.01, -0.02, -0.04)
MUS = ("0", "0.1")
RUNS = (("granular", "pair granular"), ("rollkin", "rollkin default"),
        ("rollkin_nt", "rollkin, no twisting"))
LAMMPS = tuple(c for c, _ in RUNS)

# q/p0 at matched strain: header -> (format, value from Study.q(mu, strain) rows)
Q_COLUMNS = (
    ("pair granular", "%.3f", lambda v: v["granular"]),
    ("rollkin default", "%.3f", lambda v: v["rollkin"]),
    ("default / granular", "%.3f", lambda v: v["rollkin"] / v["granular"]),
    ("rollkin, no twisting", "%.3f", lambda v: v["rollkin_nt"]),
    ("driver", "%.3f", lambda v: v["driver"]),
    ("no twisting / driver", "%.3f", lambda v: v["rollkin_nt"] / v["driver"]),
    ("σ_lat/p0 no twisting", "%.3f", lambda v: v["lat_rollkin_nt"]),
    ("σ_lat/p0 driver", "%.3f", lambda v: v["lat_driver"]),
)
# the compute's means: header -> (format, CSV column)
STAT_COLUMNS = (
    ("contacts", "%.0f", "contacts"),
    ("2M/N", "%.3f", "coordination"),
    ("mean |Type 3|/(D̄ ε̇)", "%.3f", "type3_mean"),
    ("mean |Type 1 × n|/ε̇", "%.3f", "type1_mean"),
    ("mean |twist|/ε̇", "%.3f", "twist_mean"),
)


def at(rs, s, key):
    """key at strain s, linear in the record (strain decreasing); None outside it."""
    for a, b in zip(rs, rs[1:]):
        if (a["strain"] - s) * (b["strain"] - s) <= 0 and a["strain"] != b["strain"]:
            return a[key] + (b[key] - a[key]) * (s - a["strain"]) / (b["strain"] - a["strain"])
    return None


class Study:
    """The CSVs of one study folder."""

    def __init__(self, folder):
        self.folder = folder
        self._rows = {}

    def rows(self, case, mu):
        name = "%s_mu%s.csv" % (case, mu)
        if name not in self._rows:
            p = os.path.join(self.folder, name)
            if not os.path.exists(p):
                raise KeyError("no %s in %s" % (name, self.folder))
            with open(p, newline="", encoding="utf-8") as f:
                self._rows[name] = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
        return self._rows[name]

    def has(self, mu):
        """Are all runs of mu_r there?"""
        return all(os.path.exists(os.path.join(self.folder, "%s_mu%s.csv" % (c, mu)))
                   for c in LAMMPS + ("driver",))

    def end(self, mu):
        """The least final strain of the LAMMPS runs (strain < 0)."""
        return max(self.rows(c, mu)[-1]["strain"] for c in LAMMPS)

    def q(self, mu, s):
        """q/p0 and lateral stress/p0 of every run at strain s: {case: q, 'lat_'+case: lateral}."""
        out = {}
        for c in LAMMPS + ("driver",):
            rs = self.rows(c, mu)
            out[c], out["lat_" + c] = at(rs, s, "q_over_p0"), at(rs, s, "lateral_over_p0")
            if out[c] is None:
                raise ValueError("%s mu_r %s does not reach strain %g" % (c, mu, s))
        return out

    def late(self, case, mu):
        """The records of the last quarter of the strain."""
        x = self.rows(case, mu)
        return [r for r in x if r["strain"] <= 0.75 * x[-1]["strain"]]

    def stat(self, case, mu, key):
        late = self.late(case, mu)
        return sum(r[key] for r in late) / len(late)


def strain_text(s):
    """-3.4e-3 -> '−3.4e-3', -0.01 -> '−0.01' (as the page prints them)."""
    t = ("%.2g" % s) if abs(s) >= 0.01 else "%.2ge-3" % (s * 1e3)
    return t.replace("-", "−", 1)


def report(folder, strains=STRAINS):
    st = Study(folder)
    mus = [mu for mu in MUS if st.has(mu)]  # a study run one mu_r at a time (--mus)
    lines = ["q/p0 at matched strain", "",
             "| μ_r | strain | " + " | ".join(h for h, _, _ in Q_COLUMNS) + " |",
             "|---|---|" + "---:|" * len(Q_COLUMNS)]
    for mu in mus:
        for s in strains:
            if s < st.end(mu) - 1e-9:
                continue
            v = st.q(mu, s)
            lines.append("| %s | %s | " % (mu, strain_text(s)) +
                         " | ".join(f % fn(v) for _, f, fn in Q_COLUMNS) + " |")
    lines += ["", "compute rollkin/contacts, means over the records of the last quarter of the "
              "strain (rates; ε̇ the strain rate)", "",
              "| μ_r | run | strain | " + " | ".join(h.replace("|", "\\|") for h, _, _ in STAT_COLUMNS) + " |",
              "|---|---|---|" + "---:|" * len(STAT_COLUMNS)]
    for mu in mus:
        for c, name in RUNS:
            late = st.late(c, mu)
            lines.append(("| %s | %s | %.3g to %.3g | " % (mu, name, late[0]["strain"], late[-1]["strain"])).replace("-", "−") +
                         " | ".join(f % st.stat(c, mu, k) for _, f, k in STAT_COLUMNS) + " |")
    return "\n".join(lines)


def main(argv):
    if not argv or argv[0].startswith("-"):
        print(__doc__, file=sys.stderr)
        return 2
    strains = STRAINS
    if len(argv) == 3 and argv[1] == "--strains":
        strains = tuple(float(s) for s in argv[2].split(","))
    elif len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    print(report(argv[0], strains))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
