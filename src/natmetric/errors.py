"""Exceptions raised on bad input: each names what is wrong and what is valid."""

from __future__ import annotations


class NatmetricInputError(ValueError):
    """Base class for every bad-input error natmetric raises.

    The message names parameters as Python does (``yield_``, ``t_end``);
    ``parameters`` lists the names it mentions, so that the command line can say
    them as its flags (``--yield``, ``--t-end``) instead.
    """

    def __init__(self, message: str, parameters: tuple[str, ...] = ()) -> None:
        super().__init__(message)
        self.parameters = tuple(parameters)


class SingularMapError(NatmetricInputError):
    """The Jacobian of a Lagrangian map r(xi) vanishes identically."""


class MetricShapeError(NatmetricInputError):
    """A metric is not a square n_d x n_d matrix."""


class NotSymmetricError(NatmetricInputError):
    """A metric is not symmetric."""


class DeterminantError(NatmetricInputError):
    """A natural metric does not have unit determinant (r2)."""


class LabelCountError(NatmetricInputError):
    """The number of labels does not match n_d (or the map's components)."""


class StringInputError(NatmetricInputError):
    """A string was given where a sympy expression is expected (strings are never run)."""


class NotPositiveDefiniteError(NatmetricInputError):
    """A metric is not positive definite."""
