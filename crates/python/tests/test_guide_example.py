"""The guide's Python example (docs/guide.md, "From Python") runs as
written (from the repository's folder)."""

import os
import re

from conftest import ROOT


def test_the_guide_python_example_runs(capsys, tmp_path):
    text = (ROOT / "docs" / "guide.md").read_text()
    section = text.split("## From Python", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    here = os.getcwd()
    # From any folder: the example uses the bundled cases only.
    os.chdir(tmp_path)
    try:
        exec(compile(code, "docs/guide.md", "exec"), {})
    finally:
        os.chdir(here)
    printed = capsys.readouterr().out.split("\n")
    assert 0 < float(printed[0]) < 0.01  # rel_max of Table I, about 0.64 %
    assert abs(float(printed[-4]) + 30.0) < 3.0  # Cm_alpha at 20 deg
    assert 0 < float(printed[-3]) < 0.05  # the sweep's largest rel_max, 2 to 20 deg
    assert printed[-2] == "True"  # the range identification converged
