"""Simple shear as a declaration: r = (xi + gamma(t) zeta, zeta), at an imposed rate or stress.

Homogeneous (integrated with RK4), in the paper's variables alpha = -log b_zz
and sigma~ = b_xz.  At an imposed rate d gamma/dt = rate; at an imposed stress
sigma~ is held and d gamma/dt is solved from d_t sigma~ = 0.  Their rates equal
the committed shear kernels' (tested at random points).
"""

from __future__ import annotations

import sympy as sp

from natmetric.declaration.scene import SOLVED, Bingham, LeftTensor, Scene, left_tensor, time
from natmetric.scenes.shear.params import RATE, STRESS, YIELD


def _simple_shear(name: str, drive_rate, control: dict, **kw) -> Scene:
    """r = (xi + gamma(t) zeta, zeta) in (alpha, sigma~), with d gamma/dt = ``drive_rate``
    and ``control`` = {name: Param} beside the yield stress."""
    xi, zeta = sp.symbols("xi zeta", real=True)
    gamma = sp.Function("gamma")(time)
    b = left_tensor(2)
    return Scene(
        name=name,
        labels=(xi, zeta),
        map=(xi + gamma * zeta, zeta),
        drive={gamma: drive_rate},
        state=LeftTensor(variables={"alpha": -sp.log(b[1, 1]), "sigma": b[0, 1]}),
        plasticity=Bingham(yield_="yield"),
        params={**control, "yield": YIELD},
        **kw,
    )


def scene() -> Scene:
    """Simple shear at an imposed shear rate."""
    return _simple_shear(
        "shear",
        sp.Symbol("rate", real=True),
        {"rate": RATE},
        observables={"sigma": "sigma", "alpha": "alpha", "n1": "b[0, 0] - b[1, 1]"},
        doc="steady simple shear at an imposed rate",
    )


def stress_scene() -> Scene:
    """Simple shear at an imposed shear stress sigma_xz/S = stress (creep)."""
    return _simple_shear(
        "shear_stress",
        SOLVED,
        {"stress": STRESS},
        held={"sigma": "stress"},
        units={"rate": "1/tau0"},
        observables={"rate": "dgamma_dt", "alpha": "alpha"},
        doc="simple shear at an imposed stress: the shear rate it settles to",
    )
