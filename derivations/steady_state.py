"""Section IV B-C: residual tension (*n) and the steady flowing solution (z1)-(z4).

The steady equations are taken from the slope system that the scene derives
(natmetric.scenes.slope.model.derive_system), not retyped.  The yield height zeta_Y
of Fig. E (h = 5, rho G_x H : sigma_Y : S = 0.6 : 0.3 : 1) is computed from
(z2)-(z3) and compared with the paper's 2.58 l0.
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from natmetric.derivations.harness import Record, Topic

from natmetric.scenes.slope.model import derive_system, steady_solution
from natmetric.symbolic import symbols as sy
from natmetric.symbolic.constitutive import elastic_stress_cartesian, strain_energy
from natmetric.symbolic.geometry import LagrangianMap, label_symbols
from natmetric.symbolic.natural_metric import paper_g1

topic = Topic("steady_state", "residual tension and the steady solution, section IV B-C")

exp, log = sp.exp, sp.log
zeta = label_symbols(2)[1]


@cache
def _system():
    return derive_system()


@topic.check(
    "(*n)", "ground state at fixed g_nat: sigma~ = 0 and sigma_xx - sigma_zz = 2 S sinh alpha"
)
def check_star_n(rec: Record) -> None:
    xi, ze = label_symbols(2)
    c, a, b = sp.symbols("c alpha beta", real=True)  # c = X' (uniform shear)
    g = LagrangianMap([xi + c * ze, ze], [xi, ze], None)
    nat = paper_g1(a, b)
    eps = strain_energy(g.metric, nat.inverse)
    crit = sp.solve(sp.diff(eps, c), c)
    rec.show("argmin_X' Eps", crit)
    rec.expect(crit, [exp(a) * b], "minimizer X' = e^alpha beta")
    rec.expect(sp.diff(eps, c, 2), 2 * exp(-a), "d^2 Eps / dX'^2 = 2 e^-alpha > 0: a minimum")
    sig = elastic_stress_cartesian(g.F, nat.inverse).subs(c, crit[0])
    rec.expect(sig[0, 1], 0, "sigma~ = 0 at the minimizer")
    diff = sig[0, 0] - sig[1, 1]
    rec.show("sigma_xx - sigma_zz", sp.simplify(diff))
    rec.expect(diff, 2 * sy.S * sp.sinh(a), "(*n)")


@topic.check("(z1)", "steady momentum (*u) with (BC2): sigma~ = (rho G_x / S)(H - zeta)")
def check_z1(rec: Record) -> None:
    sys_ = _system()
    _, sig, U = sys_.fields
    f = sp.Function("f")
    steady = sys_.rates[U].subs(sig, f(zeta)).doit()  # d_t U = 0 with sigma~ = f(zeta)
    sol = sp.dsolve(sp.Eq(steady, 0), f(zeta), ics={f(sy.H): 0})
    rec.show("sigma~(zeta)", sol.rhs)
    rec.expect(sol.rhs, sy.rho * sy.G_x / sy.S * (sy.H - zeta), "(z1)")


@topic.check("(z2)", "flowing steady state (nu != 0, d_t alpha = 0): Eps = 2(e^alpha - 1)")
def check_z2(rec: Record) -> None:
    sys_ = _system()
    alpha = sys_.fields[0]
    E = sp.Symbol("Eps", positive=True)
    rate = sys_.rates[alpha]
    # (*a) is nu * (something in Eps): with nu != 0, that something vanishes.
    factor = sp.cancel(rate / sy.nu)
    rec.expect_true(not factor.has(sy.nu), "d_t alpha is nu times a factor free of nu")
    # Write the factor in terms of Eps: it is 1 - 2 e^alpha/(2 + Eps) (checked in (*a)).
    sol = sp.solve(sp.Eq(1 - 2 * exp(alpha) / (2 + E), 0), E)
    rec.expect(factor, (1 - 2 * exp(alpha) / (2 + E)).subs(E, sys_.eps), "(*a) factor in Eps")
    rec.show("Eps", sol)
    rec.expect(sol, [2 * (exp(alpha) - 1)], "(z2)")


@cache
def _z3():
    sys_ = _system()
    alpha, sig, _ = sys_.fields
    a, s = sp.symbols("alpha s", real=True)
    eq = (sys_.eps - 2 * (exp(alpha) - 1)).subs({alpha: a, sig: s})
    y = sp.Symbol("y", positive=True)  # y = e^-2alpha
    eq_y = sp.simplify(sp.expand(eq * exp(-a)).subs(exp(-2 * a), y).subs(exp(a), 1 / sp.sqrt(y)))
    ys = sp.solve(eq_y, y)
    return a, s, y, ys, eq


@topic.check("(z3)", "from (Eps), (z1), (z2): alpha = -1/2 log(1 - sigma~^2)")
def check_z3(rec: Record) -> None:
    a, s, _y, ys, eq = _z3()
    rec.show("e^(-2 alpha)", ys)
    rec.expect(ys, [1 - s**2], "e^(-2 alpha) = 1 - sigma~^2")
    alpha = -log(ys[0]) / 2
    rec.expect(eq.subs(a, alpha), 0, "(z3) satisfies (z2) with (Eps)")
    z3 = alpha.subs(s, sy.rho * sy.G_x / sy.S * (sy.H - zeta))
    rec.show("alpha(zeta)", z3)
    rec.expect(z3, -log(1 - (sy.rho * sy.G_x / sy.S * (sy.H - zeta)) ** 2) / 2, "(z3)")
    rec.expect(
        sp.series(2 * (exp(alpha) - 1), s, 0, 4).removeO(),
        s**2,
        "Eps ~ sigma~^2 for small sigma~ (to O(sigma~^4))",
    )


@topic.check("(z4)", "max alpha at the wall: -1/2 log(1 - (rho G_x H / S)^2)")
def check_z4(rec: Record) -> None:
    _a, s, _y, ys, _ = _z3()
    alpha = (-log(ys[0]) / 2).subs(s, sy.rho * sy.G_x / sy.S * (sy.H - zeta))
    q = sy.rho * sy.G_x / sy.S
    rec.expect(
        sp.diff(alpha, zeta) * (1 - (q * (sy.H - zeta)) ** 2),
        -(q**2) * (sy.H - zeta),
        "d alpha/d zeta = -q^2 (H - zeta)/(1 - sigma~^2) < 0: the maximum is at the wall",
    )
    rec.expect(alpha.subs(zeta, 0), -log(1 - (sy.rho * sy.G_x * sy.H / sy.S) ** 2) / 2, "(z4)")
    val = float(-log(1 - sp.Rational(6, 10) ** 2) / 2)
    rec.note(f"Fig. E (rho G_x H / S = 0.6): max alpha = {val:.6f}")


@topic.check("zeta_Y", "yield height of Fig. E from (z2)-(z3): Eps(alpha(zeta_Y)) = (sigma_Y/S)^2")
def check_yield_height(rec: Record) -> None:
    s = sp.Symbol("s", positive=True)
    sy_ = sp.Symbol("Y", positive=True)  # sigma_Y / S
    eps_of_s = 2 * (1 / sp.sqrt(1 - s**2) - 1)  # (z2) with (z3)
    s_Y = sp.solve(sp.Eq(eps_of_s, sy_**2), s)
    rec.show("sigma~ at the yield surface", s_Y)
    rec.expect(s_Y, [sp.sqrt(1 - 1 / (1 + sy_**2 / 2) ** 2)], "sigma~_Y")
    h, forcing, yield_ = 5, sp.Rational(6, 10), sp.Rational(3, 10)
    zY = h * (1 - s_Y[0].subs(sy_, yield_) / forcing)  # (z1): sigma~ = forcing (1 - zeta/H)
    rec.note(f"Fig. E: zeta_Y = {float(zY):.4f} l0 (paper: 2.58 l0)")
    rec.expect_true(abs(float(zY) - 2.58) < 0.005, "zeta_Y rounds to the paper's 2.58")


@topic.check("steady_solution", "the scene's steady_solution() (used in every report) is (z1)-(z4)")
def check_scene_steady(rec: Record) -> None:
    sol = steady_solution()
    z, H, q, Y = sol.symbols
    s = q * (H - z) / H
    rec.expect(sol.sigma, s, "(z1) with rho G_x / S = forcing / H")
    rec.expect(sol.alpha, -log(1 - s**2) / 2, "(z3)")
    rec.expect(sol.alpha_max, -log(1 - q**2) / 2, "(z4)")
    zY = float(sol.zeta_yield.subs({H: 5, q: sp.Rational(6, 10), Y: sp.Rational(3, 10)}))
    rec.note(f"Fig. E from steady_solution(): zeta_Y = {zY:.4f}")
    rec.expect_true(abs(zY - 2.58) < 0.005, "zeta_Y = 2.58 for Fig. E")


if __name__ == "__main__":
    raise SystemExit(topic.main())
