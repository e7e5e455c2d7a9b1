"""The built-in kernels: the committed modules under natmetric.generated, drift-checked.

:func:`targets` lists them (each scene's kernel specs); :func:`write_all`
regenerates them (``natmetric codegen``) and :func:`stale` names those whose
committed file differs from a fresh rendering (``natmetric codegen --check``,
and a test).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from natmetric.codegen.render import render
from natmetric.codegen.spec import KernelSpec

GENERATED_DIR = Path(__file__).parent.parent / "generated"


@dataclass(frozen=True)
class Target:
    """One generated module: its file name and the function building its spec."""

    module: str
    build: Callable[[], KernelSpec]

    @property
    def path(self) -> Path:
        return GENERATED_DIR / f"{self.module}.py"


def targets() -> list[Target]:
    """Every committed kernel of every registered scene, by module name."""
    from natmetric.scenes.entry import resolve
    from natmetric.scenes.registry import entries

    found = [
        Target(module, resolve(builder))
        for entry in entries().values()
        for module, builder in entry.kernels
    ]
    return sorted(found, key=lambda t: t.module)


def write_all() -> list[Path]:
    """Regenerate every target; return the paths written."""
    GENERATED_DIR.mkdir(exist_ok=True)
    init = GENERATED_DIR / "__init__.py"
    if not init.exists():
        init.write_text('"""Generated kernels (see natmetric.codegen.render); do not edit."""\n')
    out = []
    for t in targets():
        t.path.write_text(render(t.build()))
        out.append(t.path)
    return out


def stale() -> list[str]:
    """Names of targets whose committed file differs from a fresh generation."""
    bad = []
    for t in targets():
        if not t.path.exists() or t.path.read_text() != render(t.build()):
            bad.append(t.module)
    return bad
