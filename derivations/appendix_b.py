"""Appendix B: the constrained variation of the elastic energy yields the stress (d6).

For a generic static map r(xi) (2-D and 3-D) with a generic inverse natural
metric g_nat^ij(xi) and a multiplier field p'(xi), the Euler-Lagrange
expression of

    integral [ E - p' (sqrt(det g) - 1) ] sqrt(det g) d^n xi,  E = S Eps / 2 (e5),

is compared with sqrt(det g) (grad xi^k) . d_k (P_B^ij d_i r (x) d_j r), where
P_B^ij = -S (g_nat^ij + Eps g^ij / 2) + p' (2 sqrt(det g) - 1) g^ij.  The map
is taken orientation-preserving, so sqrt(det g) = det(dr/dxi).
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from natmetric.derivations.harness import Record, Topic

from natmetric.symbolic import symbols as sy
from natmetric.symbolic.algebra import adjugate_plain, det_plain
from natmetric.symbolic.constitutive import contract, elastic_energy, strain_energy, stress
from natmetric.symbolic.geometry import generic_map

topic = Topic("appendix_b", "variation of the elastic energy, Appendix B")

DIMS = (2, 3)


@cache
def _setup(n: int):
    m = generic_map(n, time=False)
    A = sp.zeros(n, n)
    for i in range(n):
        for j in range(i, n):
            A[i, j] = A[j, i] = sp.Function(f"N{i + 1}{j + 1}")(*m.labels)
    pp = sp.Function("q")(*m.labels)  # the multiplier p'
    J = m.jacobian_det  # sqrt(det g) for an orientation-preserving map
    eps = strain_energy(m.metric, A)
    density = (elastic_energy(eps) - pp * (J - 1)) * J
    P_B = -sy.S * (A + eps * m.inverse_metric / 2) + pp * (2 * J - 1) * m.inverse_metric
    return m, A, pp, J, eps, density, P_B


def euler_lagrange(density: sp.Expr, m) -> sp.Matrix:
    """-sum_k D_k (dL / d(d_k r_a)) for a density depending on r only through d_k r."""
    out = []
    for a in range(m.n_d):
        total = sp.S.Zero
        for k, x in enumerate(m.labels):
            total -= sp.diff(density, m.F[a, k]).diff(x)
        out.append(total)
    return sp.Matrix(out)


@topic.check(
    "delta det g",
    "delta(det g) = det g g^ij delta g_ij; d_j sqrt(det g) = sqrt(det g) grad xi^k . d_j d_k r",
)
def check_identities(rec: Record) -> None:
    for n in DIMS:
        g = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"g{min(i, j) + 1}{max(i, j) + 1}"))
        gi_adj = adjugate_plain(g)
        # delta det g as a directional derivative along a generic symmetric delta g
        e = sp.Symbol("e")
        dg = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"h{min(i, j) + 1}{max(i, j) + 1}"))
        lhs = det_plain(g + e * dg).diff(e).subs(e, 0)
        rec.expect(lhs, contract(gi_adj, dg), f"delta(det g) = det g g^ij delta g_ij, n_d={n}")
        m = generic_map(n, time=False)
        J = m.jacobian_det
        for j, x in enumerate(m.labels):
            rhs = J * sp.Add(*[(m.dual_basis[k].T * m.r.diff(x, m.labels[k]))[0] for k in range(n)])
            rec.expect(
                J.diff(x),
                rhs,
                f"d_{x} sqrt(det g), n_d={n}",
                method="numeric" if n == 3 else "auto",
            )
            if j == 0 and n == 2:
                rec.show("d_xi sqrt(det g)", J.diff(x))


def piola_divergence(m, P: sp.Matrix) -> sp.Matrix:
    """sum_j d_j (sqrt(det g) P^ij d_i r): the fourth line of Appendix B."""
    T = m.jacobian_det * m.F * P  # column j is sqrt(det g) P^ij d_i r
    return sp.Matrix(
        [sp.Add(*[T[a, j].diff(x) for j, x in enumerate(m.labels)]) for a in range(m.n_d)]
    )


@topic.check("Piola", "sum_j d_j(sqrt(det g) P^ij d_i r) = sqrt(det g) (grad xi^k) . d_k P")
def check_piola(rec: Record) -> None:
    for n in DIMS:
        m = generic_map(n, time=False)
        P = sp.zeros(n, n)
        for i in range(n):
            for j in range(i, n):
                P[i, j] = P[j, i] = sp.Function(f"P{i + 1}{j + 1}")(*m.labels)
        rec.expect(
            piola_divergence(m, P),
            m.jacobian_det * m.divergence_cartesian(P),
            f"n_d={n}",
            method="numeric",
        )


@topic.check("(App.B)", "Euler-Lagrange of the constrained energy is sqrt(det g) div P_B")
def check_variation(rec: Record) -> None:
    for n in DIMS:
        m, A, pp, J, _eps, density, P_B = _setup(n)
        el = euler_lagrange(density, m)
        if n == 2:  # the full Appendix A route: (grad xi^k) . d_k of the Cartesian P_B
            rec.expect(el, J * m.divergence_cartesian(P_B), f"n_d={n}", method="numeric")
            wrong = -sy.S * A + pp * (2 * J - 1) * m.inverse_metric
            rec.expect_differs(
                el,
                J * m.divergence_cartesian(wrong),
                "P_B without its -S Eps g^ij / 2 term is rejected",
                method="numeric",
            )
        else:  # the Piola form (checked above) is much cheaper on a generic 3-D map
            rec.expect(el, piola_divergence(m, P_B), f"n_d={n}", method="numeric")
    rec.note("generic map, generic g_nat^ij(xi) and multiplier p'(xi); jets of order <= 2")


@topic.check(
    "(d6) from App.B", "at det g = 1, P_B is (d6) with p' = p~ + E + S (the paper prints - S)"
)
def check_d6(rec: Record) -> None:
    n = 2
    gi = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"G{min(i, j) + 1}{max(i, j) + 1}"))
    A = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"N{min(i, j) + 1}{max(i, j) + 1}"))
    p, q, eps, root_g = sp.symbols("p q Eps s")  # q = p', s = sqrt(det g)
    P_B = -sy.S * (A + eps * gi / 2) + q * (2 * root_g - 1) * gi
    diff = P_B.subs(root_g, 1) - stress(gi, A, p)
    sol = sp.solve(diff[0, 0], q)
    E = elastic_energy(eps)
    rec.show("p'", sol)
    rec.expect(sol, [p + E + sy.S], "p' = p~ + E + S")
    rec.expect(diff.subs(q, sol[0]), sp.zeros(n, n), "then P_B = P of (d6) entirely")
    printed = p + E - sy.S
    rec.expect(
        diff.subs(q, printed),
        -2 * sy.S * gi,
        "with the printed p' = p~ + E - S a term -2 S g^ij is left over",
    )
    rec.note(
        "erratum: Appendix B's last line should read p' = p~ + E + S; since p' is an "
        "undetermined multiplier this renames it and leaves the stress (d6) unchanged"
    )


if __name__ == "__main__":
    raise SystemExit(topic.main())
