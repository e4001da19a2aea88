#!/usr/bin/env python3
"""docs/check_shapes.py can fail: one number of the strength table, of a states table or of the
arcs table changed by one unit of its last printed digit, or a case's row removed, must each
make it exit 1 and name the place.

Usage: test_check_shapes.py SOURCE_DIR. Works on a copy of the page in a temporary folder.
"""
import os
import re
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from test_check_contact_law import expecter  # noqa: E402


def bump_last_digit(line):
    m = list(re.finditer(r"(\d)(?=\D*$)", line))[-1]
    return line[:m.start()] + str((int(m.group(1)) + 1) % 10) + line[m.end():]


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    script = os.path.join(root, "docs", "check_shapes.py")
    with open(os.path.join(root, "docs", "shapes-study.md"), encoding="utf-8") as f:
        doc = f.read()
    lines = doc.split("\n")
    strength = [l for l in lines if l.startswith("| 2D | a1.5 |")]
    angle = [l for l in lines if l.startswith("| angle T2 vs −T3 (deg) |")]
    errors = []
    if len(strength) != 1 or len(angle) != 2:
        errors.append("expected one 2D a1.5 strength row and two angle rows, found %d, %d" %
                      (len(strength), len(angle)))
        strength, angle = [], []
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "shapes-study.md")
        expect = expecter(script, path, errors)
        expect("unchanged page", doc, None)
        for row in strength:
            expect("strength, last cell", doc.replace(row, bump_last_digit(row), 1),
                   "2D a1.5, vol_end")
            expect("strength, row removed", doc.replace(row + "\n", "", 1), "no row for 2D a1.5")
        for row in angle[:1]:  # the 2D table's angle row: its last cell is 2D oval-a1.5 at steady
            expect("angle, last cell", doc.replace(row, bump_last_digit(row), 1),
                   "2D oval-a1.5, t2t3_angle_steady")
            expect("angle, row removed", doc.replace(row + "\n", "", 1),
                   "no t2t3_angle for 2D a1.5")
        arcs = [l for l in lines if l.startswith("| Σ\\|T2+T3\\| / Σ\\|T3\\|, end–end |")]
        if len(arcs) != 1:
            errors.append("expected one end–end row of the arcs table, found %d" % len(arcs))
        for row in arcs:  # its last cell is 2D oval-a1.5 at steady
            expect("arcs, last cell", doc.replace(row, bump_last_digit(row), 1),
                   "2D oval-a1.5, t2t3_rel_ee_steady")
            expect("arcs, row removed", doc.replace(row + "\n", "", 1),
                   "the arcs table has no t2t3_rel_ee for 2D oval-a1.5")
    for e in errors:
        print("test_check_shapes: " + e)
    print("test_check_shapes: %d problem(s)" % len(errors))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
