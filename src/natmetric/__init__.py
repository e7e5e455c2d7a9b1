"""natmetric: Lagrangian continuum mechanics on a relaxing natural metric.

The model is T. Ooshida's elastoplastic paste (arXiv:0804.0966): stress from the
difference between the Euclidean metric g and a natural metric g_nat that
relaxes toward an isotropic tensor above a yield threshold.  The slope flow of
the paper's section IV is built in; a user declares any other scene and
natmetric derives its law, generates its kernel and integrates it::

    import natmetric as nm

    case = nm.SlopeCase(h=2, forcing=0.6, yield_=0.3, t_star=50, t_end=100)
    result = nm.run_slope(case, history_every=1.0)   # observables (section IV E)
    ds = result.to_dataset()                         # xarray: alpha, sigma, U on (time, zeta)
    table = nm.sweep(nm.preset("paper-a2-quick"))    # pandas DataFrame, one row per case

    drying = nm.DryingCase(dry_rate=0.01, strength=0.3, yield_=0.3)
    nm.crack("slope", case, drying).summary()        # then drying: where and how it cracks

    scene = nm.get_scene("slope")                    # or nm.Scene(...) of your own
    law = nm.derive(scene)                           # the derived rates, each step checked
    run = nm.run(scene, {"h": 2.0})                  # status, regime, observables

Units are those of section IV D: stress S, time tau0 = eta_p/S, length
l0 = eta_p/sqrt(rho S).  The names below load on first use, so
``import natmetric`` stays light.
"""

from __future__ import annotations

from importlib import import_module

from natmetric.errors import DeterminantError as DeterminantError
from natmetric.errors import LabelCountError as LabelCountError
from natmetric.errors import MetricShapeError as MetricShapeError
from natmetric.errors import NatmetricInputError as NatmetricInputError
from natmetric.errors import NotPositiveDefiniteError as NotPositiveDefiniteError
from natmetric.errors import NotSymmetricError as NotSymmetricError
from natmetric.errors import SingularMapError as SingularMapError
from natmetric.errors import StringInputError as StringInputError
from natmetric.version import __version__ as __version__

#: public name -> (module, attribute); attribute None: the module itself.  These are the
#: core's; each scene package adds its own (its ``PUBLIC``, found on first use).
_LAZY = {
    "Scene": ("natmetric.declaration.scene", "Scene"),
    "Param": ("natmetric.params", "Param"),
    "LeftTensor": ("natmetric.declaration.scene", "LeftTensor"),
    "NaturalMetricFamily": ("natmetric.declaration.scene", "NaturalMetricFamily"),
    "Bingham": ("natmetric.declaration.scene", "Bingham"),
    "Law": ("natmetric.declaration.scene", "Law"),
    "Schedule": ("natmetric.declaration.scene", "Schedule"),
    "FieldValue": ("natmetric.declaration.scene", "FieldValue"),
    "Condition": ("natmetric.declaration.scene", "Condition"),
    "FreeSurface": ("natmetric.declaration.scene", "FreeSurface"),
    "Symmetry": ("natmetric.declaration.scene", "Symmetry"),
    "Periodic": ("natmetric.declaration.scene", "Periodic"),
    "left_tensor": ("natmetric.declaration.scene", "left_tensor"),
    "time": ("natmetric.declaration.scene", "time"),
    "SOLVED": ("natmetric.declaration.scene", "SOLVED"),
    "derive": ("natmetric.declaration.law", "derive"),
    "run": ("natmetric.studies.run", "run"),
    "get_scene": ("natmetric.declaration.registry", "get_scene"),
    "register": ("natmetric.declaration.registry", "register"),
    "SceneEntry": ("natmetric.declaration.entry", "SceneEntry"),
    "SlopeCase": ("natmetric.studies.layer", "SlopeCase"),
    "Material": ("natmetric.studies.units", "Material"),
    "to_netcdf": ("natmetric.studies.dataset", "to_netcdf"),
    "plots": ("natmetric.studies.plots", None),
}

_ERRORS = [
    "DeterminantError",
    "LabelCountError",
    "MetricShapeError",
    "NatmetricInputError",
    "NotPositiveDefiniteError",
    "NotSymmetricError",
    "SingularMapError",
    "StringInputError",
]
_SCENES_READ = False


def _public() -> dict[str, tuple[str, str | None]]:
    """Every lazy public name: the core's and each built-in scene package's ``PUBLIC``."""
    global _SCENES_READ
    if not _SCENES_READ:
        from natmetric.declaration.registry import scene_packages

        for package in scene_packages():
            for name, ref in getattr(import_module(package), "PUBLIC", {}).items():
                module, _, attr = ref.partition(":")
                if name in _LAZY and _LAZY[name] != (module, attr or None):
                    raise ImportError(f"natmetric.{name}: {package} names it, and so does "
                                      f"{_LAZY[name][0]}: a public name is one object")
                _LAZY[name] = (module, attr or None)
        _SCENES_READ = True
    return _LAZY


def __getattr__(name: str):
    if name == "__all__":  # every public name, the scenes' too (``from natmetric import *``)
        return [*_ERRORS, "__version__", *_public()]
    lazy = _LAZY if name in _LAZY else _public()
    if name in lazy:
        module, attr = lazy[name]
        value = import_module(module) if attr is None else getattr(import_module(module), attr)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'natmetric' has no attribute {name!r}")


def __dir__() -> list[str]:
    """The public names (the lazy ones too, so that tab completion finds them)."""
    return sorted({*_ERRORS, "__version__", *_public()})
