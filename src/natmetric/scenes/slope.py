"""The slope of uniform thickness (section IV): ansatz (u1), natural metric (g1), (Gravity).

The map r = (xi + X(zeta, t), zeta) (u1) with the natural metric (g1) whose
parameters alpha(zeta, t), beta(zeta, t) depend on depth and time only.  This
module states the ansatz; the reduction to (eqs:1D) is done by the symbolic
core and verified in derivations/slope_reduction.py.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import sympy as sp

from natmetric import symbols as sy
from natmetric.geometry import T, LagrangianMap, label_symbols
from natmetric.natural_metric import NaturalMetric, paper_g1


@dataclass(frozen=True)
class SlopeAnsatz:
    """Symbols and fields of the 2-D slope flow (u1), (g1), (Gravity)."""

    xi: sp.Symbol
    zeta: sp.Symbol
    t: sp.Symbol
    X: sp.Expr          # X(zeta, t), the streamwise displacement
    alpha: sp.Expr      # alpha(zeta, t) of (g1)
    beta: sp.Expr       # beta(zeta, t) of (g1)
    p: sp.Expr          # pressure p~(xi, zeta, t) of (d6), xi-dependence allowed

    @cached_property
    def geometry(self) -> LagrangianMap:
        """The Lagrangian map (u1)."""
        return LagrangianMap([self.xi + self.X, self.zeta], [self.xi, self.zeta], self.t)

    @cached_property
    def natural_metric(self) -> NaturalMetric:
        """(g1) with alpha, beta as fields."""
        return paper_g1(self.alpha, self.beta)

    @property
    def U(self) -> sp.Expr:
        """Velocity U = d_t X, (u2)."""
        return self.X.diff(self.t)

    @property
    def X_prime(self) -> sp.Expr:
        return self.X.diff(self.zeta)

    @property
    def sigma_tilde(self) -> sp.Expr:
        """sigma~ = e^-alpha X' - beta, (sigma)."""
        return sp.exp(-self.alpha) * self.X_prime - self.beta

    @property
    def gravity(self) -> sp.Matrix:
        """Body force density rho G, (Gravity)."""
        return sy.rho * sp.Matrix([sy.G * sp.sin(sy.theta), -sy.G * sp.cos(sy.theta)])


def slope_ansatz() -> SlopeAnsatz:
    """The paper's slope ansatz with fields as undefined functions of (zeta, t)."""
    xi, zeta = label_symbols(2)
    t = T
    fields = {name: sp.Function(name)(zeta, t) for name in ("X", "alpha", "beta")}
    p = sp.Function("p")(xi, zeta, t)
    return SlopeAnsatz(xi, zeta, t, fields["X"], fields["alpha"], fields["beta"], p)
