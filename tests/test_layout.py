"""The package layout: each pipeline stage imports only what lies upstream of it.

symbolic -> (nothing of natmetric's pipeline); numerics -> no sympy, no symbolic;
codegen, numerics, studies, symbolic and cli find scenes through the registry and
never import one by name; the library never imports the command line; no module
imports another's private names; no function takes more than six positional
parameters (generated pointwise kernels and their hand-written peer excepted).
"""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).parent.parent / "src" / "natmetric"
#: the scene modules every layer may use: the declaration, its law, the registry
SCENE_FRAMEWORK = {"base", "entry", "law", "registry"}
GENERIC = ("symbolic", "codegen", "numerics", "studies", "cli")
DOWNSTREAM_OF_SYMBOLIC = [
    ["natmetric", s] for s in ("scenes", "numerics", "codegen", "studies", "cli")
]
#: pointwise functions with one scalar per field (numba inlines them), by design
SCALAR_KERNELS = {("scenes/slope/peers.py", "_rates")}


def _imports(path: Path):
    """(imported module, names) for every import in the file."""
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, ()
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module, tuple(a.name for a in node.names)


def violations(root: Path) -> list[str]:
    """Every breach of the module docstring's rules in the package at ``root``."""
    out = []
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        if rel.startswith("generated/"):
            continue
        stage = rel.split("/")[0]
        for module, names in _imports(path):
            parts = module.split(".")
            scene = parts[:2] == ["natmetric", "scenes"] and len(parts) > 2
            if stage in GENERIC and scene and parts[2] not in SCENE_FRAMEWORK:
                out.append(f"{rel} imports the scene {module} by name")
            if stage in GENERIC and parts[:2] == ["natmetric", "generated"] and len(parts) > 2:
                out.append(f"{rel} imports the generated {module} by name")
            if stage == "numerics" and (
                parts[0] == "sympy" or parts[:2] == ["natmetric", "symbolic"]
            ):
                out.append(f"{rel} (numerics) imports {module}")
            if stage == "symbolic" and parts[:2] in DOWNSTREAM_OF_SYMBOLIC:
                out.append(f"{rel} (symbolic) imports {module}")
            if stage not in ("cli", "__main__.py") and parts[:2] == ["natmetric", "cli"]:
                out.append(f"{rel} imports the command line ({module})")
            if parts[0] == "natmetric":
                private = [n for n in names if n.startswith("_") and not n.startswith("__")]
                if private:
                    out.append(f"{rel} imports private {', '.join(private)} from {module}")
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                args = [*node.args.posonlyargs, *node.args.args]
                n = len(args) - (1 if args and args[0].arg in ("self", "cls") else 0)
                if n > 6 and (rel, node.name) not in SCALAR_KERNELS:
                    out.append(f"{rel}: {node.name} takes {n} positional parameters")
    return out


def test_the_package_keeps_its_layout():
    assert violations(PACKAGE) == []


@pytest.mark.parametrize(
    ("where", "source", "caught"),
    [
        ("codegen/x.py", "from natmetric.scenes.slope.model import kernel_spec\n", "by name"),
        ("numerics/x.py", "import sympy\n", "(numerics) imports sympy"),
        ("symbolic/x.py", "from natmetric.numerics import problem\n", "(symbolic) imports"),
        ("studies/x.py", "from natmetric.cli import main\n", "imports the command line"),
        ("scenes/x.py", "from natmetric.scenes.slope.flow import _call\n", "private _call"),
        ("studies/x.py", "def f(a, b, c, d, e, f, g):\n    pass\n", "7 positional"),
    ],
)
def test_each_rule_catches_its_breach(tmp_path, where, source, caught):
    path = tmp_path / where
    path.parent.mkdir(parents=True)
    path.write_text(source)
    found = violations(tmp_path)
    assert len(found) == 1 and caught in found[0]
