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
from natmetric.geometry import LagrangianMap, T, label_symbols
from natmetric.natural_metric import NaturalMetric, paper_g1


@dataclass(frozen=True)
class SlopeAnsatz:
    """Symbols and fields of the 2-D slope flow (u1), (g1), (Gravity)."""

    xi: sp.Symbol
    zeta: sp.Symbol
    t: sp.Symbol
    X: sp.Expr  # X(zeta, t), the streamwise displacement
    alpha: sp.Expr  # alpha(zeta, t) of (g1)
    beta: sp.Expr  # beta(zeta, t) of (g1)
    p: sp.Expr  # pressure p~(xi, zeta, t) of (d6), xi-dependence allowed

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


@dataclass(frozen=True)
class SlopeSystem:
    """The slope's reduced system (eqs:1D), derived by the symbolic core.

    ``rates[f]`` is d_t f for each field f of ``fields`` = (alpha, sigma, U),
    functions of (zeta, t), written with the symbol nu for nu(Eps); ``eps`` is
    (Eps) in (alpha, sigma); ``nu_law`` is the plasticity law applied to it.
    ``pressure_gradient`` is d_zeta p~ from the depthwise equation (EqM.z): it
    fixes only the pressure and is not part of the integrated system.
    """

    ansatz: SlopeAnsatz
    fields: tuple[sp.Expr, sp.Expr, sp.Expr]
    rates: dict[sp.Expr, sp.Expr]
    eps: sp.Expr
    nu_law: sp.Expr
    pressure_gradient: sp.Expr


def derive_system(ansatz: SlopeAnsatz | None = None, plasticity=None) -> SlopeSystem:
    """Reduce the general law to (alpha, sigma~, U) for the slope: (g2), (g3) -> (eqs:1D).

    Steps, each from the general machinery: Eps from (e5); the rates of
    (alpha, beta) from (d7) with K from (r3) (:func:`reduce_relaxation`);
    sigma~ as sigma_xz/S from (e6); d_t U from the xi-projection of (d1) with
    p~ independent of xi (Appendix A); finally the change of variables
    beta = e^-alpha X' - sigma~, d_t X' = d_zeta U, which must eliminate X'.
    """
    from natmetric.constitutive import Bingham, K_r3, elastic_stress_cartesian, strain_energy
    from natmetric.constitutive import stress as stress_d6
    from natmetric.momentum import momentum_residual, project_on_basis
    from natmetric.reduction import reduce_relaxation

    A = ansatz or slope_ansatz()
    plasticity = plasticity or Bingham()
    zeta, t = A.zeta, A.t
    g, nat = A.geometry, A.natural_metric
    eps_X = strain_energy(g.metric, nat.inverse)
    a, b = sp.Dummy("alpha", real=True), sp.Dummy("beta", real=True)
    red = reduce_relaxation(nat.subs({A.alpha: a, A.beta: b}), g.inverse_metric, sy.nu, sy.K)
    K = K_r3(nat.matrix, g.inverse_metric)
    back = {a: A.alpha, b: A.beta}
    d_alpha = red.rates[a].subs(back).subs(sy.K, K)
    d_beta = red.rates[b].subs(back).subs(sy.K, K)
    sigma_X = elastic_stress_cartesian(g.F, nat.inverse)[0, 1] / sy.S
    d_sigma = sigma_X.diff(t).subs({A.alpha.diff(t): d_alpha, A.beta.diff(t): d_beta})
    P = stress_d6(g.inverse_metric, nat.inverse, A.p)
    proj = project_on_basis(g, momentum_residual(g, P, A.gravity))
    p_z = sp.Function(A.p.func.__name__)(zeta, t)  # p~ independent of xi (EqM.z), (BC.p)
    d_U = sp.solve(proj[0].subs(A.p, p_z).doit(), A.U.diff(t))[0].subs(
        sp.sin(sy.theta), sy.G_x / sy.G
    )
    dzp = sp.solve(proj[1].subs(A.p, p_z).doit(), p_z.diff(zeta))[0]

    alpha = A.alpha
    sigma = sp.Function("sigma")(zeta, t)
    U = sp.Function("U")(zeta, t)
    # Change of variables: X' -> beta + sigma, then beta = e^-alpha X' - sigma.
    to_fields = {
        A.X.diff(zeta, t): U.diff(zeta),
        A.X.diff(t, 2): U.diff(t),
        A.X.diff(t): U,
    }

    def change(expr: sp.Expr) -> sp.Expr:
        e = expr.subs(to_fields).subs(A.beta, sp.exp(-alpha) * A.X_prime - sigma).doit()
        e = sp.simplify(sp.expand(e))
        if e.has(A.X):
            raise ArithmeticError(f"X' did not cancel from {e}")
        return e

    eps = change(eps_X)
    rates = {alpha: change(d_alpha), sigma: change(d_sigma), U: change(d_U)}
    return SlopeSystem(A, (alpha, sigma, U), rates, eps, plasticity(eps), dzp.subs(to_fields))
