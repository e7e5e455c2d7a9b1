"""The tutorial notebook runs from top to bottom without an error, and the tutorial page
is the notebook."""

import re
from pathlib import Path

import nbformat
from nbclient import NotebookClient

NOTEBOOK = Path(__file__).parent.parent.parent / "docs/tutorial.ipynb"


def test_the_tutorial_notebook_executes(tmp_path):
    nb = nbformat.read(NOTEBOOK, as_version=4)
    assert not any(c.get("outputs") for c in nb.cells if c.cell_type == "code")  # committed clean
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(tmp_path)}}).execute()  # fmt: skip
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    text = "".join(o.get("text", "") for o in outputs)
    assert "ok steady-yield" in text and "checks passed" in text
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(images) >= 3  # profiles with the space-time diagram, the time series, Fig. A2


def test_the_tutorial_page_is_the_notebook_cell_for_cell():
    """docs/tutorial.md is the notebook's Markdown export (tools/tutorial_page.py): every
    code cell, in order, with a figure for each figure the notebook draws."""
    nb = nbformat.read(NOTEBOOK, as_version=4)
    page = (NOTEBOOK.parent / "tutorial.md").read_text()
    at = 0
    for cell in nb.cells:
        if cell.cell_type == "code":
            at = page.find(cell.source.strip(), at)
            assert at >= 0, cell.source[:80]
    figures = re.findall(r"!\[png\]\((tutorial_files/[\w.]+)\)", page)
    assert len(figures) >= 3 and all((NOTEBOOK.parent / f).exists() for f in figures)
