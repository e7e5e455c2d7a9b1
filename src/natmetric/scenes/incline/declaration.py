"""A finite layer of paste on an incline, as a declaration on the label space (xi, zeta).

r = (xi + X(xi, zeta, t), zeta + Z(xi, zeta, t)) in axes along the incline (x
downhill) and normal to it: the layer 0 <= xi <= its length, 0 <= zeta <= H0,
under gravity rho g at the incline's angle theta, rho G = rho g (sin theta,
-cos theta).  The wall zeta = 0 holds W = 0 and the kinematic Navier slip
U = lambda dU/dz of the slump; the top and both ends are free surfaces
(BC.TensorP).  A layer thicker than its yield thickness H_f = tau_Y/(rho G_x)
(the wall stress rho G_x H0 between tau_Y and S) elongates and thins until the
wall stress falls to yield, and stops at H_f far from its ends.
"""

from __future__ import annotations

import sympy as sp

from natmetric.declaration.scene import (
    Bingham,
    Condition,
    FieldValue,
    FreeSurface,
    LeftTensor,
    Scene,
    time,
)
from natmetric.scenes.incline.params import PARAMS


def scene() -> Scene:
    """The declared layer on an incline (see the module docstring)."""
    xi, zeta = sp.symbols("xi zeta", real=True)
    X = sp.Function("X")(xi, zeta, time)
    Z = sp.Function("Z")(xi, zeta, time)
    gravity, angle = sp.symbols("gravity angle", real=True)
    return Scene(
        name="incline",
        labels=(xi, zeta),
        map=(xi + X, zeta + Z),
        depends_on=(xi, zeta),
        velocities={X: "U", Z: "W"},
        body_force=(gravity * sp.sin(angle), -gravity * sp.cos(angle)),
        state=LeftTensor(),
        plasticity=Bingham(yield_="yield"),
        depth="h",
        width="length",
        boundary=(
            Condition("U - slip*d_U", at="bottom"),
            FieldValue("W", 0.0, at="bottom"),
            FreeSurface(at="top"),
            FreeSurface(at="left"),
            FreeSurface(at="right"),
        ),
        params=PARAMS,
        doc="a finite layer on an incline, thinning until it stops at its yield thickness",
    )
