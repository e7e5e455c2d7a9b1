"""Finding scenes: registered names, entry points, ``module:NAME`` and ``file.py:NAME``.

Scenes are found only through here.  The built-in scene packages and any
other package declare themselves in the entry-point group ``natmetric.scenes``
(each entry point loads a :class:`~natmetric.scenes.base.SceneEntry` or a
:class:`~natmetric.scenes.base.Scene`); :func:`register` adds one at run
time.  :func:`get_scene` resolves what a user types after ``natmetric run``:
a registered name, a module path with the attribute holding the scene
(``mypkg.scenes:shear``), or a Python file with it
(``examples/planar_extension.py:scene``).  Code generation takes the
committed kernels from :func:`entries`, and the command line its subcommands.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from importlib.metadata import entry_points
from pathlib import Path

from natmetric.errors import NatmetricInputError
from natmetric.scenes.entry import SceneEntry

ENTRY_POINT_GROUP = "natmetric.scenes"
_REGISTRY: dict[str, SceneEntry] = {}
_DECLARED: dict = {}  # name -> Scene


def _scene_type():
    from natmetric.scenes.base import Scene  # sympy: only when a declaration is handled

    return Scene


def register(scene):
    """Register a :class:`~natmetric.scenes.base.Scene` (or a :class:`SceneEntry`) under
    its name; a different scene under a name already taken is refused."""
    if isinstance(scene, SceneEntry):
        old = _REGISTRY.get(scene.name)
        if old is not None and old != scene:
            raise NatmetricInputError(f"a different scene named {scene.name!r} is registered")
        _REGISTRY[scene.name] = scene
        return scene
    if not isinstance(scene, _scene_type()):
        raise NatmetricInputError(f"register: expected a Scene, got {type(scene).__name__}")
    old = _DECLARED.get(scene.name)
    if (old is not None and old.digest() != scene.digest()) or (
        old is None and scene.name in _REGISTRY
    ):
        raise NatmetricInputError(f"a different scene named {scene.name!r} is registered")
    _DECLARED[scene.name] = scene
    _REGISTRY[scene.name] = SceneEntry(scene.name, scene.doc)
    return scene


def entries() -> dict[str, SceneEntry]:
    """Every scene entry by name: the entry points' and the registered ones, sorted."""
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        if ep.name not in _REGISTRY:
            obj = ep.load()
            if isinstance(obj, SceneEntry):
                register(obj)
            else:
                register(_as_scene(obj, f"entry point {ep.name}"))
    return dict(sorted(_REGISTRY.items()))


def _as_scene(obj, where: str):
    Scene = _scene_type()
    if callable(obj) and not isinstance(obj, Scene):
        obj = obj()
    if not isinstance(obj, Scene):
        raise NatmetricInputError(f"{where} is a {type(obj).__name__}, not a natmetric Scene")
    return obj


def get_scene(spec):
    """A scene by name, by ``module:NAME`` or by ``path/to/file.py:NAME``.

    Parameters
    ----------
    spec : str or Scene
        A registered name (``"slope"``, ``"shear"``, ...; see the entry-point
        group ``natmetric.scenes``), ``"module:NAME"``, ``"file.py:NAME"`` (NAME a
        Scene or a function returning one), or a Scene (returned as it is).

    Returns
    -------
    Scene
    """
    if not isinstance(spec, str):
        return _as_scene(spec, "get_scene")
    if ":" not in spec:
        found = entries()
        if spec in _DECLARED:
            return _DECLARED[spec]
        if spec in found:
            return found[spec].scene()
        raise NatmetricInputError(
            f"unknown scene {spec!r}; registered: {', '.join(found) or 'none'}; "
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
