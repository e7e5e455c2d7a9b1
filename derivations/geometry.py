"""Appendix A: the differential geometry of a generic Lagrangian map, in 2-D and 3-D.

The maps are generic (components are undefined functions of the labels and
t), so each identity is checked exactly where cheap rewrites close it and at
seeded random jet values in 40-digit arithmetic otherwise.
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from natmetric.derivations.harness import Record, Topic

from natmetric.symbolic.algebra import det_plain
from natmetric.symbolic.geometry import LagrangianMap, T, generic_map, label_symbols

topic = Topic("geometry", "Lagrangian kinematics and covariant derivatives, Appendix A")

DIMS = (2, 3)


@cache
def _map(n: int):
    return generic_map(n)


def _generic_field(n: int, name: str, rank: int, m) -> sp.Matrix:
    args = (*m.labels, m.t)
    if rank == 1:
        return sp.Matrix([sp.Function(f"{name}{i + 1}")(*args) for i in range(n)])
    P = sp.zeros(n, n)
    for i in range(n):
        for j in range(i, n):
            P[i, j] = P[j, i] = sp.Function(f"{name}{i + 1}{j + 1}")(*args)
    return P


@topic.check("(dual)/(complete)", "dual basis: d_i r . grad xi^j = delta, grad xi^i (x) d_i r = 1")
def check_dual(rec: Record) -> None:
    for n in DIMS:
        m = _map(n)
        gram = sp.Matrix(n, n, lambda i, j, m=m: (m.basis[i].T * m.dual_basis[j])[0])
        rec.expect(gram, sp.eye(n), f"(dual), n_d={n}")
        comp = sum((m.dual_basis[i] * m.basis[i].T for i in range(n)), sp.zeros(n, n))
        rec.expect(comp, sp.eye(n), f"(complete), n_d={n}")


@topic.check("(k7)", "g^ij d_i r (x) d_j r is the unit tensor; g^ij = inverse of g_ij")
def check_k7(rec: Record) -> None:
    for n in DIMS:
        m = _map(n)
        rec.expect(m.to_cartesian(m.inverse_metric), sp.eye(n), f"(k7), n_d={n}")
        rec.expect(m.inverse_metric * m.metric, sp.eye(n), f"g^ij g_jk = delta, n_d={n}")
        rec.expect(m.metric_det, det_plain(m.metric), f"det g = (det dr/dxi)^2, n_d={n}")


@topic.check("Christoffel", "Gamma^k_ij from grad xi^k . d_i d_j r equals the Levi-Civita form")
def check_christoffel(rec: Record) -> None:
    xi, ze = label_symbols(2)
    X = sp.Function("X")(ze, T)
    slope = LagrangianMap([xi + X, ze], [xi, ze])
    rec.show("Gamma^xi_ij of the slope map (u1)", slope.christoffel[0])
    rec.show("Gamma^zeta_ij of the slope map (u1)", slope.christoffel[1])
    rec.expect(slope.christoffel, slope.christoffel_from_metric, "slope map (u1)")
    for n in DIMS:
        m = _map(n)
        rec.expect(m.christoffel, m.christoffel_from_metric, f"n_d={n}")


@topic.check("(covariant-derivative)", "d_j(f^i d_i r) = (nabla_j f^i) d_i r")
def check_covariant_derivative(rec: Record) -> None:
    for n in DIMS:
        m = _map(n)
        f = _generic_field(n, "f", 1, m)
        cart = m.vector_from_contravariant(f)
        lhs = sp.Matrix.hstack(*[cart.diff(x) for x in m.labels])
        rhs = m.F * m.covariant_derivative_vector(f)
        rec.expect(lhs, rhs, f"n_d={n}", method="numeric" if n == 3 else "auto")


@topic.check("div P", "nabla_j P^ij (Christoffel route) equals the Cartesian (grad xi^k) . d_k P")
def check_divergence(rec: Record) -> None:
    for n in DIMS:
        m = _map(n)
        P = _generic_field(n, "P", 2, m)
        rec.expect(m.F * m.divergence(P), m.divergence_cartesian(P), f"n_d={n}", method="numeric")


@topic.check("(acceleration)", "d_t v^i + v^j nabla_j v^i are the components of d_t^2 r")
def check_acceleration(rec: Record) -> None:
    for n in DIMS:
        m = _map(n)
        rec.expect(
            m.vector_from_contravariant(m.acceleration),
            m.r.diff(m.t, 2),
            f"n_d={n}",
            method="numeric" if n == 3 else "auto",
        )


if __name__ == "__main__":
    raise SystemExit(topic.main())
