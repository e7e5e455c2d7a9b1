"""What a user reads speaks of the software and the physics, not of how the project is run."""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parent.parent.parent
FORBIDDEN = re.compile(
    r"issue [0-9]|issue bound|goal met|goals_met|\.\./shared|\.ci/run|DESIGN\.md|this machine",
    re.I,
)


def _texts():
    yield ROOT / "README.md"
    for folder in ("docs", "src"):
        for p in sorted((ROOT / folder).rglob("*")):
            if p.suffix in (".md", ".py", ".ipynb", ".yml") and "__pycache__" not in p.parts:
                yield p


def test_no_project_bookkeeping_in_the_readme_docs_or_sources():
    hits = [f"{p.relative_to(ROOT)}:{n}: {line.strip()}"
            for p in _texts() for n, line in enumerate(p.read_text().splitlines(), 1)
            if FORBIDDEN.search(line)]  # fmt: skip
    assert not hits, "\n".join(hits)


def test_the_check_catches_bookkeeping():
    assert FORBIDDEN.search("the (issue bound) held") and FORBIDDEN.search("Goal met: yes")
    assert not FORBIDDEN.search("the residual tension is the memory")


def test_no_bookkeeping_in_the_command_line_help():
    from natmetric.cli.main import build_parser

    parser = build_parser()
    sub = parser._subparsers._group_actions[0].choices
    texts = [parser.format_help(), *(p.format_help() for p in sub.values())]
    assert not [t for t in texts if FORBIDDEN.search(t)]
    done = subprocess.run([sys.executable, "-m", "natmetric", "--version"],
                          capture_output=True, text=True, timeout=60)  # fmt: skip
    assert done.returncode == 0 and re.fullmatch(r"natmetric \d+\.\d+\.\d+\n", done.stdout)
