#!/usr/bin/env python3
"""Checks that code blocks in the docs are the compiled snippets, character for character.

A Markdown file marks a block with a comment line just before its fence,
    <!-- snippet: docs/snippets/dem_loop.cpp [readme] -->
and the snippet file marks the same code between two `// [readme]` lines (its common
indentation removed). Usage: check_blocks.py <repository root> <file.md>... ; --self-test also
checks that a changed line is reported. Exit status 1 on any difference.
"""
import re
import sys
import textwrap
from pathlib import Path

MARK = re.compile(r"^<!-- snippet: (\S+) \[([a-z0-9_-]+)\] -->$")


def region(path: Path, tag: str) -> str:
    lines = path.read_text().split("\n")
    marks = [i for i, l in enumerate(lines) if l.strip() == f"// [{tag}]"]
    if len(marks) != 2:
        raise SystemExit(f"{path}: expected two '// [{tag}]' lines, found {len(marks)}")
    return textwrap.dedent("\n".join(lines[marks[0] + 1 : marks[1]])).strip("\n")


def blocks(text: str):
    lines = text.split("\n")
    for i, line in enumerate(lines):
        m = MARK.match(line.strip())
        if not m:
            continue
        if i + 1 >= len(lines) or not lines[i + 1].startswith("```"):
            raise SystemExit(f"line {i + 1}: a snippet mark must be followed by a code fence")
        end = next(j for j in range(i + 2, len(lines)) if lines[j].startswith("```"))
        yield i + 1, m.group(1), m.group(2), "\n".join(lines[i + 2 : end])


def check(root: Path, md: Path, text: str) -> int:
    failures = found = 0
    for line, snippet, tag, code in blocks(text):
        found += 1
        expected = region(root / snippet, tag)
        if code != expected:
            failures += 1
            print(f"{md}:{line}: the block differs from {snippet} [{tag}]:")
            for a, b in zip(code.split("\n") + [""] * 99, expected.split("\n")):
                if a != b:
                    print(f"  doc:     {a}\n  snippet: {b}")
                    break
    if found == 0:
        print(f"{md}: no snippet marks")
        return 1
    print(f"{md}: {found} block(s) checked, {failures} different")
    return failures


def main() -> int:
    args = sys.argv[1:]
    self_test = "--self-test" in args
    args = [a for a in args if a != "--self-test"]
    root = Path(args[0])
    status = 0
    for name in args[1:]:
        md = root / name
        text = md.read_text()
        status |= check(root, md, text) != 0
        if self_test:  # a one-character change inside a marked block must be reported
            for _, _, _, code in blocks(text):
                changed = text.replace(code, code.replace(";", ",", 1), 1)
                if check(root, md, changed) == 0:
                    print(f"{md}: self-test: a changed block was not reported")
                    status = 1
    return status


if __name__ == "__main__":
    sys.exit(main())
