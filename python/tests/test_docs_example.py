"""The first Python example of docs/python.md runs and prints what the page says."""
import contextlib
import io
import pathlib
import re

PAGE = pathlib.Path(__file__).resolve().parents[2] / "docs" / "python.md"


def test_docs_example_runs():
    text = PAGE.read_text()
    block = re.search(r"<!-- python example[^>]*-->\n```python\n(.*?)```", text, re.S).group(1)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(block, str(PAGE), "exec"), {})
    first = out.getvalue().splitlines()[0]
    assert first == "[[0.00066667 0.         0.        ]]", first
    assert "'omega_y': 0.001" in out.getvalue()
