#!/usr/bin/env python3
"""docs/check_contact_law.py can fail: one number of either study table (the quick sizes' and the
seed sizes') changed by one unit of its last printed digit, or a case's row removed, must each
make it exit 1 and name the place.

Usage: test_check_contact_law.py SOURCE_DIR. Works on a copy of the page in a temporary folder.
"""
import os
import re
import subprocess
import sys
import tempfile


def expecter(script, path, errors):
    """expect(label, text, named): runs the numbers check script on text (written to path);
    named None: it must pass; else it must exit 1 and name `named`. Appends to errors."""
    def expect(label, text, named):
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        p = subprocess.run([sys.executable, script, "--doc", path], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True)
        if p.returncode != (0 if named is None else 1) or (named and named not in p.stdout):
            errors.append("%s: exit %d, expected %s\n%s" % (label, p.returncode, named or "a pass", p.stdout))
    return expect


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    script = os.path.join(root, "docs", "check_contact_law.py")
    with open(os.path.join(root, "docs", "contact-law.md"), encoding="utf-8") as f:
        doc = f.read()
    errors = []
    # each mu0.1 row of each dimension occurs four times: the two quick-size tables, then the
    # seed-size section's two (the last of the page), each checked against its own results
    quick, seed = [], []
    for dim in ("2D", "3D"):
        rows = [l for l in doc.split("\n") if l.startswith("| %s | mu0.1 |" % dim)]
        if len(rows) != 4:
            errors.append("expected the %s mu0.1 row in the quick and the seed sizes' two tables, found %d"
                          % (dim, len(rows)))
            continue
        quick += [(dim, r) for r in rows[:2]]
        seed += [(dim, r) for r in rows[2:]]

    def bumped(row):  # the last digit of the row's last number, plus one
        m = list(re.finditer(r"(\d)(?=\D*$)", row))[-1]
        return row[:m.start()] + str((int(m.group(1)) + 1) % 10) + row[m.end():]

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "contact-law.md")

        expect = expecter(script, path, errors)
        expect("unchanged page", doc, None)
        # the quick section's copy of a row comes before the seed one (doc.index / doc.rindex);
        # a wrong number names the row (the seed one with its suffix), a removed row its table
        for study, rows, find, cell, table in (
                ("quick", quick, doc.index, "%s mu0.1, ", "table has no row for %s mu0.1"),
                ("seed", seed, doc.rindex, "%s mu0.1 (seed sizes)", "(seed sizes) has no row for %s mu0.1")):
            for k, (dim, row) in enumerate(rows):
                at = find(row)
                expect("%s table %d, last cell" % (study, k + 1), doc[:at] + bumped(row) + doc[at + len(row):],
                       cell % dim)
                expect("%s table %d, row removed" % (study, k + 1), doc[:at] + doc[at + len(row) + 1:],
                       table % dim)
    for e in errors:
        print("test_check_contact_law: " + e)
    print("test_check_contact_law: %d problem(s)" % len(errors))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
