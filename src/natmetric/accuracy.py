"""Resolution from a target accuracy, from the measured convergence of the slope flow.

The error of an observable against a converged run (640 cells) was measured on
40 cases spread over the paper's box (``natmetric convergence --sample``, see
natmetric.convergence and the README).  Two regimes bound it:

* the residual alpha after the switch-off in the unsteady regime
  (sigma_Y/2 < rho G_x H < sigma_Y) is set by how sharply the grid carries the
  interfering stress waves: its error grows with dz in units of l0,
  |e| <= DZ_COEFF dz;
* in the yield flow, and in thin layers, the error goes with the number of
  cells across the layer: |e| <= CELLS_COEFF / cells^CELLS_ORDER for the
  residual alpha and STEADY_COEFF / cells^2 for the steady alpha at the wall.

:func:`cells_for` takes the smallest number of cells that meets every bound.
The envelopes are the largest measured error over the sample with a safety
factor 1.25, for rho G_x H / sigma_Y >= 0.55: as rho G_x H falls to sigma_Y/2
the residual alpha itself goes to zero and a relative error cannot be held.
"""

from __future__ import annotations

import math

from natmetric.errors import NatmetricInputError

#: Default Courant number (the envelopes below were measured at it), close to the
#: scheme's limit of 1: Lax-Wendroff's dispersion error falls as the Courant number
#: nears 1 (the residual alpha of thin layers, the costliest cases, has half the error
#: at 0.95 as at 0.8, measured), with a margin for alpha down to -0.1 (wave speed
#: e^{-alpha/2} > 1; past it the run stops with cfl-exceeded, never goes unstable).
DEFAULT_CFL = 0.95
#: The default target relative error of the observables (steady alpha at the wall,
#: residual alpha): 3 %, the paper-sweep goal for the residual; the steady alpha is
#: then within 0.1 % of (z4).
DEFAULT_ACCURACY = 0.03
#: the envelopes, from `natmetric convergence --sample` (0.941, 8.96, 1.26), rounded up
DZ_COEFF = 0.95
CELLS_COEFF, CELLS_ORDER = 9.0, 1.5
STEADY_COEFF = 1.3
MIN_CELLS_ACCURATE, MAX_CELLS_ACCURATE = 16, 4000


def check_accuracy(tol: float) -> float:
    """``tol`` if it is a usable target relative error, else a clear error."""
    if not isinstance(tol, int | float) or not math.isfinite(tol) or not 1e-4 <= tol <= 0.5:
        raise NatmetricInputError(
            f"--accuracy must be a relative error in [1e-4, 0.5] (e.g. 0.03 for 3 %), got {tol!r}"
        )
    return float(tol)


def predicted_error(h: float, cells: int) -> float:
    """The measured error bound for a layer of thickness h (in l0) on ``cells`` cells."""
    dz = h / cells
    return max(DZ_COEFF * dz, CELLS_COEFF / cells**CELLS_ORDER, STEADY_COEFF / cells**2)


def cells_for(h: float, tol: float = DEFAULT_ACCURACY) -> int:
    """The fewest cells whose predicted error (:func:`predicted_error`) is at most ``tol``."""
    tol = check_accuracy(tol)
    n = max(
        math.ceil(DZ_COEFF * h / tol),
        math.ceil((CELLS_COEFF / tol) ** (1.0 / CELLS_ORDER)),
        math.ceil(math.sqrt(STEADY_COEFF / tol)),
        MIN_CELLS_ACCURATE,
    )
    return min(n, MAX_CELLS_ACCURATE)
