"""docs/python.md: every python block runs, in order, in one namespace."""

import re

from conftest import REPO


def test_python_md_runs(golden):
    text = (REPO / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 10
    ns = {}
    for i, b in enumerate(blocks):
        exec(compile(b, f"docs/python.md block {i + 1}", "exec"), ns)
    # The numbers the page asserts are the golden file's.
    assert golden["002.4.5.4.K_range"]["expected"]["K_max_exclusive"] == 171 / 395
    assert golden["000.A2.NSD"]["expected"]["a"] == 0.8860957780720714


def test_readme_python_lines_run(capsys):
    text = (REPO / "README.md").read_text()
    [block] = re.findall(r"```python\n(.*?)```", text, re.S)
    exec(compile(block, "README.md", "exec"), {})
    assert capsys.readouterr().out == "0 < K < 171/395\n"
