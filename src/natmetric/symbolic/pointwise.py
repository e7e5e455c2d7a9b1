"""Numeric evaluators of the constitutive law at a material point, lambdified from the symbols.

The functions are generated from :mod:`natmetric.symbolic.constitutive` (no formula is
retyped): for dimension n_d they take the Jacobian F = dr/dxi (n x n) and the
inverse natural metric A = (g_nat^ij) (symmetric n x n) as numpy arrays and
return Eps (e5), the Cartesian elastic stress sigma (e6), K (r3) and the
relaxation rate d_t g_nat^ij of (r1)/(d7).  Used by the property tests and by
anyone who wants numbers for a single state.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp

from natmetric.symbolic.algebra import adjugate_plain, det_plain
from natmetric.symbolic.constitutive import (
    K_r3,
    elastic_stress_cartesian,
    relaxation_rate,
    strain_energy,
)
from natmetric.symbolic.geometry import check_dimension


@dataclass(frozen=True)
class PointwiseLaw:
    """numpy functions of (F, A[, nu]) for one dimension n_d."""

    n_d: int
    _eps: Callable
    _sigma: Callable
    _K: Callable
    _rate: Callable

    def _args(self, F: np.ndarray, A: np.ndarray) -> list[float]:
        F = np.asarray(F, dtype=float)
        A = np.asarray(A, dtype=float)
        n = self.n_d
        if F.shape != (n, n) or A.shape != (n, n):
            raise ValueError(f"F and A must be {n}x{n}, got {F.shape} and {A.shape}")
        return [*F.ravel(), *(A[i, j] for i in range(n) for j in range(i, n))]

    def eps(self, F: np.ndarray, A: np.ndarray) -> float:
        """Eps = g_ij g_nat^ij - n_d, (e5)."""
        return float(self._eps(*self._args(F, A)))

    def sigma(self, F: np.ndarray, A: np.ndarray) -> np.ndarray:
        """Cartesian sigma / S, (e6)."""
        return np.array(self._sigma(*self._args(F, A)), dtype=float)

    def K(self, F: np.ndarray, A: np.ndarray) -> float:
        """K = n_d / (g^nat_ij g^ij), (r3)."""
        return float(self._K(*self._args(F, A)))

    def rate(self, F: np.ndarray, A: np.ndarray, nu: float, K: float | None = None) -> np.ndarray:
        """d_t g_nat^ij = -nu g_nat^ij + nu K g^ij, (r1); K defaults to (r3)."""
        k = self.K(F, A) if K is None else K
        return np.array(self._rate(*self._args(F, A), nu, k), dtype=float)


def symbols_for(n_d: int) -> tuple[sp.Matrix, sp.Matrix]:
    """Symbol matrices F (general) and A (symmetric) in the argument order of the law."""
    F = sp.Matrix(n_d, n_d, lambda i, j: sp.Symbol(f"F{i}{j}"))
    A = sp.Matrix(n_d, n_d, lambda i, j: sp.Symbol(f"A{min(i, j)}{max(i, j)}"))
    return F, A


@cache
def law(n_d: int) -> PointwiseLaw:
    """The pointwise law for ``n_d`` (1, 2 or 3), lambdified once and cached."""
    check_dimension(n_d)
    F, A = symbols_for(n_d)
    args = [*F, *(A[i, j] for i in range(n_d) for j in range(i, n_d))]
    nu, K = sp.symbols("nu K")
    g = F.T * F
    F_inv = adjugate_plain(F) / det_plain(F)
    g_inv = F_inv * F_inv.T
    gnat = adjugate_plain(A) / det_plain(A)
    return PointwiseLaw(
        n_d,
        sp.lambdify(args, strain_energy(g, A), "numpy", cse=True),
        sp.lambdify(args, elastic_stress_cartesian(F, A, 1), "numpy", cse=True),
        sp.lambdify(args, K_r3(gnat, g_inv), "numpy", cse=True),
        sp.lambdify([*args, nu, K], relaxation_rate(A, g_inv, nu, K), "numpy", cse=True),
    )
