"""natmetric: Lagrangian continuum mechanics on a relaxing natural metric.

The model is Ooshida's elastoplastic paste (arXiv:0804.0966): stress from the
difference between the Euclidean metric g and a natural metric g_nat that
relaxes toward an isotropic tensor above a yield threshold.  A user declares
a scene and natmetric derives its law, generates its kernel and integrates it:

    import natmetric as nm
    scene = nm.Scene(...)            # labels, map r(xi, t), state, law, params, ...
    law = nm.derive(scene)           # the derived rates, each step checked
    result = nm.run(scene, {...})    # status, regime, observables

The names below load on first use, so ``import natmetric`` stays light (the
slope's command line loads no sympy).
"""

from __future__ import annotations

from importlib import import_module

from natmetric.errors import (
    DeterminantError,
    LabelCountError,
    MetricShapeError,
    NatmetricInputError,
    NotPositiveDefiniteError,
    NotSymmetricError,
    SingularMapError,
    StringInputError,
)

__version__ = "0.1.0"

#: public name -> (module, attribute)
_LAZY = {
    "Scene": ("natmetric.scenes.base", "Scene"),
    "Param": ("natmetric.scenes.base", "Param"),
    "LeftTensor": ("natmetric.scenes.base", "LeftTensor"),
    "NaturalMetricFamily": ("natmetric.scenes.base", "NaturalMetricFamily"),
    "Bingham": ("natmetric.scenes.base", "Bingham"),
    "Law": ("natmetric.scenes.base", "Law"),
    "Schedule": ("natmetric.scenes.base", "Schedule"),
    "FieldValue": ("natmetric.scenes.base", "FieldValue"),
    "Condition": ("natmetric.scenes.base", "Condition"),
    "FreeSurface": ("natmetric.scenes.base", "FreeSurface"),
    "left_tensor": ("natmetric.scenes.base", "left_tensor"),
    "time": ("natmetric.scenes.base", "time"),
    "SOLVED": ("natmetric.scenes.base", "SOLVED"),
    "derive": ("natmetric.scenes.law", "derive"),
    "run": ("natmetric.studies.run", "run"),
    "get_scene": ("natmetric.scenes.registry", "get_scene"),
    "register": ("natmetric.scenes.registry", "register"),
    "SceneEntry": ("natmetric.scenes.entry", "SceneEntry"),
}

__all__ = [
    "DeterminantError",
    "LabelCountError",
    "MetricShapeError",
    "NatmetricInputError",
    "NotPositiveDefiniteError",
    "NotSymmetricError",
    "SingularMapError",
    "StringInputError",
    "__version__",
    *_LAZY,
]


def __getattr__(name: str):
    if name in _LAZY:
        module, attr = _LAZY[name]
        value = getattr(import_module(module), attr)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'natmetric' has no attribute {name!r}")
