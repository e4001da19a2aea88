#!/usr/bin/env python3
"""docs/check_pair_study.py can fail: in each table of each study section of docs/pair-style.md,
one number changed by one unit of its last printed digit, or a required row removed, must each
make it exit 1 and name the row.

Usage: test_check_pair_study.py SOURCE_DIR. Works on a copy of the page in a temporary folder.
"""
import os
import re
import subprocess
import sys
import tempfile

SECTIONS = 2  # "Triaxial study" and "Triaxial study, 4,096 spheres"
ROWS = (("| 0 | −3.4e-3 |", "μ_r 0, strain −3.4e-3", "no row for μ_r 0 at strain −3.4e-3"),
        ("| 0 | rollkin default |", "μ_r 0, rollkin default", "no row for μ_r 0, rollkin default"))


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    script = os.path.join(root, "docs", "check_pair_study.py")
    with open(os.path.join(root, "docs", "pair-style.md"), encoding="utf-8") as f:
        doc = f.read()
    errors = []
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "pair-style.md")

        def expect(label, text, named):
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            p = subprocess.run([sys.executable, script, "--doc", path, "--results",
                                os.path.join(root, "docs", "results")], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, universal_newlines=True)
            if p.returncode != (0 if named is None else 1) or (named and named not in p.stdout):
                errors.append("%s: exit %d, expected %s\n%s" % (label, p.returncode, named or "a pass", p.stdout))

        expect("unchanged page", doc, None)
        for start, named, missing in ROWS:
            rows = [l for l in doc.split("\n") if l.startswith(start)]
            if len(rows) != SECTIONS:
                errors.append("expected %d rows '%s', found %d" % (SECTIONS, start, len(rows)))
            for k, row in enumerate(rows):
                # the last digit of the row's last number, plus one
                m = list(re.finditer(r"(\d)(?=\D*$)", row))[-1]
                wrong = row[:m.start()] + str((int(m.group(1)) + 1) % 10) + row[m.end():]
                expect("%s (%d), last cell" % (start, k + 1), doc.replace(row, wrong, 1), named)
                expect("%s (%d), removed" % (start, k + 1), doc.replace(row + "\n", "", 1), missing)
    for e in errors:
        print("test_check_pair_study: " + e)
    print("test_check_pair_study: %d problem(s)" % len(errors))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
