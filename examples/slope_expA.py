"""A user scene: the paper's slope column with the natural metric g_nat = exp(A).

A is symmetric and traceless, A = [[a, c], [c, -a]], so det g_nat = 1: a
parametrization the paper does not use.  natmetric validates it against the
labels, derives its rates from (d7) with K from (r3), checks that the chain
rule through them gives the left-tensor rates with X' dropping out, and
integrates the paper's variables alpha = -log b_zz and sigma~ = b_xz (b the
natural left tensor).  Written only against natmetric's public API:

    natmetric run examples/slope_expA.py:scene --set h=2 --set forcing=0.6 \
        --set yield=0.3 --set t_star=50 --set t_end=100 --json

reports alpha_wall_forced and alpha_max_residual as `natmetric slope` does.
"""

import sympy as sp

import natmetric as nm

xi, zeta = sp.symbols("xi zeta", real=True)
X = sp.Function("X")(zeta, nm.time)  # streamwise displacement (u1)
a, c = sp.symbols("a c", real=True)
r = sp.sqrt(a**2 + c**2)
exp_A = sp.cosh(r) * sp.eye(2) + sp.sinh(r) / r * sp.Matrix([[a, c], [c, -a]])
b = nm.left_tensor(2)
h, forcing = sp.symbols("h forcing", real=True)

scene = nm.Scene(
    name="slope_expA",
    labels=(xi, zeta),
    map=(xi + X, zeta),
    depends_on=(zeta,),
    velocities={X: "U"},  # U = d_t X, moved by the momentum equation (d1)
    body_force=(forcing / h, 0),  # rho G_x in units S/l0; the depthwise part sets only p
    state=nm.NaturalMetricFamily(
        matrix=exp_A, params=(a, c), variables={"alpha": -sp.log(b[1, 1]), "sigma": b[0, 1]}
    ),
    plasticity=nm.Bingham(yield_="yield"),
    schedule=nm.Schedule("step", off="t_star"),  # gravity switched off at T*
    depth="h",
    boundary=(nm.FieldValue("U", 0.0, at="bottom"), nm.FreeSurface(at="top")),
    params={
        "h": nm.Param(5.0, "l0", "> 0", "layer thickness H/l0"),
        "forcing": nm.Param(0.6, "rho G_x H/S", ">= 0", "streamwise gravity"),
        "yield": nm.Param(0.3, "sigma_Y/S", "[0, 1)", "yield stress"),
        "t_star": nm.Param(100.0, "tau0", ">= 0", "the forcing stops at T*"),
        "t_end": nm.Param(200.0, "tau0", "> 0", "end of the run"),
    },
    observables={"alpha": "alpha", "sigma": "sigma"},
)

if __name__ == "__main__":
    law = nm.derive(scene)
    for f, rate in zip(law.fields, law.rates, strict=True):
        print(f"d_t {f} = {rate}")
    for what, how in law.checks:
        print(f"checked: {what} ({how})")
    res = nm.run(scene, {"h": 2, "forcing": 0.6, "yield": 0.3, "t_star": 50, "t_end": 100})
    print({k: res.observables[k] for k in ("alpha_wall_forced", "alpha_max_residual")})
