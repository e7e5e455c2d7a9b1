"""numba's njit with natmetric's settings, and a pure-Python fallback switch.

``error_model="numpy"`` makes 0/0 give NaN instead of raising (numba's default
raises ZeroDivisionError, e.g. at the all-zero initial state); the solver
detects non-finite values itself.  Setting NATMETRIC_NO_JIT=1 runs everything
as plain Python (for debugging and coverage).
"""

from __future__ import annotations

import os

if os.environ.get("NATMETRIC_NO_JIT"):

    def njit(func=None, **_):
        return func if func is not None else (lambda f: f)
else:
    import numba

    def njit(func=None, **options):
        options.setdefault("error_model", "numpy")
        options.setdefault("cache", False)
        if func is None:
            return lambda f: numba.njit(**options)(f)
        return numba.njit(**options)(func)
