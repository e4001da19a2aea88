#!/usr/bin/env python3
"""docs/check_reproduction.py can fail: one changed number in a table row, in a sentence, or a
missing data file that the text quotes must each make it exit 1 and name the place.

Usage: test_check_reproduction.py SOURCE_DIR. Works on copies in a temporary folder.
"""
import os
import shutil
import subprocess
import sys
import tempfile


def run_check(root, doc, results):
    script = os.path.join(root, "docs", "check_reproduction.py")
    p = subprocess.run([sys.executable, script, "--doc", doc, "--results", results],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    return p.returncode, p.stdout


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    with open(os.path.join(root, "docs", "reproduction.md"), encoding="utf-8") as f:
        doc = f.read()
    errors = []
    with tempfile.TemporaryDirectory() as tmp:
        results = os.path.join(tmp, "results")
        shutil.copytree(os.path.join(root, "docs", "results"), results)
        path = os.path.join(tmp, "reproduction.md")

        def expect(label, text, named, missing_file=None):
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            if missing_file:
                os.rename(os.path.join(results, missing_file), os.path.join(tmp, missing_file))
            rc, out = run_check(root, path, results)
            if missing_file:
                os.rename(os.path.join(tmp, missing_file), os.path.join(results, missing_file))
            if rc != (0 if named is None else 1) or (named is not None and named not in out):
                errors.append("%s: exit %d, expected %s\n%s" % (label, rc, named or "a pass", out))

        expect("unchanged page", doc, None)
        # A table cell (Table 2, row c, ratio column, steady) and a sentence (the force
        # imbalance), each changed by one unit of the last printed digit.
        for label, old, named in [
                ("table cell", "| 1.11 · 0.51 · 2.13 |", "row 'c) std"),
                ("sentence", "3D 0.0050 at", "force imbalance: 3D median")]:
            if old not in doc:
                errors.append("%s: %r is no longer on the page; update this test" % (label, old))
                continue
            wrong = old.replace("2.13", "2.14").replace("0.0050", "0.0051")
            expect(label, doc.replace(old, wrong, 1), named)
        expect("a missing data file", doc, "force imbalance: 3D median, start and end at 1e-3",
               missing_file="seed-3d_rate1e-3_history_summary.csv")
    for e in errors:
        print("test_check_reproduction: " + e)
    print("test_check_reproduction: %d problem(s)" % len(errors))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
