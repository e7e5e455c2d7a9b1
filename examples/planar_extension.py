"""A user scene: homogeneous planar extension r = (e^s(t) xi, e^-s(t) zeta), ds/dt = rate.

Written only against natmetric's public API.  Run it from the command line:

    natmetric run examples/planar_extension.py:scene --set rate=0.01 --set yield=0.3 \
        --t-end 300 --json

or run this file, which also derives the steady state in closed form from the
same declaration and compares it with the integration at four rates.
"""

import sympy as sp

import natmetric as nm
from natmetric.symbolic.algebra import compare

xi, zeta = sp.symbols("xi zeta", real=True)
s = sp.Function("s")(nm.time)
rate = sp.Symbol("rate", real=True)
b = nm.left_tensor(2)  # the natural left tensor b = F g_nat^-1 F^T: bxx, bxz, bzz

scene = nm.Scene(
    name="planar_extension",
    labels=(xi, zeta),
    map=(sp.exp(s) * xi, sp.exp(-s) * zeta),
    drive={s: rate},  # ds/dt = rate
    params={
        "rate": nm.Param(0.01, "1/tau0", ">= 0", "extension rate"),
        "yield": nm.Param(0.3, "sigma_Y/S", "[0, 1)", "yield stress"),
    },
    plasticity=nm.Bingham(yield_="yield"),
    observables={"n1": b[0, 0] - b[1, 1]},  # (sigma_xx - sigma_zz)/S, (e6)
)


def steady_rate() -> tuple[sp.Expr, sp.Symbol, sp.Symbol]:
    """(rate, n1, Y): the extension rate whose steady state has normal-stress difference
    n1 = (sigma_xx - sigma_zz)/S at yield stress Y = sigma_Y/S, derived from the
    scene's own rates.

    In steady extension b = diag(B, 1/B) and d_t bxx = 0 is linear in the rate:
    rate = nu(Eps) (B^2 - 1)/(2 (B^2 + 1)).  With n1 = B - 1/B and
    Eps = tr b - 2 = sqrt(n1^2 + 4) - 2 this is the closed form

        rate = nu(Eps) n1 / (2 sqrt(n1^2 + 4)),  nu = max(0, 1 - Y/sqrt(Eps)),

    checked here equal to the derived one.  Since nu <= 1 and n1/sqrt(n1^2 + 4) < 1,
    no steady state exists for rate >= 1/2 (S/(2 eta_p)): b grows without bound.
    """
    law = nm.derive(scene)
    B, n1 = sp.symbols("B n1", positive=True)
    Y, rate = law.symbol("yield_"), law.symbol("rate")
    on_diag = {law.symbol("bxx"): B, law.symbol("bzz"): 1 / B, law.symbol("bxz"): 0}
    r_xx = law.explicit_rates()[law.fields.index("bxx")].subs(on_diag)
    derived = sp.cancel(-r_xx.subs(rate, 0) / r_xx.diff(rate))
    eps = sp.sqrt(n1**2 + 4) - 2
    closed = sp.Max(0, 1 - Y / sp.sqrt(eps)) * n1 / (2 * sp.sqrt(n1**2 + 4))
    on_n1 = {B: (n1 + sp.sqrt(n1**2 + 4)) / 2}
    assert compare(derived.subs(on_n1), closed, method="numeric").equal
    return closed, n1, Y


if __name__ == "__main__":
    from scipy.optimize import brentq

    closed, n1, Y = steady_rate()
    print("steady state: rate =", closed)
    f = sp.lambdify((n1, Y), closed)
    for r in (0.01, 0.05, 0.2, 0.6):
        res = nm.run(scene, {"rate": r, "yield": 0.3}, t_end=300)
        line = f"rate {r}: status {res.status}, regime {res.regime}"
        if res.regime == "steady":
            exact = brentq(lambda x, r=r: f(x, 0.3) - r, 2 * 0.3 * (1 + 1e-9), 1e3)
            line += f", n1 {res.observables['n1']:.10f}, closed form {exact:.10f}"
        else:
            line += f" (detected at t = {res.blow_up_at:.1f})"
        print(line)
