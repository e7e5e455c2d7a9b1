"""The package layout: each pipeline stage imports only what lies upstream of it.

The layers, from the ground up (LAYER_NAMES): errors, params, jit and version; symbolic,
numerics (and the generated kernels); the scene framework (base, law, entry,
registry); codegen; studies; the scene folders; the command line, the
derivation scripts and the package's face.  No module imports one of a higher
layer, and no modules import each other in a loop.  Besides: numerics loads no
sympy and no symbolic module; the declaration, codegen, numerics, studies,
symbolic and cli find scenes through the registry and never import one by name; no scene folder
imports another's modules; the library never imports the command line; no
module imports another's private names; no function takes, and no call passes,
more than six positional parameters (generated pointwise kernels and their
hand-written peer excepted).
"""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent
PACKAGE = ROOT / "src" / "natmetric"
DERIVATIONS = ROOT / "derivations"
GENERIC = ("symbolic", "declaration", "codegen", "numerics", "studies", "cli")
DOWNSTREAM_OF_SYMBOLIC = [
    ["natmetric", s] for s in ("scenes", "numerics", "codegen", "studies", "cli")
]
#: pointwise functions with one scalar per field (numba inlines them), by design
SCALAR_KERNELS = {("scenes/slope/peers.py", "_rates"), ("scenes/slope/peers.py", "rates_numpy"),
                  ("numerics/kernel_interface.py", "point_rates"),
                  ("numerics/mpm.py", "point_rates"), ("numerics/mpm.py", "_law")}
LAYER_NAMES = ("ground", "core", "declaration", "codegen", "studies", "scene folders", "top")


def layer(rel: str) -> int:
    """The layer of a module by its path in the package (``derivations/...`` for the scripts)."""
    parts = rel.split("/")
    if rel in ("errors.py", "params.py", "jit.py", "version.py"):
        return 0
    if parts[0] in ("symbolic", "numerics", "generated"):
        return 1
    if parts[0] == "declaration":
        return 2
    if parts[0] == "scenes":
        return 5
    if parts[0] == "codegen":
        return 3
    if parts[0] == "studies":
        return 4
    return 6  # cli, __main__, the package's face, the derivation scripts


def _imports(path: Path, rel: str = ""):
    """(imported module, names, line) for every import in the file; a relative import is
    resolved against the module's package (``rel``, its path in the package)."""
    tree = ast.parse(path.read_text())
    package = ["natmetric", *rel.split("/")[:-1]]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, (), node.lineno
        elif isinstance(node, ast.ImportFrom) and (node.module or node.level):
            module = node.module or ""
            if node.level:
                base = package[: len(package) - node.level + 1]
                module = ".".join([*base, *([module] if module else [])])
            yield module, tuple(a.name for a in node.names), node.lineno


def _public_refs(path: Path) -> list[str]:
    """The modules a scene package's PUBLIC names point at ("module:attr" strings)."""
    for node in ast.parse(path.read_text()).body:
        if (isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "PUBLIC"
                                                 for t in node.targets)
                and isinstance(node.value, ast.Dict)):  # fmt: skip
            return [v.value.partition(":")[0] for v in node.value.values
                    if isinstance(v, ast.Constant) and isinstance(v.value, str)]  # fmt: skip
    return []


def _modules(root: Path, derivations: Path | None = None) -> dict[str, Path]:
    """Every module of the tree by its path relative to the package ("a/b.py")."""
    out = {p.relative_to(root).as_posix(): p for p in sorted(root.rglob("*.py"))}
    if derivations is not None and derivations.is_dir():
        out.update({f"derivations/{p.name}": p for p in sorted(derivations.glob("*.py"))})
    return out


def _target(module: str, known: dict[str, Path]) -> str | None:
    """The package path a ``natmetric.*`` import names (the module, or a package's
    __init__), or None when it is not one of ``known``."""
    parts = module.split(".")
    if parts[0] != "natmetric":
        return None
    rest = parts[1:]
    if rest[:1] == ["derivations"]:
        candidates = [f"derivations/{rest[1]}.py" if len(rest) > 1 else "derivations/__init__.py"]
    else:
        base = "/".join(rest)
        candidates = [f"{base}.py", f"{base}/__init__.py"] if rest else ["__init__.py"]
    return next((c for c in candidates if c in known), None)


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def violations(root: Path, derivations: Path | None = None) -> list[str]:
    """Every breach of the module docstring's rules in the package at ``root``."""
    out = []
    known = _modules(root, derivations)
    graph: dict[str, set[str]] = {}
    for rel, path in known.items():
        if rel.startswith("generated/"):
            continue
        stage = rel.split("/")[0]
        folder = rel.split("/")[1] if stage == "scenes" and rel.count("/") >= 2 else None
        if folder and rel.endswith("__init__.py"):  # the package's public names
            for module in _public_refs(path):
                parts = module.split(".")
                if parts[:2] == ["natmetric", "scenes"] and len(parts) > 2 and parts[2] != folder:
                    out.append(f"{rel} (the {folder} scene) names another scene's {module} "
                               "in PUBLIC")  # fmt: skip
        for module, names, line in _imports(path, rel):
            parts = module.split(".")
            # ``from natmetric.scenes import slope`` names the module natmetric.scenes.slope
            named = [parts, *([*module.split("."), n] for n in names)]
            scenes = [q for q in named if q[:2] == ["natmetric", "scenes"] and len(q) > 2]
            scene = bool(scenes)
            if stage in GENERIC and scene:
                out.append(f"{rel} imports the scene {module} by name")
            if folder and any(q[2] != folder for q in scenes):
                out.append(f"{rel} (the {folder} scene) imports another scene's {module}")
            generated = [q for q in named if q[:2] == ["natmetric", "generated"] and len(q) > 2]
            if stage in GENERIC and generated:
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
            # ``from package import module`` imports the module, not the package's face
            targets = [t for t in (_target(f"{module}.{n}", known) for n in names) if t]
            targets = targets or [t for t in (_target(module, known),) if t]
            for target in targets:
                if target == rel:
                    continue
                graph.setdefault(rel, set()).add(target)
                if layer(target) > layer(rel):
                    out.append(
                        f"{rel}:{line} ({LAYER_NAMES[layer(rel)]}) imports {module} "
                        f"({LAYER_NAMES[layer(target)]}): a higher layer"
                    )
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                args = [*node.args.posonlyargs, *node.args.args]
                n = len(args) - (1 if args and args[0].arg in ("self", "cls") else 0)
                if n > 6 and (rel, node.name) not in SCALAR_KERNELS:
                    out.append(f"{rel}: {node.name} takes {n} positional parameters")
            if isinstance(node, ast.Call):
                n = sum(not isinstance(a, ast.Starred) for a in node.args)
                callee = getattr(node.func, "id", getattr(node.func, "attr", ""))
                if n > 6 and (rel, callee) not in SCALAR_KERNELS:
                    out.append(f"{rel}:{node.lineno}: a call of {callee} with {n} positional "
                               "arguments (build records by keyword)")  # fmt: skip
    for comp in _cycles(graph):
        out.append(f"modules import each other in a loop: {' -> '.join(comp)}")
    return out


def test_the_package_keeps_its_layout():
    assert violations(PACKAGE, DERIVATIONS) == []


@pytest.mark.parametrize(
    ("where", "source", "caught"),
    [
        ("codegen/x.py", "from natmetric.scenes.slope.model import kernel_spec\n", "by name"),
        ("numerics/x.py", "import sympy\n", "(numerics) imports sympy"),
        ("symbolic/x.py", "from natmetric.numerics import problem\n", "(symbolic) imports"),
        ("studies/x.py", "from natmetric.cli import main\n", "imports the command line"),
        ("scenes/x.py", "from natmetric.scenes.slope.flow import _call\n", "private _call"),
        ("studies/x.py", "def f(a, b, c, d, e, f, g):\n    pass\n", "7 positional"),
        ("studies/x.py", "f(1, 2, 3, 4, 5, 6, 7)\n", "with 7 positional arguments"),
        ("scenes/drying/x.py", "from natmetric.scenes.slope import flow\n", "another scene's"),
        ("scenes/drying/x.py", "from natmetric.scenes import slope\n", "another scene's"),
        ("scenes/drying/x.py", "from ..slope import flow\n", "another scene's"),
        ("scenes/drying/__init__.py", "PUBLIC = {'f': 'natmetric.scenes.slope.flow:f'}\n",
         "in PUBLIC"),
        ("studies/x.py", "from natmetric.generated import slope_kernel\n", "generated"),
    ],
)
def test_each_rule_catches_its_breach(tmp_path, where, source, caught):
    path = tmp_path / where
    path.parent.mkdir(parents=True)
    path.write_text(source)
    found = [v for v in violations(tmp_path) if "higher layer" not in v]
    assert len(found) == 1 and caught in found[0]


def test_an_import_from_a_lower_layer_to_a_higher_one_is_caught(tmp_path):
    for rel, text in (("declaration/scene.py", "from natmetric.codegen import spec\n"),
                      ("codegen/spec.py", "")):  # fmt: skip
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text(text)
    found = violations(tmp_path)
    assert len(found) == 1 and "declaration/scene.py:1 (declaration) imports" in found[0]
    assert "(codegen): a higher layer" in found[0]


def test_a_loop_of_imports_is_caught(tmp_path):
    (tmp_path / "studies").mkdir()
    (tmp_path / "studies/a.py").write_text("def f():\n    from natmetric.studies import b\n")
    (tmp_path / "studies/b.py").write_text("from natmetric.studies import a\n")
    assert violations(tmp_path) == ["modules import each other in a loop: studies/a.py -> "
                                    "studies/b.py"]  # fmt: skip
