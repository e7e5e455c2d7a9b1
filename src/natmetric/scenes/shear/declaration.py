"""Simple shear at an imposed rate as a declaration: r = (xi + gamma(t) zeta, zeta).

Homogeneous (integrated with RK4), d gamma/dt = rate, in the paper's variables
alpha = -log b_zz and sigma~ = b_xz; its rates equal the committed shear
kernel's (tested at random points).
"""

from __future__ import annotations

import sympy as sp

from natmetric.scenes.base import Bingham, LeftTensor, Param, Scene, left_tensor, time

#: The committed kernel this declaration is derived into by the paper's route.
COMMITTED_KERNEL = "shear_kernel"


def committed_parameters(v: dict[str, float]) -> tuple[float, ...]:
    """The committed kernel's parameters for declared values: (shear_rate, yield_stress)."""
    return (v["rate"], v["yield"])


def scene() -> Scene:
    xi, zeta = sp.symbols("xi zeta", real=True)
    gamma = sp.Function("gamma")(time)
    b = left_tensor(2)
    return Scene(
        name="shear",
        labels=(xi, zeta),
        map=(xi + gamma * zeta, zeta),
        drive={gamma: sp.Symbol("rate", real=True)},
        state=LeftTensor(variables={"alpha": -sp.log(b[1, 1]), "sigma": b[0, 1]}),
        plasticity=Bingham(yield_="yield"),
        params={
            "rate": Param(0.1, "1/tau0", ">= 0", "shear rate"),
            "yield": Param(0.3, "sigma_Y/S", "[0, 1)", "yield stress"),
        },
        observables={"sigma": "sigma", "alpha": "alpha", "n1": "b[0, 0] - b[1, 1]"},
        doc="steady simple shear at an imposed rate",
    )
