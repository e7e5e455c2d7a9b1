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
#: t < s[0], 0 after (a layer shaken at angular frequency s[1]).
SCHEDULES = ("step", "sine")


@njit(cache=True)
def schedule(kind, t, s):
    """The forcing factor f(t) of SCHEDULES[kind] with parameters s."""
    if kind == 0:
        return 1.0 if t < s[0] else 0.0
    if kind == 1:
        return math.sin(s[1] * t) if t < s[0] else 0.0
    return math.nan
