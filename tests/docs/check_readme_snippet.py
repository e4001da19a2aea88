#!/usr/bin/env python3
"""README.md's "Check your own contact measure" code block is the region between the two
"// [readme]" lines of docs/snippets/check_own_measure.cpp (dedented), which CI builds and runs,
so the README's checker example compiles and does what it says. Usage: check_readme_snippet.py ROOT"""
import pathlib
import re
import sys
import textwrap


def readme_block(text):
    section = text.split("### Check your own contact measure", 1)[1]
    match = re.search(r"```cpp\n(.*?)```", section, re.S)
    if not match:
        sys.exit("README.md: no ```cpp block under 'Check your own contact measure'")
    return match.group(1)


def snippet_region(text):
    parts = re.split(r"^[ \t]*// \[readme\]\n", text, flags=re.M)
    if len(parts) != 3:
        sys.exit("check_own_measure.cpp: expected exactly two '// [readme]' lines")
    return textwrap.dedent(parts[1])


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    readme = readme_block((root / "README.md").read_text(encoding="utf-8"))
    snippet = snippet_region((root / "docs/snippets/check_own_measure.cpp").read_text(encoding="utf-8"))
    if readme != snippet:
        import difflib
        sys.stdout.writelines(difflib.unified_diff(snippet.splitlines(True), readme.splitlines(True),
                                                   "check_own_measure.cpp [readme]", "README.md"))
        sys.exit("README.md's checker block differs from docs/snippets/check_own_measure.cpp")
    print(f"README.md's checker block = check_own_measure.cpp's [readme] region ({len(readme.splitlines())} lines)")


if __name__ == "__main__":
    main()
