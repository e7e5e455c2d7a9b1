"""Generated code for a declared scene: written to a per-user cache, loaded, compiled once.

:func:`build` derives the scene's law (:func:`natmetric.declaration.law.derive`),
renders its kernel with the integrator templates (:mod:`natmetric.codegen.render`)
and writes it under :func:`cache_root` in a folder keyed by a hash of the
declaration, the natmetric version and the generator version; never into the
installed package.  numba caches the compiled functions beside the module
(``__pycache__``), so a second run in a new process loads them and pays no
compile.  :func:`write` puts the same module anywhere (``natmetric codegen
SCENE --out DIR``).

The cache is never trusted blindly: beside each module its sha256 is kept
(``NAME_kernel.py.sha256``), checked before the module is loaded, and a module that
does not match (truncated, edited) is generated again, with a warning.  A cache
folder that cannot be used ($NATMETRIC_CACHE_DIR a file, under a file, read-only)
is said in one warning, and a temporary folder serves for the run instead.
"""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.util
import logging
import os
import sys
import tempfile
from pathlib import Path
from types import ModuleType

from natmetric.declaration.scene import Scene
from natmetric.version import __version__

LOG = logging.getLogger(__name__)
_LOADED: dict[Path, ModuleType] = {}
#: the folder each asked-for cache root resolved to in this process (itself, or a
#: temporary stand-in when it cannot be used)
_ROOTS: dict[Path, Path] = {}


def cache_root() -> Path:
    """Where generated scene modules go: $NATMETRIC_CACHE_DIR, else
    $XDG_CACHE_HOME/natmetric, else ~/.cache/natmetric; a temporary folder (with a
    warning) when that one cannot be created or written."""
    env = os.environ.get("NATMETRIC_CACHE_DIR")
    if env:
        asked = Path(env)
    else:
        base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
        asked = Path(base) / "natmetric"
    if asked not in _ROOTS:
        _ROOTS[asked] = _usable(asked)
    return _ROOTS[asked]


def _usable(root: Path) -> Path:
    """``root`` if a module can be written there, else a temporary folder, said once."""
    try:
        root.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=root, prefix=".natmetric-probe-")
        os.close(fd)
        os.unlink(probe)
        return root
    except OSError as exc:
        fallback = Path(tempfile.mkdtemp(prefix="natmetric-cache-"))
        LOG.warning("natmetric: the cache folder %s cannot be used (%s); generated code goes "
                    "to %s for this run (set NATMETRIC_CACHE_DIR to a writable folder)",
                    root, exc.strerror or exc, fallback)  # fmt: skip
        return fallback


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def hash_path(path: Path) -> Path:
    """Where the sha256 of a cached module is kept: beside it, ``.sha256`` appended."""
    return path.with_name(path.name + ".sha256")


def intact(path: Path) -> bool:
    """Whether the cached module at ``path`` is the one written there (its sha256 matches
    the one kept beside it)."""
    try:
        return hash_path(path).read_text().strip() == _sha256(path)
    except OSError:
        return False


#: The modules whose source decides a scene's generated code (their text is hashed
#: into the cache key, so a changed natmetric never loads a stale module).
GENERATOR_MODULES = (
    "natmetric.codegen.declared",
    "natmetric.codegen.render",
    "natmetric.codegen.spec",
    "natmetric.declaration.law",
    "natmetric.declaration.plane",
    "natmetric.declaration.scene",
    "natmetric.numerics.mpm",
    "natmetric.numerics.problem",
    "natmetric.numerics.richtmyer",
    "natmetric.numerics.rk4",
    "natmetric.numerics.schedules",
)


def key(scene: Scene) -> str:
    """The cache key: the declaration's hash, the natmetric version and the source of
    the generator (GENERATOR_MODULES)."""
    h = hashlib.sha256(f"{scene.digest()}|{__version__}".encode())
    for name in GENERATOR_MODULES:
        h.update(Path(importlib.util.find_spec(name).origin).read_bytes())
    return h.hexdigest()[:16]


def source(scene: Scene, spec_text: str = "") -> str:
    """The text of the scene's generated module (derives the law: sympy, seconds)."""
    from natmetric.codegen.declared import kernel_spec
    from natmetric.codegen.render import render
    from natmetric.declaration.law import derive

    derived = derive(scene)
    spec = kernel_spec(derived)
    how = (
        f"Regenerate with `natmetric codegen {spec_text} --out DIR`."
        if spec_text
        else "Regenerate with natmetric.codegen.build.write(scene, DIR)."
    )
    constants = {
        "DECLARATION_SHA256": scene.digest(),
        "NATMETRIC_VERSION": __version__,
        "COLUMN": derived.column,
        "BOUNDARY": tuple((side, f, str(e)) for side, f, e in derived.boundary),
        "STATE": derived.state,
        "OBSERVABLES": tuple(derived.observables),
    }
    spec = dataclasses.replace(spec, source=f"the declared scene {scene.name}")
    return render(spec, regenerate=how, constants=constants)


def write(scene: Scene, directory: Path, spec_text: str = "") -> Path:
    """Write the scene's module to ``directory`` (atomically: a complete file or none) and
    its sha256 beside it."""
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{scene.name}_kernel.py"
    text = source(scene, spec_text)
    _atomic(path, text)
    _atomic(hash_path(path), hashlib.sha256(text.encode()).hexdigest() + "\n")
    return path


def _atomic(path: Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` through a temporary file and a rename."""
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        tmp.write_bytes(text.encode())
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def build(scene: Scene, spec_text: str = "") -> ModuleType:
    """The scene's generated module, from the cache or generated into it now."""
    folder = cache_root() / __version__ / f"{scene.name}-{key(scene)}"
    path = folder / f"{scene.name}_kernel.py"
    if path in _LOADED:
        return _LOADED[path]
    if not intact(path):  # missing, or not what was written: generate it (again)
        if path.exists():
            LOG.warning("natmetric: the cached module %s is not the one generated for this "
                        "scene (its sha256 differs); generating it again", path)  # fmt: skip
        write(scene, folder, spec_text)
    name = f"natmetric_scene_{scene.name}_{key(scene)}"
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    if scene.digest() != module.DECLARATION_SHA256:  # pragma: no cover - a corrupted cache
        raise RuntimeError(f"the cached module {path} is not this declaration's; delete it")
    _LOADED[path] = module
    return module
