#!/usr/bin/python3
"""The numbers check of docs/pair-style.md's triaxial studies (a sibling of check_contact_law.py).

Reads the two tables of each study section (q/p0 at matched strain; the compute's means over
the last quarter of the strain) and compares every number, at its printed precision, with the
value that bench/lammps/pair_study_report.py computes from the section's committed CSVs
(docs/results/pair-study*/, written by bench/lammps/pair_study.sh). Each section must have both
tables, each μ_r whose CSVs are committed its rows at strains −1.7e-3 and −3.4e-3 and its pair
granular and rollkin default rows. Exits with 1 and names the line, the row, the column, the printed value and the
data value of every mismatch.

Usage:  /usr/bin/python3 docs/check_pair_study.py [--doc FILE] [--results DIR]

Standard library only. Not checked: the prose's rounded restatements of the tables, the
rolling dashpot coefficient and the run times in the text.
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "bench", "lammps"))
from check_reproduction import doc_options, numbers, tables  # noqa: E402
from pair_study_report import MUS, Q_COLUMNS, RUNS, STAT_COLUMNS, Study  # noqa: E402
from reproduction_data import same, show  # noqa: E402

# section heading -> results folder
SECTIONS = {"Triaxial study": "pair-study", "Triaxial study, 4,096 spheres": "pair-study-4096"}
REQUIRED_STRAINS = ("−1.7e-3", "−3.4e-3")
REQUIRED_RUNS = ("pair granular", "rollkin default")


def committed(st):
    """The μ_r whose CSVs are all committed (a study may be run one μ_r at a time)."""
    return [mu for mu in MUS if st.has(mu)]


def strain_of(cell):
    return float(cell.replace("−", "-"))


class Check:
    def __init__(self):
        self.errors, self.checked = [], 0

    def number(self, at, where, printed, value):
        self.checked += 1
        if value is None or not same(printed, value):
            self.errors.append("line %d: %s: printed %s, data %s" %
                               (at, where, printed, "missing" if value is None else show(value, printed)))

    def q_table(self, st, header, body):
        cols = {h: fn for h, _, fn in Q_COLUMNS}
        seen = set()
        for row, at in body:
            mu, s = row[0], row[1]
            seen.add((mu, s))
            try:
                v = st.q(mu, strain_of(s))
            except (KeyError, ValueError) as e:
                self.errors.append("line %d: μ_r %s, strain %s: %s" % (at, mu, s, e))
                continue
            for col, cell in zip(header[2:], row[2:]):
                if col not in cols:
                    self.errors.append("line %d: unknown column %r" % (at, col))
                    continue
                printed = numbers(cell)
                if len(printed) != 1:
                    self.errors.append("line %d: μ_r %s, strain %s, %s: not one number" % (at, mu, s, col))
                    continue
                self.number(at, "μ_r %s, strain %s, %s" % (mu, s, col), printed[0], cols[col](v))
        return ["no row for μ_r %s at strain %s" % (mu, s)
                for mu in committed(st) for s in REQUIRED_STRAINS if (mu, s) not in seen]

    def stat_table(self, st, header, body):
        cols = {h: k for h, _, k in STAT_COLUMNS}
        cases = {name: c for c, name in RUNS}
        seen = set()
        for row, at in body:
            mu, run = row[0], row[1]
            seen.add((mu, run))
            if run not in cases:
                self.errors.append("line %d: unknown run %r" % (at, run))
                continue
            try:
                late = st.late(cases[run], mu)
            except KeyError as e:
                self.errors.append("line %d: %s" % (at, e))
                continue
            for col, cell in zip(header[2:], row[2:]):
                where = "μ_r %s, %s, %s" % (mu, run, col)
                printed = numbers(cell.replace(" to ", " · "))
                if col == "strain":
                    if len(printed) != 2:
                        self.errors.append("line %d: %s: expected 'from to to'" % (at, where))
                        continue
                    self.number(at, where + " (from)", printed[0], late[0]["strain"])
                    self.number(at, where + " (to)", printed[1], late[-1]["strain"])
                elif col not in cols:
                    self.errors.append("line %d: unknown column %r" % (at, col))
                elif len(printed) != 1:
                    self.errors.append("line %d: %s: not one number" % (at, where))
                else:
                    self.number(at, where, printed[0], st.stat(cases[run], mu, cols[col]))
        return ["no row for μ_r %s, %s" % (mu, r) for mu in committed(st) for r in REQUIRED_RUNS
                if (mu, r) not in seen]


def main(argv):
    opts = doc_options(argv, os.path.join(HERE, "pair-style.md"), os.path.join(HERE, "results"), __doc__)
    if opts is None:
        return 2
    doc_path, doc, res = opts
    ck = Check()
    found = {h: set() for h in SECTIONS}
    for heading, header, body, line in tables(doc):
        if heading not in SECTIONS or not header or header[0] != "μ_r":
            continue
        st = Study(os.path.join(res, SECTIONS[heading]))
        if not committed(st):
            ck.errors.append("line %d: no complete μ_r in %s" % (line, st.folder))
            continue
        if header[1] == "strain":
            kind, missing = "q/p0", ck.q_table(st, header, body)
        elif header[1] == "run":
            kind, missing = "compute", ck.stat_table(st, header, body)
        else:
            ck.errors.append("line %d: a table of %r with columns %r" % (line, heading, header[:2]))
            continue
        found[heading].add(kind)
        ck.errors += ["%s, the %s table: %s" % (heading, kind, m) for m in missing]
    for h, kinds in found.items():
        for kind in ("q/p0", "compute"):
            if kind not in kinds:
                ck.errors.append("%s: no %s table" % (h, kind))
    for e in ck.errors:
        print("check_pair_study: " + e)
    if ck.errors:
        print("check_pair_study: %d mismatch(es) in %s" % (len(ck.errors), doc_path))
        return 1
    print("check_pair_study: %d numbers of %s match %s" % (ck.checked, os.path.basename(doc_path), res))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
