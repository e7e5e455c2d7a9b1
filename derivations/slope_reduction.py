"""Section III / Appendix A: the slope reduction (u3) ... (eqs:1D), (EqM.x), (EqM.z), (BC.p).

Everything on the "derived" side comes from the general machinery
(natmetric.symbolic.geometry, .constitutive, .reduction, .momentum) applied to the
slope ansatz (u1) + (g1); the "printed" side is the paper's text.
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from natmetric.derivations.harness import Record, Topic

from natmetric.scenes.slope.model import derive_system, slope_ansatz
from natmetric.symbolic import symbols as sy
from natmetric.symbolic.algebra import det_plain
from natmetric.symbolic.constitutive import (
    K_r3,
    elastic_stress_cartesian,
    strain_energy,
    stress,
)
from natmetric.symbolic.momentum import free_surface_residual, momentum_residual, project_on_basis
from natmetric.symbolic.natural_metric import ldlt
from natmetric.symbolic.reduction import reduce_relaxation

topic = Topic("slope_reduction", "slope flow of uniform thickness, section III and Appendix A")

A = slope_ansatz()
xi, zeta, t = A.xi, A.zeta, A.t
Xp, al, be = A.X_prime, A.alpha, A.beta
exp = sp.exp


@cache
def _derived():
    g = A.geometry
    nat = A.natural_metric
    eps = strain_energy(g.metric, nat.inverse)
    return g, nat, eps


def _printed_sigma() -> sp.Expr:  # (sigma)
    return exp(-al) * Xp - be


def _printed_eps() -> sp.Expr:  # (Eps), second form, sigma~ written out
    return exp(al) * _printed_sigma() ** 2 + 2 * (sp.cosh(al) - 1)


@topic.check("(u3)", "metric of r = (xi + X(zeta,t), zeta): g_ij from (k5)")
def check_u3(rec: Record) -> None:
    g, _, _ = _derived()
    rec.show("g_ij", g.metric)
    rec.expect(g.metric, sp.Matrix([[1, Xp], [Xp, 1 + Xp**2]]), "(u3)")
    rec.expect(g.metric_det, 1, "det g = 1: (k6b) holds identically for (u1)")
    rec.expect(g.basis[1], sp.Matrix([Xp, 1]), "(u1.basis) d_zeta r")


@topic.check(
    "(g1)", "(g1) is the L D L^T form with D = diag(e^-alpha, e^alpha), l21 = beta e^alpha"
)
def check_g1_ldlt(rec: Record) -> None:
    _, nat, _ = _derived()
    gen = ldlt(2)
    a1, l21 = gen.params
    as_g1 = gen.matrix.subs({a1: al, l21: be * exp(al)})
    rec.show("L D L^T (n_d=2)", gen.matrix)
    rec.expect(as_g1, nat.matrix, "(g1) from L D L^T")
    rec.expect(det_plain(nat.matrix), 1, "det g_nat = 1 (r2)")


@topic.check("(g1.inv)", "inverse natural metric g_nat^ij")
def check_g1_inv(rec: Record) -> None:
    _, nat, _ = _derived()
    rec.show("g_nat^ij", nat.inverse)
    printed = sp.Matrix([[(1 + be**2) * exp(al), -be], [-be, exp(-al)]])
    rec.expect(nat.inverse, printed, "(g1.inv)")


@topic.check("(gN.Cartesian)", "g_nat^ij d_i r (x) d_j r in Cartesian components")
def check_gN_cartesian(rec: Record) -> None:
    g, nat, _ = _derived()
    derived = g.to_cartesian(nat.inverse)
    rec.show("[g_nat^ij d_i r (x) d_j r]_C", derived)
    printed = sp.Matrix(
        [
            [(1 + be**2) * exp(al) - 2 * be * Xp + exp(-al) * Xp**2, exp(-al) * Xp - be],
            [exp(-al) * Xp - be, exp(-al)],
        ]
    )
    rec.expect(derived, printed, "(gN.Cartesian)")


@topic.check("(sigma)", "shear stress sigma~ = sigma_xz / S from (e6)")
def check_sigma(rec: Record) -> None:
    g, nat, _ = _derived()
    sig = elastic_stress_cartesian(g.F, nat.inverse)
    rec.show("sigma_xz / S", sig[0, 1] / sy.S)
    rec.expect(sig[0, 1] / sy.S, _printed_sigma(), "(sigma)")


@topic.check("(*P)", "Cartesian stress P = p 1 - sigma, (e6), (e6+), (d6)")
def check_star_P(rec: Record) -> None:
    g, nat, _ = _derived()
    s = _printed_sigma()
    printed_sigma = sy.S * sp.Matrix([[exp(al) * (1 + s**2) - 1, s], [s, exp(-al) - 1]])
    sigma = elastic_stress_cartesian(g.F, nat.inverse)
    rec.show("sigma / S", sigma / sy.S)
    rec.expect(sigma, printed_sigma, "(*P) elastic stress")
    P_cart = g.to_cartesian(stress(g.inverse_metric, nat.inverse, A.p))
    rec.expect(P_cart, A.p * sp.eye(2) - printed_sigma, "(e6+) P^ij of (d6) in Cartesian form")


@topic.check("(Eps)", "strain energy (e5) in both printed forms")
def check_eps(rec: Record) -> None:
    _, _, eps = _derived()
    rec.show("Eps", eps)
    first = exp(al) * (exp(-al) * Xp - be) ** 2 + 2 * (sp.cosh(al) - 1)
    rec.expect(eps, first, "(Eps) first form, in X' and beta")
    rec.expect(eps, _printed_eps(), "(Eps) second form, in sigma~")


@topic.check("K=2/(2+Eps)", "K of (r3) for the slope; in 2-D it is 2/(2+Eps)")
def check_K(rec: Record) -> None:
    g, nat, eps = _derived()
    K = K_r3(nat.matrix, g.inverse_metric)
    rec.show("K", sp.simplify(K))
    rec.expect(K, 2 / (2 + eps), "K = 2/(2+Eps)")
    s = _printed_sigma()
    rec.expect(K, 2 / (2 * sp.cosh(al) + exp(al) * s**2), "K = 2/(2 cosh alpha + e^alpha sigma~^2)")


@cache
def _rates():
    g, nat, _eps = _derived()
    a, b = sp.symbols("alpha beta", real=True)
    nat_s = nat.subs({al: a, be: b})
    red = reduce_relaxation(nat_s, g.inverse_metric, nu=1 / sy.tau, K=sy.K)
    back = {a: al, b: be}
    return red, {al: red.rates[a].subs(back), be: red.rates[b].subs(back)}, back


@topic.check("(g2)", "tau d_t alpha from the zeta-zeta component of (d7)")
def check_g2(rec: Record) -> None:
    red, rates, back = _rates()
    _, _, eps = _derived()
    rec.note(f"(d7) has 3 components for 2 rates; the one left out is {red.dropped} (xi-xi)")
    tau_rate = sp.simplify(sy.tau * rates[al])
    rec.show("tau d_t alpha", tau_rate)
    rec.expect(tau_rate.subs(sy.K, 2 / (2 + eps)), 1 - 2 / (2 + eps) * exp(al), "(g2)")
    rec.expect(
        red.K_consistent.subs(back),
        2 / (2 + eps),
        "the xi-xi component is consistent exactly when K is (r3)",
    )
    rec.expect_differs(
        red.residual.subs(back).subs(sy.K, 1),
        0,
        "the xi-xi residual with K = 1 (wrong K) is not zero",
    )


@topic.check("(g3)", "tau d_t beta from the zeta-xi component of (d7)")
def check_g3(rec: Record) -> None:
    _, rates, _ = _rates()
    _, _, eps = _derived()
    tau_rate = sp.expand(sy.tau * rates[be])
    rec.show("tau d_t beta", tau_rate)
    rec.expect(tau_rate.subs(sy.K, 2 / (2 + eps)), -be + 2 / (2 + eps) * Xp, "(g3)")


@cache
def _system():
    """(eqs:1D) as the slope scene derives it (natmetric.scenes.slope.model.derive_system)."""
    return derive_system(A)


@topic.check("(*a)", "d_t alpha = nu(Eps) (1 - 2 e^alpha/(2+Eps)), from the scene's derived system")
def check_star_a(rec: Record) -> None:
    sys_ = _system()
    alpha, _, _ = sys_.fields
    rec.show("d_t alpha", sys_.rates[alpha])
    rec.expect(sys_.rates[alpha], sy.nu * (1 - 2 * exp(alpha) / (2 + sys_.eps)), "(*a)")
    sig = sys_.fields[1]
    printed_eps = exp(alpha) * sig**2 + 2 * (sp.cosh(alpha) - 1)
    rec.expect(sys_.eps, printed_eps, "Eps of the system in (alpha, sigma~) is (Eps)")


@topic.check(
    "(*s)", "d_t sigma~ = e^-alpha d_zeta U - nu(Eps) sigma~, from the scene's derived system"
)
def check_star_s(rec: Record) -> None:
    sys_ = _system()
    alpha, sig, U = sys_.fields
    rec.show("d_t sigma~", sys_.rates[sig])
    rec.expect(sys_.rates[sig], exp(-alpha) * U.diff(zeta) - sy.nu * sig, "(*s)")


@cache
def _momentum():
    g, nat, _ = _derived()
    P = stress(g.inverse_metric, nat.inverse, A.p)
    res = momentum_residual(g, P, A.gravity)
    proj = project_on_basis(g, res)
    return g, P, res, proj


@topic.check(
    "(-div P)", "Appendix A: grad xi = (1, -X'), grad zeta = (0, 1) and the Cartesian -div P"
)
def check_div_p(rec: Record) -> None:
    g, P, _, _ = _momentum()
    rec.expect(g.dual_basis[0], sp.Matrix([1, -Xp]), "grad xi")
    rec.expect(g.dual_basis[1], sp.Matrix([0, 1]), "grad zeta")
    minus_div = -g.divergence_cartesian(P)
    rec.show("-div P", minus_div)
    s = _printed_sigma()
    printed = -sp.Matrix([[1, 0], [-Xp, 1]]) * sp.Matrix([A.p.diff(xi), A.p.diff(zeta)]) + (
        sy.S * sp.Matrix([s.diff(zeta), -exp(-al) * al.diff(zeta)])
    )
    rec.expect(minus_div, printed, "-div P as printed in Appendix A")
    rec.expect(
        g.acceleration,
        g.contravariant(sp.Matrix([A.U.diff(t), 0])),
        "d_t v = (d_t U, 0) in Cartesian form",
    )


@topic.check("(EqM.x)", "(d1) projected on d_xi r")
def check_eqm_x(rec: Record) -> None:
    g, P, _res, proj = _momentum()
    U, s = A.U, _printed_sigma()
    rhs = -A.p.diff(xi) + sy.S * s.diff(zeta) + sy.rho * sy.G * sp.sin(sy.theta)
    rec.show("d_xi r . (rho a + div P - F)", sp.simplify(proj[0]))
    rec.expect(proj[0], sy.rho * U.diff(t) - rhs, "(EqM.x), covariant-derivative route")
    cart = g.F.T * (sy.rho * g.velocity.diff(t) + g.divergence_cartesian(P) - A.gravity)
    rec.expect(cart[0], proj[0], "the Cartesian route of Appendix A gives the same")


@topic.check("(EqM.z)", "(d1) projected on d_zeta r")
def check_eqm_z(rec: Record) -> None:
    _, _, _, proj = _momentum()
    U, s = A.U, _printed_sigma()
    rhs = (
        -A.p.diff(zeta)
        + sy.S * (Xp * s.diff(zeta) - exp(-al) * al.diff(zeta))
        + sy.rho * sy.G * (Xp * sp.sin(sy.theta) - sp.cos(sy.theta))
    )
    rec.expect(proj[1], sy.rho * Xp * U.diff(t) - rhs, "(EqM.z)")
    dzp = sp.solve(proj[1], A.p.diff(zeta))[0]
    rec.show("d_zeta p~", dzp)
    rec.expect_true(xi not in dzp.free_symbols, "d_zeta p~ from (EqM.z) is independent of xi")


@topic.check("(BC.p)", "free surface (BC.TensorP) at zeta = H: (BC2) and (BC.p)")
def check_bc_p(rec: Record) -> None:
    g, P, _, _ = _momentum()
    traction = g.F * free_surface_residual(g, P, zeta - sy.H)  # Cartesian P . n
    rec.show("[P^ij n_j d_i r]_C", traction)
    s = _printed_sigma()
    rec.expect(traction[0], -sy.S * s, "x-component: -S sigma~ = 0 is (BC2)")
    rec.expect(traction[1], A.p - sy.S * (exp(-al) - 1), "z-component: p~ - sigma_zz = 0 is (BC.p)")
    rec.expect_true(
        xi not in (sy.S * (exp(-al) - 1)).free_symbols, "(BC.p) fixes p~(H) independently of xi"
    )


@topic.check(
    "(*u)/(m1)", "with p~ independent of xi, (EqM.x) is rho d_t U = S d_zeta sigma~ + rho G_x"
)
def check_m1(rec: Record) -> None:
    _, _, _, proj = _momentum()
    pz = sp.Function("p")(zeta, t)
    eq = proj[0].subs(A.p, pz).doit()
    dU = sp.solve(eq, A.U.diff(t))[0]
    rec.show("d_t U", dU)
    printed = sy.S / sy.rho * _printed_sigma().diff(zeta) + sy.G * sp.sin(sy.theta)
    rec.expect(dU, printed, "(m1) with G_x = G sin(theta)")
    sys_ = _system()
    _, sig, U = sys_.fields
    rec.expect(
        sys_.rates[U], sy.S / sy.rho * sig.diff(zeta) + sy.G_x, "(*u) in the scene's derived system"
    )


if __name__ == "__main__":
    raise SystemExit(topic.main())
