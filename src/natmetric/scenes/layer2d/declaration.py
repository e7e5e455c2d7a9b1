"""The slope's layer on the 2-D label space: r = (xi + X(xi, zeta, t), zeta + Z(xi, zeta, t)),
periodic in xi.

The uniform layer of the paper's slope (section IV), 0 <= zeta <= H, forced by
rho G_x = forcing/H along the slope until T* (the step schedule), with no slip
at the wall (U = W = 0) and a free surface on top (BC.TensorP); gravity normal to
the wall only adds a pressure and is left out, as in the column.  Uniform in xi,
its fields should reduce to the 1-D column's: the check of the 2-D solver.
"""

from __future__ import annotations

import sympy as sp

from natmetric.declaration.scene import (
    Bingham,
    FieldValue,
    FreeSurface,
    LeftTensor,
    Periodic,
    Scene,
    Schedule,
    time,
)
from natmetric.scenes.layer2d.params import PARAMS


def scene() -> Scene:
    """The declared periodic layer (see the module docstring)."""
    xi, zeta = sp.symbols("xi zeta", real=True)
    X = sp.Function("X")(xi, zeta, time)
    Z = sp.Function("Z")(xi, zeta, time)
    h, forcing = sp.symbols("h forcing", real=True)
    return Scene(
        name="layer2d",
        labels=(xi, zeta),
        map=(xi + X, zeta + Z),
        depends_on=(xi, zeta),
        velocities={X: "U", Z: "W"},
        body_force=(forcing / h, 0),
        state=LeftTensor(),
        plasticity=Bingham(yield_="yield"),
        schedule=Schedule("step", off="t_star"),
        depth="h",
        width="width",
        boundary=(
            FieldValue("U", 0.0, at="bottom"),
            FieldValue("W", 0.0, at="bottom"),
            FreeSurface(at="top"),
            Periodic(),
        ),
        params=PARAMS,
        doc="the slope's uniform layer on the 2-D label space, periodic along the slope",
    )
