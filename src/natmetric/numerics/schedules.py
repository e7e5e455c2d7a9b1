"""Forcing schedules f(t): the factor between a scene's parameters off (0) and on (1).

A template (see :mod:`natmetric.numerics`): generated modules carry a copy of
everything below the marker.  ``SCHEDULES`` names them; an integrator is told
the index of its schedule and its parameters ``s``.
"""

from __future__ import annotations

import math

from natmetric.jit import njit

# --- copied into generated modules below this line ---

#: step: on for t < s[0] (the slope's switch-off at T*); sine: sin(s[1] t) for
#: t < s[0], 0 after (a layer shaken at angular frequency s[1]); formula: a scene's
#: own f(t) for t < s[0], with its parameters from s[2] on.
SCHEDULES = ("step", "sine", "formula")


@njit(cache=True)
def formula_schedule(t, s):
    """A scene's own f(t), generated from its declaration (NaN for a scene without one)."""
    return math.nan  # the formula schedule


@njit(cache=True)
def schedule(kind, t, s):
    """The forcing factor f(t) of SCHEDULES[kind] with parameters s."""
    if kind == 0:
        return 1.0 if t < s[0] else 0.0
    if kind == 1:
        return math.sin(s[1] * t) if t < s[0] else 0.0
    if kind == 2:
        return formula_schedule(t, s) if t < s[0] else 0.0
    return math.nan
