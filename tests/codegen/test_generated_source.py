"""Generated source holds only checked names and printed expressions: every call in every
generated module is one of its own functions, a builtin number function, or math, numpy
and numba's, and a spec holding anything else is never printed."""

import ast
from pathlib import Path

import pytest
import sympy as sp

from natmetric.codegen.build import source
from natmetric.codegen.render import UnsafeSpecError, render
from natmetric.codegen.spec import KernelSpec

GENERATED = Path(__file__).resolve().parents[2] / "src" / "natmetric" / "generated"
MODULES = {"math", "numpy", "np", "numba", "functools"}
BUILTINS = {"abs", "float", "int", "max", "min", "range", "len", "round", "njit", "prange"}
IMPORTS = {"functools", "math", "numpy", "natmetric.jit"}


def foreign_calls(text: str) -> list[str]:
    """Every call and import of a module's source that is not its own, math, numpy or
    numba's (or a builtin number function)."""
    tree = ast.parse(text)
    own = {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            f = node.func
            ok = (isinstance(f, ast.Name) and f.id in own | BUILTINS) or (
                isinstance(f, ast.Attribute) and isinstance(f.value, ast.Name)
                and f.value.id in MODULES
            )  # fmt: skip
            if not ok:
                out.append(ast.unparse(node))
        elif isinstance(node, ast.Import):
            out += [a.name for a in node.names if a.name not in IMPORTS]
        elif isinstance(node, ast.ImportFrom) and node.module not in IMPORTS:
            out.append(f"from {node.module}")
    return out


@pytest.mark.parametrize("path", sorted(GENERATED.glob("*_kernel.py")), ids=lambda p: p.stem)
def test_every_committed_module_calls_only_math_numpy_and_numba(path):
    assert foreign_calls(path.read_text()) == []


def test_every_user_scene_module_calls_only_math_numpy_and_numba(example_scenes):
    for scene in example_scenes.values():
        assert foreign_calls(source(scene)) == []


def test_the_scan_catches_a_foreign_call():
    assert foreign_calls("def f():\n    return __import__('os').system('x')\n")
    assert foreign_calls("import os\n") == ["os"]
    assert foreign_calls("import math\ndef f(x):\n    return math.exp(x) + f(x)\n") == []


def test_a_spec_with_a_symbol_or_name_that_is_not_an_identifier_is_never_printed():
    x = sp.Symbol("x", real=True)
    ok = dict(name="s", fields=("x",), params=("p0",), aux=(), rates=(-x,))
    assert "def rates(x, d_x, p0)" in render(KernelSpec(**ok))
    bad = [{"rates": (sp.Symbol("__import__('os').system('x')"),)},
           {"params": ("p0=__import__('os')",)},
           {"rates": (sp.Function("os.system")(x),)},
           {"fields": ("x", "x")}]  # fmt: skip
    for change in bad:
        with pytest.raises(UnsafeSpecError):
            render(KernelSpec(**{**ok, **change}))
