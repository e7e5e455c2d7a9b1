"""The slump as a declaration: a block of paste on a horizontal wall, on the label space
(xi, zeta).

r = (xi + X(xi, zeta, t), zeta + Z(xi, zeta, t)): the labels are the positions at
t = 0, the block 0 <= xi <= L0 (its right half: the line xi = 0 is a mirror),
0 <= zeta <= H0; the velocities (U, W) are moved by the momentum equation (d1)
under gravity rho g normal to the wall.  The wall zeta = 0 holds W = 0 and a
kinematic Navier slip U = lambda dU/dz (no slip at lambda = 0): a slip that stops
with the flow, so it does not change where the paste arrests; the top and the
right side are free surfaces (BC.TensorP).  The state is the natural left
tensor b (d7), Bingham's law (*3).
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
    Symmetry,
    time,
)
from natmetric.declaration.scene import left_tensor as left_tensor_of
from natmetric.scenes.slump.params import PARAMS


def scene() -> Scene:
    """The declared slump (see the module docstring)."""
    xi, zeta = sp.symbols("xi zeta", real=True)
    X = sp.Function("X")(xi, zeta, time)
    Z = sp.Function("Z")(xi, zeta, time)
    gravity = sp.Symbol("gravity", real=True)
    b = left_tensor_of(2)
    return Scene(
        name="slump",
        labels=(xi, zeta),
        map=(xi + X, zeta + Z),
        depends_on=(xi, zeta),
        velocities={X: "U", Z: "W"},
        body_force=(0, -gravity),
        state=LeftTensor(),
        plasticity=Bingham(yield_="yield"),
        depth="h",
        width="width",
        boundary=(
            Condition("U - slip*d_U", at="bottom"),
            FieldValue("W", 0.0, at="bottom"),
            Symmetry(at="left"),
            FreeSurface(at="top"),
            FreeSurface(at="right"),
        ),
        params=PARAMS,
        observables={
            "strain_energy": b[0, 0] + b[1, 1] - 2,
            "shear": b[0, 1],
            "normal": (b[0, 0] - b[1, 1]) / 2,
        },
        units={"shear": "S", "normal": "S"},
        doc="a block of paste slumping on a horizontal wall until it arrests",
    )
