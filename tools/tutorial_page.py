"""The tutorial page of the site: docs/tutorial.ipynb executed and exported as Markdown.

    python tools/tutorial_page.py [--out DIR]

Executes the notebook (in a temporary folder, as the test suite does) and writes
its Markdown export, outputs and figures included, to docs/tutorial.md and
docs/tutorial_files/ (or to DIR); the committed notebook stays without outputs.
tests/docs/test_notebook.py checks that the page holds the notebook's code, cell
for cell.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "docs/tutorial.ipynb"
HEADER = """This page is the notebook [`tutorial.ipynb`](tutorial.ipynb) as it runs
(download it to run it yourself, or open it from `docs/` in the repository).
It runs in <!-- time:tutorial -->8 s<!-- /time --> on 2 cores once the kernels
are compiled; the test suite executes it (`tests/docs/test_notebook.py`), and
`python tools/tutorial_page.py` writes this page from it.

"""


def export(out: Path) -> Path:
    """Execute the notebook and write ``out/tutorial.md`` with its figures beside it."""
    import nbformat
    from nbclient import NotebookClient
    from nbconvert import MarkdownExporter

    nb = nbformat.read(NOTEBOOK, as_version=4)
    with tempfile.TemporaryDirectory() as tmp:
        NotebookClient(nb, timeout=600, kernel_name="python3",
                       resources={"metadata": {"path": tmp}}).execute()  # fmt: skip
    body, resources = MarkdownExporter().from_notebook_node(
        nb, resources={"output_files_dir": "tutorial_files"})  # fmt: skip
    files = out / "tutorial_files"
    shutil.rmtree(files, ignore_errors=True)
    files.mkdir(parents=True)
    for name, data in resources.get("outputs", {}).items():
        (out / name).write_bytes(data)
    page = out / "tutorial.md"
    title, _, rest = body.strip().partition("\n")  # the notebook's own heading first
    page.write_text(f"{title}\n\n{HEADER}{rest.strip()}\n", encoding="utf-8")
    return page


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs",
                        help="the folder of the page (default docs/)")  # fmt: skip
    args = parser.parse_args(argv)
    print(f"wrote {export(args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
