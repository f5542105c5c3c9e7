"""The getting-started notebook (examples/notebooks/getting-started.ipynb,
which CI executes) is committed as a reader should first see it: without
outputs, and using the bundled cases, so that it runs wherever the package
is installed, not only from the repository's folder."""

import json

from conftest import ROOT

NOTEBOOK = ROOT / "examples" / "notebooks" / "getting-started.ipynb"


def test_the_notebook_is_committed_without_outputs():
    nb = json.loads(NOTEBOOK.read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert len(code) >= 10
    for c in code:
        assert c["outputs"] == [] and c["execution_count"] is None, "".join(c["source"])[:80]


def test_the_notebook_covers_the_getting_started_path_with_bundled_cases():
    nb = json.loads(NOTEBOOK.read_text())
    text = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    for call in ("tc.cases.load(", "tc.compare(", "plt.", "with_values(", "tc.sweep(", "tc.fit(", "tc.identify("):
        assert call in text, call
    # No path into the repository: every file is a bundled one.
    assert "cases/" not in text and "Case.load(\"" not in text
