"""A scene as the registry holds it (no sympy: listing scenes stays light).

A :class:`SceneEntry` names, by "module:attribute" references imported only
when used, what a scene package provides beyond its declaration.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from natmetric.errors import NatmetricInputError


def resolve(ref: str):
    """The object a "module:attribute" reference names (imported on first use)."""
    module, _, attr = ref.partition(":")
    return getattr(importlib.import_module(module), attr)


@dataclass(frozen=True)
class SceneEntry:
    """A scene as the registry holds it: the declaration and what a scene package adds.

    References are "module:attribute" strings, imported only when used (so that the
    command line can list every scene without loading sympy).  ``declaration``:
    a function returning the :class:`Scene` (``natmetric derive/run/codegen NAME``);
    ``kernels``: (generated module, builder of its KernelSpec) for the kernels
    committed under natmetric.generated; ``commands``: a function adding the scene's
    subcommands to the command line's subparsers; ``derive``: a function printing
    the scene's own derivation for ``natmetric derive NAME`` (args -> exit code).
    """

    name: str
    doc: str = ""
    declaration: str = ""
    kernels: tuple[tuple[str, str], ...] = ()
    commands: str = ""
    derive: str = ""

    def scene(self):
        """The declared :class:`~natmetric.scenes.base.Scene`."""
        from natmetric.scenes.base import Scene

        if not self.declaration:
            raise NatmetricInputError(
                f"scene {self.name} has no declaration: it is not a continuum map r(xi, t) "
                f"({self.doc or 'see natmetric ' + self.name})"
            )
        obj = resolve(self.declaration)
        return obj() if callable(obj) and not isinstance(obj, Scene) else obj
