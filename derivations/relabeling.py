"""Relabeling symmetry (section II): the law does not depend on the choice of labels.

A relabeling xi = phi(xibar), independent of t, with Jacobian J = d xi / d xibar,
acts on label components as gbar_ij = J^T g J, gbar_nat^ij = J^-1 g_nat^ij J^-T.
Checked here, for explicit nonlinear maps and relabelings (volume-preserving or
not) in 2-D and 3-D, at seeded random points:

* Eps (e5) and K (r3) are scalars; the Cartesian P (d6), sigma (e6) and div P
  are unchanged; (d7) is covariant (both sides transform alike).
* det g and det g_nat change by (det J)^2: (k6b) and (r2) hold only for
  volume-preserving labels, while det(g_nat g^-1) is label-independent.
* A broken law, delta^ij in place of g^ij in (d6), is rejected.
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from natmetric.derivations.harness import Record, Topic

from natmetric.symbolic import symbols as sy
from natmetric.symbolic.algebra import adjugate_plain, det_plain
from natmetric.symbolic.constitutive import (
    K_r3,
    elastic_stress_cartesian,
    relaxation_rate,
    strain_energy,
    stress,
)
from natmetric.symbolic.geometry import LagrangianMap, T, label_symbols

topic = Topic("relabeling", "relabeling invariance and label-independent constraints")

R = sp.Rational


def _state(n: int):
    """An explicit configuration: map r(xi, t), inverse natural metric, pressure."""
    x = label_symbols(n)
    if n == 2:
        xi, ze = x
        r = [xi + T * sp.sin(ze) + R(3, 10) * xi * ze, ze + R(1, 5) * T * xi**2]
        A = sp.Matrix([[2 + sp.sin(xi), R(3, 10) * ze], [R(3, 10) * ze, 1 + xi**2]])
        p = xi * ze
    else:
        xi, eta, ze = x
        r = [
            xi + T * sp.sin(ze) + R(1, 5) * eta**2,
            eta + R(3, 10) * xi * ze,
            ze + R(1, 5) * T * xi * eta,
        ]
        A = sp.Matrix(
            [
                [2 + sp.sin(xi), R(1, 5) * ze, R(1, 10) * eta],
                [R(1, 5) * ze, 1 + xi**2, R(1, 10)],
                [R(1, 10) * eta, R(1, 10), 3 + sp.cos(eta * ze)],
            ]
        )
        p = xi * ze + eta
    return x, r, A, p


def _relabelings(n: int, xb: tuple[sp.Symbol, ...]) -> dict[str, list[sp.Expr]]:
    """xi = phi(xibar): one volume-preserving, one not."""
    if n == 2:
        a, b = xb
        return {
            "volume-preserving": [a + R(1, 2) * b**2, b],
            "general": [a + R(2, 5) * sp.sin(b) + R(1, 5) * a**2, b + R(3, 10) * a**2],
        }
    a, b, c = xb
    return {
        "volume-preserving": [a + R(1, 2) * b * c, b + R(1, 3) * c**2, c],
        "general": [
            a + R(1, 5) * a**2 + R(1, 5) * sp.sin(c),
            b * (1 + R(1, 4) * a),
            c + R(3, 10) * b**2,
        ],
    }


@cache
def _pair(n: int, kind: str):
    """Quantities in the original labels (composed with phi) and in the new labels.

    Returns (old, new, J, J^-1); ``old[q]()`` and ``new[q]()`` build quantity q
    on demand (div P of a composed 3-D map is millions of operations).
    """
    x, r, A, p = _state(n)
    xb = tuple(sp.Symbol(f"{s}bar", real=True) for s in x)
    phi = _relabelings(n, xb)[kind]
    on = dict(zip(x, phi, strict=True))
    m = LagrangianMap(r, x)
    mb = LagrangianMap([ri.subs(on) for ri in r], xb)
    J = sp.Matrix(phi).jacobian(xb)
    Ji = adjugate_plain(J) / det_plain(J)
    Ab = Ji * A.subs(on) * Ji.T
    pb = p.subs(on)
    old = {k: (lambda f=f: f().subs(on)) for k, f in _quantities(m, A, p).items()}
    new = _quantities(mb, Ab, pb)
    return old, new, J, Ji


def _quantities(m: LagrangianMap, A: sp.Matrix, p: sp.Expr) -> dict[str, object]:
    n = m.n_d

    def gnat() -> sp.Matrix:
        return adjugate_plain(A) / det_plain(A)

    def P() -> sp.Matrix:
        return stress(m.inverse_metric, A, p)

    def bad() -> sp.Matrix:  # delta^ij in place of g^ij in (d6)
        return m.to_cartesian(p * sp.eye(n) + sy.S * (sp.eye(n) - A))

    return {
        "Eps": lambda: strain_energy(m.metric, A),
        "K": lambda: K_r3(gnat(), m.inverse_metric),
        "sigma": lambda: elastic_stress_cartesian(m.F, A),
        "P": lambda: m.to_cartesian(P()),
        "divP": lambda: m.divergence_cartesian(P()),
        "d7": lambda: relaxation_rate(A, m.inverse_metric),
        "det g": lambda: m.metric_det,
        "det g_nat": lambda: det_plain(gnat()),
        "det(g_nat g^-1)": lambda: det_plain(gnat() * m.inverse_metric),
        "P bad": bad,
    }


KINDS = ("volume-preserving", "general")


@topic.check("Eps scalar", "Eps (e5) and K (r3) are unchanged by relabeling")
def check_scalars(rec: Record) -> None:
    for n in (2, 3):
        for kind in KINDS:
            old, new, _, _ = _pair(n, kind)
            for q in ("Eps", "K"):
                rec.expect(new[q](), old[q](), f"{q}, n_d={n}, {kind}", method="numeric")


@topic.check("sigma, P invariant", "Cartesian sigma (e6), P (d6) and div P are unchanged")
def check_tensors(rec: Record) -> None:
    for n in (2, 3):
        for kind in KINDS:
            old, new, _, _ = _pair(n, kind)
            for q in ("sigma", "P", "divP") if n == 2 else ("sigma", "P"):
                rec.expect(new[q](), old[q](), f"{q}, n_d={n}, {kind}", method="numeric")
    rec.note("div P is compared in 2-D only: on a composed 3-D map it has ~10^6 operations")


@topic.check("(d7) covariant", "both sides of (d7) transform as g_nat^ij: J^-1 (.) J^-T")
def check_d7(rec: Record) -> None:
    for n in (2, 3):
        for kind in KINDS:
            old, new, _, Ji = _pair(n, kind)
            rec.expect(new["d7"](), Ji * old["d7"]() * Ji.T, f"n_d={n}, {kind}", method="numeric")


@topic.check("det forms", "det g, det g_nat scale by (det J)^2; det(g_nat g^-1) is invariant")
def check_dets(rec: Record) -> None:
    for n in (2, 3):
        for kind in KINDS:
            old, new, J, _ = _pair(n, kind)
            dJ2 = det_plain(J) ** 2
            rec.expect(
                new["det g"](), dJ2 * old["det g"](), f"det g, n_d={n}, {kind}", method="numeric"
            )
            rec.expect(
                new["det g_nat"](),
                dJ2 * old["det g_nat"](),
                f"det g_nat, n_d={n}, {kind}",
                method="numeric",
            )
            rec.expect(
                new["det(g_nat g^-1)"](),
                old["det(g_nat g^-1)"](),
                f"det(g_nat g^-1), n_d={n}, {kind}",
                method="numeric",
            )
            if kind == "general":
                rec.expect_differs(
                    new["det g"](),
                    old["det g"](),
                    f"det g itself depends on the labels, n_d={n}",
                    method="numeric",
                )


@topic.check("broken law", "delta^ij in place of g^ij in (d6) breaks relabeling invariance")
def check_broken(rec: Record) -> None:
    for n in (2, 3):
        old, new, _, _ = _pair(n, "general")
        rec.expect_differs(
            new["P bad"](), old["P bad"](), f"Cartesian P with delta^ij, n_d={n}", method="numeric"
        )


if __name__ == "__main__":
    raise SystemExit(topic.main())
