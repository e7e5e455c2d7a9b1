"""natmetric: Lagrangian continuum mechanics on a relaxing natural metric.

The data flow is one-directional (see shared/DESIGN.md):

    scene ansatz -> geometry -> constitutive law -> reduced system
                 -> generated kernel -> solver -> observables

This package currently holds the symbolic layer: :mod:`natmetric.geometry`
(Appendix A of the paper), :mod:`natmetric.natural_metric` ((g1) and its
L D L^T generalisation), :mod:`natmetric.constitutive` ((e5), (d6), (e6),
(r1)/(d7), (r3), (*3)), :mod:`natmetric.reduction` (parameter rates from (d7))
and :mod:`natmetric.momentum` ((d1), (BC.TensorP)).  The paper's claims are
checked by the scripts in ``derivations/`` (``natmetric verify``).
"""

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
]
