"""Section II B and V B: the 1-D Maxwell prototype (d2)-(d5) and the threshold of (h1).

The spring-dashpot element (d2) with the internal variables x_S, x_D and the
fixed natural length x_S^nat; the classical elimination (d3); the
natural-length form (d4) with (d5a)/(d5b); and the Bingham-like element of
(h1)-(h2), whose threshold on E(T) = T^2/(2 kappa) is the 1-D reading of (*1)
and (*3).
"""

from __future__ import annotations

import sympy as sp
from natmetric.derivations.harness import Record, Topic

topic = Topic("maxwell_1d", "the 1-D Maxwell prototype (d2)-(d5) and (h1)")

t = sp.Symbol("t", real=True)
kappa, mu, T_Y = sp.symbols("kappa mu T_Y", positive=True)
xS, xD, x_nat = (sp.Function(n)(t) for n in ("x_S", "x_D", "x_nat"))
xS_nat = sp.Symbol("x_S_nat", real=True)  # the spring's natural length: constant


@topic.check("(d3)", "eliminating x_S, x_D from (d2) gives (1/mu + (1/kappa) d/dt) T = dx/dt")
def check_d3(rec: Record) -> None:
    T = kappa * (xS - xS_nat)  # (d2), spring
    dxD = T / mu  # (d2), dashpot: T = mu dx_D/dt
    x_dot = xS.diff(t) + dxD  # x = x_S + x_D
    lhs = T / mu + T.diff(t) / kappa
    rec.show("(1/mu + (1/kappa) d/dt) T", lhs)
    rec.expect(lhs, x_dot, "(d3)")


@topic.check("(d4)-(d5)", "T = kappa (x - x_nat) with dx_nat/dt = (kappa/mu)(x - x_nat) is (d3)")
def check_d5(rec: Record) -> None:
    x = sp.Function("x")(t)
    T = kappa * (x - x_nat)  # (d4)
    d3 = T / mu + T.diff(t) / kappa - x.diff(t)
    sol = sp.solve(d3, x_nat.diff(t))
    rec.show("dx_nat/dt from (d3) with (d4)", sol)
    rec.expect(sol, [kappa / mu * (x - x_nat)], "(d5a)")
    tau = mu / kappa
    rec.expect(x_nat + tau * sol[0], x, "(d5b): (1 + tau d/dt) x_nat = x with tau = mu/kappa")
    # x_nat = x_S^nat + x_D reproduces the internal-variable model (d2)
    T_int = (kappa * (xS - xS_nat)).subs(xS, x - xD)
    rec.expect(T.subs(x_nat, xS_nat + xD), T_int, "x_nat = x_S^nat + x_D")


@topic.check(
    "(h1)", "E(T) = T^2/(2 kappa) < E_Y is |T| < T_Y; nu(T) as in (*3) gives Bingham creep"
)
def check_h1(rec: Record) -> None:
    T, x, xn = sp.symbols("T x x_nat", real=True)
    E = T**2 / (2 * kappa)
    rec.expect(
        E.subs(T, kappa * (x - xn)),
        kappa * (x - xn) ** 2 / 2,
        "E(T) is the spring energy kappa (x - x_nat)^2 / 2",
    )
    E_Y = T_Y**2 / (2 * kappa)
    rec.expect(sp.solve(sp.Eq(E, E_Y), T), [-T_Y, T_Y], "threshold E = E_Y at |T| = T_Y")
    s = sp.Symbol("s", positive=True)  # |T| above yield
    nu = kappa / mu * (1 - T_Y / s)  # (*3) with sqrt(Eps) -> |T|/kappa, sigma_Y/S -> T_Y/kappa
    creep = sp.simplify(nu * s / kappa)  # dx_nat/dt at steady x - x_nat = |T|/kappa
    rec.show("creep rate above yield", creep)
    rec.expect(creep, (s - T_Y) / mu, "Bingham: d x_nat/dt = (|T| - T_Y)/mu above yield")
    rec.note(
        "(*3) reads nu = (S/eta_p) max(0, 1 - (sigma_Y/S)/sqrt(Eps)); in 1-D "
        "sqrt(Eps) ~ |T|/kappa, the same switch on the elastic energy as (h1)"
    )


if __name__ == "__main__":
    raise SystemExit(topic.main())
