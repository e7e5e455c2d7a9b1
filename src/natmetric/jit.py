"""numba's njit with natmetric's settings, and a pure-Python fallback switch.

``error_model="numpy"`` makes 0/0 give NaN instead of raising (numba's default
raises ZeroDivisionError, e.g. at the all-zero initial state); the solver
detects non-finite values itself.  A function compiled with ``cache=True`` keeps
numba's on-disk cache, but a cache file that cannot be read (truncated, garbage,
from another numba) is not an error: the function is compiled again and the file
rewritten (:class:`TolerantCache`).  ``prange`` is numba's parallel range (the
plain ``range`` without numba).  Setting NATMETRIC_NO_JIT=1 runs everything
as plain Python (for debugging and coverage).
"""

from __future__ import annotations

import contextlib
import os

if os.environ.get("NATMETRIC_NO_JIT"):

    def njit(func=None, **_):
        return func if func is not None else (lambda f: f)

    prange = range
else:
    import numba
    from numba import prange  # noqa: F401 (the parallel loops of generated 2-D kernels)
    from numba.core.caching import FunctionCache

    class TolerantCache(FunctionCache):
        """numba's cache of one function, for which an unreadable cache file means
        "not cached": it is compiled again and the file replaced, never an error."""

        def load_overload(self, sig, target_context):
            try:
                return super().load_overload(sig, target_context)
            except Exception:  # an UnpicklingError, EOFError, ... from a damaged file
                self._forget()
                return None

        def save_overload(self, sig, data):
            try:
                super().save_overload(sig, data)
            except Exception:  # the index could not be read back: start it anew
                self._forget()
                with contextlib.suppress(Exception):  # an unwritable cache: run uncached
                    super().save_overload(sig, data)

        def _forget(self) -> None:
            """Remove this function's cache index (its data files go with it)."""
            with contextlib.suppress(OSError):
                os.unlink(self._cache_file._index_path)

    def njit(func=None, **options):
        options.setdefault("error_model", "numpy")
        options.setdefault("cache", False)

        def compiled(f):
            dispatcher = numba.njit(**options)(f)
            if options["cache"]:
                dispatcher._cache = TolerantCache(dispatcher.py_func)
            return dispatcher

        return compiled if func is None else compiled(func)
