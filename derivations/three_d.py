"""Three dimensions: K and the reduced relaxation law for the general L D L^T metric.

The paper notes that "the three-dimensional case is not so simple": in 2-D,
K = 2/(2 + Eps) because tr(M^-1) = tr(M) for a 2x2 matrix of unit
determinant (M = g g_nat^-1, the mixed tensor g_ik g_nat^kj).  In 3-D the
Cayley-Hamilton theorem gives tr(M^-1) = ((tr M)^2 - tr(M^2))/2, so

    K = 3 / (g^nat_ij g^ij) = 6 / ((3 + Eps)^2 - tr(M^2)),

which depends on a second invariant, not on Eps alone.  The five parameter
rates of the L D L^T form (a1, a2, l21, l31, l32) are given in closed form
(natmetric.symbolic.reduction.ldlt_rates) and checked against the generic solve of
(d7), for a generic 3-D map and for the 3-D slope r = (xi + X, eta, zeta).
"""

from __future__ import annotations

import sympy as sp
from natmetric.derivations.harness import Record, Topic

from natmetric.symbolic import symbols as sy
from natmetric.symbolic.algebra import adjugate_plain, det_plain
from natmetric.symbolic.constitutive import K_r3, contract, strain_energy
from natmetric.symbolic.geometry import LagrangianMap, T, generic_map, label_symbols
from natmetric.symbolic.natural_metric import ldlt
from natmetric.symbolic.reduction import ldlt_consistency, ldlt_rates, reduce_relaxation

topic = Topic("three_d", "K and the reduced relaxation law in 3-D (L D L^T)")


@topic.check("K (2-D)", "in 2-D, g^nat_ij g^ij = g_ij g_nat^ij = 2 + Eps when both dets are 1")
def check_k_2d(rec: Record) -> None:
    m = generic_map(2)
    nat = ldlt(2)
    rec.expect(
        contract(nat.matrix, m.inverse_metric) * m.metric_det,
        contract(m.metric, nat.inverse),
        "tr(g_nat g^-1) det g = tr(g g_nat^-1) (det g_nat = 1)",
        method="numeric",
    )
    rec.note("with det g = 1 this gives K = 2/(2 + Eps), (g2)-(g3)")


@topic.check("K (3-D)", "K = 3/(g^nat_ij g^ij) = 6/((3+Eps)^2 - tr(M^2)), M = g g_nat^-1")
def check_k_3d(rec: Record) -> None:
    m = generic_map(3)
    nat = ldlt(3)
    g = m.metric / sp.cbrt(m.metric_det)  # unit-determinant representative (labels of det 1)
    gi = adjugate_plain(g)  # det g = 1
    M = g * nat.inverse
    eps = strain_energy(g, nat.inverse)
    K = K_r3(nat.matrix, gi)
    rec.expect(K, 6 / ((3 + eps) ** 2 - (M * M).trace()), "Cayley-Hamilton form", method="numeric")
    # K is not a function of Eps alone: two states with the same Eps, different K.
    lam = sp.Symbol("lam", positive=True)
    a = sp.Rational(1, 2)
    diag1 = [sp.exp(a), sp.exp(a), sp.exp(-2 * a)]  # stretch eigenvalues, product 1
    eps1 = sum(diag1) - 3
    diag2 = [lam, lam**-1, sp.Integer(1)]
    lam2 = sp.nsolve(sum(diag2) - 3 - eps1, lam, 2.0)
    diag2 = [float(d.subs(lam, lam2)) for d in diag2]
    K1 = 3 / sum(1 / d for d in diag1)
    K2 = 3 / sum(1 / d for d in diag2)
    rec.note(f"same Eps = {float(eps1):.6f}: K = {float(K1):.6f} vs {float(K2):.6f}")
    rec.expect_true(abs(float(K1) - float(K2)) > 1e-3, "K depends on more than Eps in 3-D")
    rec.expect_true(
        abs(float(K1) - 2 / (2 + float(eps1))) > 1e-3
        and abs(float(K1) - 3 / (3 + float(eps1))) > 1e-3,
        "neither 2/(2+Eps) nor 3/(3+Eps) is K in 3-D",
    )


def _closed_vs_generic(rec: Record, gi: sp.Matrix, what: str, method: str = "auto"):
    """Compare ldlt_rates with the generic solve of (d7) at K = (r3); return both."""
    nat = ldlt(3)
    red = reduce_relaxation(nat, gi)
    K = K_r3(nat.matrix, gi)
    closed = ldlt_rates(nat, gi)
    rec.expect(
        [red.rates[p].subs(sy.K, K) for p in nat.params],
        [closed[p].subs(sy.K, K) for p in nat.params],
        what,
        method=method,
    )
    return nat, red, closed, K


@topic.check("(d7) L D L^T", "closed-form rates of (a1, a2, l21, l31, l32) equal the generic solve")
def check_ldlt_rates(rec: Record) -> None:
    gi = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"G{min(i, j) + 1}{max(i, j) + 1}"))  # g^ij
    nat, red, _, K = _closed_vs_generic(rec, gi, "rates, generic g^ij", method="numeric")
    rec.expect(
        red.K_consistent,
        K,
        "the left-out component is consistent exactly at (r3)",
        method="numeric",
    )
    sol = sp.solve(ldlt_consistency(nat, gi), sy.K)
    rec.expect(sol[0], K, "det D = 1 (sum of log-rates = 0) is (r3) itself", method="numeric")
    g = adjugate_plain(gi) / det_plain(gi)
    rec.expect_differs(
        ldlt_consistency(nat, gi).subs(sy.K, 3 / (3 + strain_energy(g, nat.inverse))),
        0,
        "a wrong K, 3/(3 + Eps), violates det g_nat = 1",
        method="numeric",
    )
    rec.show("d a_k/dt", "-nu (1 - K D_kk Q_kk),  D = diag(e^-a1, e^-a2, e^(a1+a2))")
    rec.show("dL/dt", "L N,  N_ij = -nu K D_ii Q_ij (i > j),  Q = L^T g^-1 L")
    rec.note("g^ij is a generic symmetric matrix of symbols: the reduction is algebraic in it")


@topic.check("3-D slope", "r = (xi + X(zeta,t), eta, zeta) with the 5-parameter L D L^T metric")
def check_slope_3d(rec: Record) -> None:
    xi, eta, ze = label_symbols(3)
    X = sp.Function("X")(ze, T)
    m = LagrangianMap([xi + X, eta, ze], (xi, eta, ze))
    rec.expect(det_plain(m.metric), 1, "det g = 1 (k6b)")
    nat, _, rates, K = _closed_vs_generic(rec, m.inverse_metric, "closed form = generic solve")
    for p in nat.params:
        rec.show(f"d {p}/dt", sp.simplify(rates[p]))
    rec.show("K", sp.simplify(K))
    # with y inert (l21 = l32 = 0, a2 = 0 ... the eta direction untouched) the 2-D law returns
    _a1, a2, l21, _l31, l32 = nat.params
    inert = {l21: 0, l32: 0}
    rec.expect(sp.simplify(rates[l21].subs(inert)), 0, "l21 stays 0 when it starts at 0")
    rec.expect(sp.simplify(rates[l32].subs(inert)), 0, "l32 stays 0 when it starts at 0")
    da2 = sp.simplify(rates[a2].subs(inert).subs(a2, 0).subs(sy.K, K.subs(inert).subs(a2, 0)))
    rec.show("d a2/dt with y inert (l21 = l32 = a2 = 0)", da2)
    rec.note(
        "d a2/dt = -nu (1 - K) with K = 3/(3 + Eps) != 1: even with y inert the "
        "cross-stream natural length relaxes, so the 3-D slope is not the 2-D one"
    )


@topic.check(
    "3-D slope (b)",
    "d_t b = L b + b L^T + nu (K 1 - b) for b = F g_nat^-1 F^T; steady K^3 + K s^2 = 1",
)
def check_slope_3d_left_tensor(rec: Record) -> None:
    from natmetric.scenes.slope3d.model import B_COMPONENTS, derive_system, steady_polynomial

    system = derive_system()
    Bm = sp.zeros(3, 3)
    for name, i, j in B_COMPONENTS:
        Bm[i, j] = Bm[j, i] = system.b_of[name]
    L = sp.zeros(3, 3)
    L[0, 2] = system.Up  # grad v for v = (U(zeta), 0, 0)
    form = L * Bm + Bm * L.T + sy.nu * (system.K * sp.eye(3) - Bm)
    rec.expect(
        [system.rates_derived[name] for name, _, _ in B_COMPONENTS],
        [form[i, j] for _, i, j in B_COMPONENTS],
        "chain rule through the L D L^T rates = L b + b L^T + nu (K 1 - b) (X' drops out)",
    )
    rec.expect(1 / system.K, adjugate_plain(Bm).trace() / 3, "K = 3 / tr(b^-1) (det b = 1)")
    rec.expect(system.momentum, system.momentum_target, "(d1): rho d_t U = S d_zeta b_xz + rho G_x")
    Bs = sp.zeros(3, 3)
    for name, i, j in B_COMPONENTS:
        Bs[i, j] = Bs[j, i] = sp.Symbol(f"b_{name[1:]}")
    Ls = L.subs(system.Up, sp.Symbol("d_zeta U"))
    shown = Ls * Bs + Bs * Ls.T + sy.nu * (sy.K * sp.eye(3) - Bs)
    for name, i, j in B_COMPONENTS:
        rec.show(f"d_t b_{name[1:]}", shown[i, j])
    P, K, s = steady_polynomial()
    rec.show("steady yield flow (b_zz = b_yy = K, s = sigma_xz/S)", sp.Eq(P, 0))
    rec.expect(P, K**3 + K * s**2 - 1, "the 3-D counterpart of (z4): alpha3 = -log K")
    rec.note("b_yy and b_zz share the rate nu (K - b): sigma_yy = sigma_zz, N2 = 0")


if __name__ == "__main__":
    raise SystemExit(topic.main())
