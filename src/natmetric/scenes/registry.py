"""Finding scenes: registered names, entry points, ``module:NAME`` and ``file.py:NAME``.

:func:`get_scene` resolves what a user types after ``natmetric run``: a name
registered here or by another package through the entry-point group
``natmetric.scenes`` (each entry point loads a :class:`Scene`), a module path
with the attribute holding the scene (``mypkg.scenes:shear``), or a Python
file with it (``examples/planar_extension.py:scene``).  Generic layers
(codegen, numerics, studies, the command line) find scenes only through here.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from importlib.metadata import entry_points
from pathlib import Path

from natmetric.errors import NatmetricInputError
from natmetric.scenes.base import Scene

ENTRY_POINT_GROUP = "natmetric.scenes"
_REGISTRY: dict[str, Scene] = {}


def register(scene: Scene) -> Scene:
    """Register ``scene`` under its name (a second scene of the same name is refused)."""
    if not isinstance(scene, Scene):
        raise NatmetricInputError(f"register: expected a Scene, got {type(scene).__name__}")
    old = _REGISTRY.get(scene.name)
    if old is not None and old.digest() != scene.digest():
        raise NatmetricInputError(f"a different scene named {scene.name!r} is registered")
    _REGISTRY[scene.name] = scene
    return scene


def registered() -> dict[str, Scene]:
    """Every registered scene by name, entry points included."""
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        if ep.name not in _REGISTRY:
            register(_as_scene(ep.load(), f"entry point {ep.name}"))
    return dict(_REGISTRY)


def _as_scene(obj, where: str) -> Scene:
    if callable(obj) and not isinstance(obj, Scene):
        obj = obj()
    if not isinstance(obj, Scene):
        raise NatmetricInputError(f"{where} is a {type(obj).__name__}, not a natmetric Scene")
    return obj


def get_scene(spec: str | Scene) -> Scene:
    """The scene ``spec`` names (see the module docstring)."""
    if isinstance(spec, Scene):
        return spec
    if ":" not in spec:
        scenes = registered()
        if spec in scenes:
            return scenes[spec]
        raise NatmetricInputError(
            f"unknown scene {spec!r}; registered: {', '.join(sorted(scenes)) or 'none'}; "
            "or give module:NAME or path/to/file.py:NAME"
        )
    where, _, attr = spec.rpartition(":")
    if where.endswith(".py"):
        path = Path(where)
        if not path.is_file():
            raise NatmetricInputError(f"scene file {where!r} does not exist")
        name = f"natmetric_user_{path.stem}_{abs(hash(str(path.resolve())))}"
        mspec = importlib.util.spec_from_file_location(name, path)
        if mspec is None or mspec.loader is None:
            raise NatmetricInputError(f"cannot load {where!r} as a Python file")
        module = importlib.util.module_from_spec(mspec)
        sys.modules[name] = module
        mspec.loader.exec_module(module)
    else:
        try:
            module = importlib.import_module(where)
        except ImportError as exc:
            raise NatmetricInputError(f"cannot import {where!r}: {exc}") from None
    if not hasattr(module, attr):
        raise NatmetricInputError(f"{where} has no attribute {attr!r}")
    return _as_scene(getattr(module, attr), spec)
