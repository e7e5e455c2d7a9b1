"""docs/guide/reliability.md: the class list of bad input and faults stays true, every test
it names exists (a file, and a test function defined in it)."""

import ast
import re
from pathlib import Path

ROOT = Path(__file__).parent.parent.parent
PAGE = ROOT / "docs" / "guide" / "reliability.md"
NAMED = re.compile(r"`(tests/[\w/]+\.py)::(\w+)`")
#: the one class not yet refused (flags that do not apply), said so in the table
OPEN = "not yet refused"


def rows() -> list[list[str]]:
    """The class table's rows, as cells (the table whose header starts with '| #')."""
    lines = PAGE.read_text().split("| # |", 1)[1].splitlines()[2:]
    return [[c.strip() for c in ln.strip().strip("|").split("|")] for ln in lines
            if ln.startswith("|")]  # fmt: skip


def defined(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    return {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}


def missing_tests(table: list[list[str]]) -> list[str]:
    """Every test a row names that does not exist, and every row that names none (unless
    it says it is open)."""
    out = []
    for cells in table:
        named = NAMED.findall(cells[-1])
        if not named and OPEN not in cells[2]:
            out.append(f"row {cells[0]} names no test")
        for file, name in named:
            path = ROOT / file
            if not path.is_file() or name not in defined(path):
                out.append(f"row {cells[0]}: {file}::{name} does not exist")
    return out


def test_the_class_list_has_its_88_classes_numbered_in_order():
    table = rows()
    assert [int(c[0]) for c in table] == list(range(1, 89))
    assert sum(OPEN in c[2] for c in table) == 1


def test_every_test_the_class_list_names_exists():
    assert missing_tests(rows()) == []


def test_the_check_catches_a_test_that_does_not_exist():
    fake = [["1", "x", "y", "`tests/test_layout.py::test_no_such_test`"], ["2", "x", "y", ""]]
    assert missing_tests(fake) == ["row 1: tests/test_layout.py::test_no_such_test does not "
                                   "exist", "row 2 names no test"]  # fmt: skip
