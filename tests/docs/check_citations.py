#!/usr/bin/env python3
"""The repository stands on its own: every "§N" or "§N.M" it cites is a section heading of
docs/theory.md (the project's specification), and nothing points at the design notes outside the
repository (the parent folder's shared/ notes, or their "spec §N" numbering).

Usage: check_citations.py SOURCE_DIR. Scans the text files of the source tree (skipping build
trees and binary files) and exits non-zero, naming file, line and citation, on any violation.
"""
import os
import re
import sys

SKIP_DIRS = {".git", "build", "out", "__pycache__", "node_modules"}
# Assembled from pieces so that this file does not match itself.
OUTSIDE = [re.compile(r"\.\./" + "shared"), re.compile("shared" + r"/(notes|spec|seed)"),
           re.compile("spec" + r"\s*§\s*\d")]
CITATION = re.compile(r"§\s*(\d+(?:\.\d+)?)")
HEADING = re.compile(r"^#{2,3}\s+(\d+(?:\.\d+)?)\.?\s")


def theory_sections(path):
    sections = set()
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = HEADING.match(line)
            if m:
                sections.add(m.group(1))
    return sections


def text_files(root):
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = [d for d in dirnames if d not in SKIP_DIRS and not d.startswith("build")]
        for name in filenames:
            path = os.path.join(dirpath, name)
            if os.path.islink(path):
                continue
            try:
                with open(path, encoding="utf-8") as f:
                    text = f.read()
            except (UnicodeDecodeError, OSError):
                continue  # binary file (figures)
            if "\0" not in text:
                yield path, text.splitlines()


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    theory = os.path.join(root, "docs", "theory.md")
    sections = theory_sections(theory)
    if not sections:
        print(f"check_citations: no numbered sections found in {theory}")
        return 2
    errors = []
    for path, lines in text_files(root):
        rel = os.path.relpath(path, root)
        for k, line in enumerate(lines, 1):
            if any(pattern.search(line) for pattern in OUTSIDE):
                errors.append(f"{rel}:{k}: refers outside the repository: {line.strip()}")
            for m in CITATION.finditer(line):
                if m.group(1) not in sections:
                    errors.append(f"{rel}:{k}: cites §{m.group(1)}, which is not a section of "
                                  f"docs/theory.md: {line.strip()}")
    for e in errors:
        print(e)
    print(f"check_citations: {len(errors)} problem(s); docs/theory.md has {len(sections)} "
          f"numbered sections")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
