"""Section II D: the Navier-Stokes limit (*x), (eqs:dt.g), (NS) for generic maps in 2-D and 3-D.

g_nat^ij and K are expanded in powers of a small constant tau and (d7) is
solved order by order, with the label-independent constraint
det(g_nat^ij) det(g_ij) = 1, i.e. det(g_nat g^-1) = 1.  The O(tau) part of K
comes out as -d_t(det g)/(n_d det g), which vanishes by incompressibility
(k6a) whatever the labels; an explicit incompressible time-dependent map
shows it vanishing identically.
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from natmetric.derivations.harness import Record, Topic

from natmetric.symbolic import symbols as sy
from natmetric.symbolic.algebra import det_plain
from natmetric.symbolic.constitutive import elastic_stress_cartesian
from natmetric.symbolic.geometry import LagrangianMap, T, generic_map, label_symbols

topic = Topic("navier_stokes", "the Navier-Stokes limit, section II D")

DIMS = (2, 3)
tau = sy.tau


def incompressible_map(n: int) -> LagrangianMap:
    """An explicit time-dependent map with det(dr/dxi) = 1.

    2-D: a composition of two shears with explicit profiles; 3-D: a
    unit-triangular Jacobian with generic functions (x = xi + f(eta, zeta, t),
    y = eta + h(zeta, t), z = zeta + k(t)).
    """
    labels = label_symbols(n)
    if n == 2:
        c = [sp.Function(f"c{k}")(T) for k in range(2)]
        xi, ze = labels
        x1 = xi + c[0] * sp.sin(ze)
        return LagrangianMap([x1, ze + c[1] * x1**2], labels)
    xi, eta, ze = labels
    f = sp.Function("f")(eta, ze, T)
    h = sp.Function("h")(ze, T)
    k = sp.Function("k")(T)
    return LagrangianMap([xi + f, eta + h, ze + k], labels)


def _tau_coefficient_of_det(m0: sp.Matrix, m1: sp.Matrix) -> sp.Expr:
    """Coefficient of tau in det(m0 + tau m1): by multilinearity, the sum over columns j
    of det(m0 with column j replaced by column j of m1)."""
    n = m0.shape[0]
    total = []
    for j in range(n):
        mj = m0.copy()
        mj[:, j] = m1[:, j]
        total.append(det_plain(mj))
    return sp.Add(*total)


def _series_solution(m: LagrangianMap):
    """Solve (d7) and the det constraint to O(tau): returns (k0 roots, a1, k1, k1 solved)."""
    n, gi = m.n_d, m.inverse_metric
    a1 = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"a{min(i, j) + 1}{max(i, j) + 1}"))
    k0, k1 = sp.symbols("k0 k1")
    # order tau^0 of (d7): a0 = k0 g^ij; the constraint det(k0 g^ij) det g = k0^n = 1.
    k0_roots = [r for r in sp.solve(sp.Eq(k0**n, 1), k0) if r.is_positive]
    gnat = k0_roots[0] * gi + tau * a1
    d7 = gnat + tau * gnat.diff(m.t) - (1 + tau * k1) * gi  # (1 + tau d_t) g_nat - K g^ij
    order1 = d7.diff(tau).subs(tau, 0)
    # each component of order1 is linear in its own a_ij: solve it directly
    # (sp.solve tries to simplify the large generic entries and takes minutes).
    sol = {}
    for i in range(n):
        for j in range(i, n):
            eq, a = order1[i, j], a1[i, j]
            sol[a] = -eq.subs(a, 0) / eq.diff(a)
    a1_sol = a1.xreplace(sol)
    # O(tau) of det(g_nat^ij) det g = 1; a1 is linear in k1: a1 = k1 A + B.
    A = a1_sol.applyfunc(lambda e: e.diff(k1))
    B = a1_sol.subs(k1, 0)
    c1 = _tau_coefficient_of_det(gi, A) * m.metric_det
    c0 = _tau_coefficient_of_det(gi, B) * m.metric_det
    return k0_roots, a1_sol, k1, -c0 / c1


@cache
def _maps():
    return {n: generic_map(n) for n in DIMS}


@topic.check("(*x)", "g_nat^ij = g^ij - tau d_t g^ij + O(tau^2), K = 1 + O(tau^2)")
def check_star_x(rec: Record) -> None:
    for n in DIMS:
        m = _maps()[n]
        k0, a1, k1, k1_sol = _series_solution(m)
        rec.expect(k0, [1], f"K = 1 at O(1), n_d={n}")
        if n == 2:
            rec.show("O(tau) coefficient of K, n_d=2 (det g written out)", sp.factor(k1_sol))
        rec.expect(
            k1_sol,
            -m.metric_det.diff(m.t) / (n * m.metric_det),
            f"O(tau) of K is -d_t(det g)/(n_d det g), zero by (k6a), n_d={n}",
            method="numeric",
        )
        rec.expect(
            a1.subs(k1, 0),
            -m.inverse_metric.diff(m.t),
            f"O(tau) of g_nat^ij is -d_t g^ij, n_d={n}",
            method="numeric" if n == 3 else "auto",
        )
        mi = incompressible_map(n)
        rec.expect(mi.metric_det, 1, f"explicit incompressible map has det g = 1, n_d={n}")
        _, _, _, k1_i = _series_solution(mi)
        rec.expect(k1_i, 0, f"O(tau) of K vanishes on it, n_d={n}")


@topic.check(
    "(eqs:dt.g)", "d_t g^ij = -g^ik g^jl d_t g_kl and d_t g_ij = nabla_i v_j + nabla_j v_i"
)
def check_dt_g(rec: Record) -> None:
    for n in DIMS:
        m = _maps()[n]
        gi = m.inverse_metric
        how = "numeric" if n == 3 else "auto"
        rec.expect(gi.diff(m.t), -gi * m.metric.diff(m.t) * gi, f"d_t g^ij, n_d={n}", method=how)
        grad_v = m.covariant_derivative_covector(m.covariant(m.velocity))
        rec.expect(m.metric.diff(m.t), grad_v + grad_v.T, f"d_t g_ij, n_d={n}", method=how)


@topic.check("(NS)", "sigma of (e6) with g_nat^ij from (*x) is 2 S tau sym grad v")
def check_ns(rec: Record) -> None:
    for n in DIMS:
        m = _maps()[n]
        gnat = m.inverse_metric - tau * m.inverse_metric.diff(m.t)
        sigma = elastic_stress_cartesian(m.F, gnat)
        grad_v = sum(
            (m.dual_basis[k] * m.velocity.diff(m.labels[k]).T for k in range(n)), sp.zeros(n, n)
        )  # (nabla (x) v)_ab = d v_b / d r_a
        cov = m.covariant_derivative_covector(m.covariant(m.velocity))
        rec.expect(
            sigma,
            sy.S * tau * m.to_cartesian(cov + cov.T, "covariant"),
            f"sigma = S tau (nabla_k v_l + nabla_l v_k) grad xi^k (x) grad xi^l, n_d={n}",
            method="numeric",
        )
        rec.expect(
            sigma,
            2 * (sy.S * tau) * (grad_v + grad_v.T) / 2,
            f"(NS) with eta_* = S tau, n_d={n}",
            method="numeric",
        )


if __name__ == "__main__":
    raise SystemExit(topic.main())
