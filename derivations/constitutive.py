"""Section II C: the constitutive law (e4)-(e6), (d6), (r1)/(d7), (r3) and (*3)."""

from __future__ import annotations

import sympy as sp
from natmetric.derivations.harness import Record, Topic

from natmetric.symbolic import symbols as sy
from natmetric.symbolic.algebra import adjugate_plain, det_plain
from natmetric.symbolic.constitutive import (
    Bingham,
    K_r3,
    contract,
    derive_K,
    elastic_stress_cartesian,
    relaxation_rate,
    strain_energy,
    stress,
)
from natmetric.symbolic.geometry import generic_map

topic = Topic("constitutive", "the natural-metric law, section II C")


@topic.check("(r3)", "K derived from d/dt det g_nat = 0 along (r1) is n_d/(g^nat_ij g^ij)")
def check_r3(rec: Record) -> None:
    for n in (1, 2, 3):
        d = derive_K(n)
        A = d.gnat_inv
        A_inv = adjugate_plain(A) / det_plain(A)
        if n == 2:
            rec.show("K (n_d=2, A = g_nat^ij, B = g^ij)", d.K)
        rec.expect(d.K, K_r3(A_inv, d.g_inv), f"(r3), n_d={n}")
    d = derive_K(3)
    for wrong, name in (
        (sp.Integer(1), "K = 1"),
        (
            3 / contract(adjugate_plain(d.g_inv) / det_plain(d.g_inv), d.gnat_inv),
            "K = n_d/(g_ij g_nat^ij), the other contraction",
        ),
    ):
        ddet = d.ddet.subs(sy.nu_star, sy.nu * wrong)
        rec.expect_differs(
            ddet, 0, f"{name} lets det g_nat drift in 3-D (d/dt det != 0)", method="numeric"
        )
    rec.note(
        "the derivation never uses det g_nat = 1: K keeps det g_nat at whatever value it has,"
        " so (r3) also keeps the label-independent det(g_nat g^-1) when det g is fixed (k6a)"
    )


@topic.check("(d7)", "(r1) is (1 + tau d_t) g_nat^ij = K g^ij with tau = 1/nu, K = nu_*/nu")
def check_d7(rec: Record) -> None:
    n = 2
    t = sp.Symbol("t", real=True)
    A = sp.Matrix(n, n, lambda i, j: sp.Function(f"A{min(i, j) + 1}{max(i, j) + 1}")(t))
    B = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"B{min(i, j) + 1}{max(i, j) + 1}"))
    r1 = relaxation_rate(A, B, sy.nu, sy.nu_star / sy.nu)
    tau = 1 / sy.nu
    d7 = (B * sy.nu_star / sy.nu - A) / tau  # d_t A solved from (d7)
    rec.expect(r1, d7, "(r1) <=> (d7)")


@topic.check("(e4)", "Hookean limit: E = S (e1^2 + e2^2 + e3^2) when l1 l2 l3 = 1")
def check_e4(rec: Record) -> None:
    e1, e2, h = sp.symbols("e1 e2 h", real=True)
    l1, l2 = 1 + h * e1, 1 + h * e2
    l3 = 1 / (l1 * l2)  # incompressible
    E = sy.S / 2 * (l1**2 + l2**2 + l3**2 - 3)
    e3 = sp.series(l3 - 1, h, 0, 2).removeO()
    lead = sp.series(E, h, 0, 3).removeO()
    rec.show("E to second order", sp.factor(lead))
    rec.expect(lead, sy.S * (h**2 * e1**2 + h**2 * e2**2 + e3**2), "(e4) small-strain form")


@topic.check("(e6)", "sigma = 0 when g_nat = g; (d6) in Cartesian form is p 1 - sigma (e6+)")
def check_e6(rec: Record) -> None:
    for n in (2, 3):
        m = generic_map(n)
        rec.expect(
            elastic_stress_cartesian(m.F, m.inverse_metric),
            sp.zeros(n, n),
            f"sigma(g_nat = g) = 0, n_d={n}",
            method="numeric" if n == 3 else "auto",
        )
        rec.expect(
            strain_energy(m.metric, m.inverse_metric),
            0,
            f"Eps(g_nat = g) = 0, n_d={n}",
            method="numeric" if n == 3 else "auto",
        )
    m = generic_map(2)
    gn = sp.Matrix(
        2, 2, lambda i, j: sp.Function(f"N{min(i, j) + 1}{max(i, j) + 1}")(*m.labels, m.t)
    )
    p = sp.Function("p")(*m.labels, m.t)
    P = m.to_cartesian(stress(m.inverse_metric, gn, p))
    rec.expect(P, p * sp.eye(2) - elastic_stress_cartesian(m.F, gn), "(e6+), n_d=2")


@topic.check(
    "(*3)", "Bingham: nu(Eps) sqrt(Eps) = (S sqrt(Eps) - sigma_Y)/eta_p above yield, 0 below"
)
def check_star3(rec: Record) -> None:
    s = sp.Symbol("s", positive=True)  # s = sqrt(Eps) ~ sigma/S
    nu = Bingham()(s**2)
    rec.show("nu(Eps)", nu)
    above = nu.subs(sy.sigma_Y, s * sy.S / 2)  # a point with S s > sigma_Y
    rec.expect(
        sp.simplify(above * s),
        (sy.S * s - s * sy.S / 2) / sy.eta_p,
        "above yield (sigma_Y = S sqrt(Eps)/2)",
    )
    below = nu.subs(sy.sigma_Y, 2 * s * sy.S)
    rec.expect(sp.simplify(below), 0, "below yield (sigma_Y = 2 S sqrt(Eps))")
    rate = sp.Piecewise((0, sy.S * s < sy.sigma_Y), ((sy.S * s - sy.sigma_Y) / sy.eta_p, True))
    for k, (sig_y, eps) in enumerate([(0.3, 0.05), (0.3, 0.2), (0.1, 1.7), (0.5, 0.24)]):
        vals = {sy.S: 1.3, sy.eta_p: 0.7, sy.sigma_Y: sig_y * 1.3}
        got = float((nu * s).subs(vals).subs(s, eps**0.5))
        want = float(rate.subs(vals).subs(s, eps**0.5))
        rec.expect_true(abs(got - want) < 1e-14, f"Bingham's law at sample {k} (Eps={eps})")


if __name__ == "__main__":
    raise SystemExit(topic.main())
