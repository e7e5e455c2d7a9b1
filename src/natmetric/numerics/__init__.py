"""Numerics: the integrators that generated kernels are compiled with.

Nothing here knows a scene or loads sympy.  :mod:`.richtmyer` (columns in
zeta), :mod:`.rk4` (homogeneous scenes) and :mod:`.schedules` (forcing in
time) are *templates*: code generation copies their source into each
generated module, below the kernel, so that every function there is a
module-level numba function cached on disk (a closure over a kernel could not
be).  :mod:`.problem` holds the grouped problem data they take and the status
codes they return.
"""
