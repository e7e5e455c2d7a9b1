"""Drying as a declaration: the natural metric contracts isotropically on a substrate.

Section V A of the paper: "the drying process ... is an isotropic contraction of
the natural metric".  The paste shrinks at a rate R (``dry_rate``, 1/tau0):
natural lengths contract, d_t g^nat_ij = -2 R g^nat_ij besides the relaxation
(d7) with K from (r3) (the scene's ``contraction``).  The substrate holds the
in-plane deformation fixed (the labels xi, eta do not move in the plane) and the
layer thins, z = exp(s(t)) zeta with ds/dt = -3 R, which is what keeps
det(g_nat g^-1) = 1 (the derivation checks 2 tr L + 6 R = 0).  The free surface
keeps sigma_zz = 0, which sets the pressure p' of (e6): the in-plane stresses
are sigma_xx = S (b_xx - b_zz), sigma_yy = S (b_yy - b_zz), sigma_xy = S b_xy.

A layer at rest (sigma_xz = sigma_yz = 0, U = 0, the state the slope and the
shaken layer leave) stays at rest while it dries: d_t b_xz is proportional to
b_xz, and the momentum equation has nothing to drive U.  So each depth dries on
its own, and the scene is homogeneous in zeta: it is integrated node by node
(natmetric.scenes.drying.flow) from the profile of b the history left.
"""

from __future__ import annotations

import sympy as sp

from natmetric.declaration.scene import (
    Bingham,
    LeftTensor,
    Param,
    Scene,
    Schedule,
    left_tensor,
    time,
)

PARAMS = {
    "dry_rate": Param(0.01, "1/tau0", ">= 0", "isotropic contraction rate R of the natural metric"),
    "yield": Param(0.3, "sigma_Y/S", "[0, 1)", "yield stress"),
    "t_end": Param(100.0, "tau0", "> 0", "end of the drying"),
}


def scene() -> Scene:
    """The drying layer (see the module docstring)."""
    xi, eta, zeta = sp.symbols("xi eta zeta", real=True)
    s = sp.Function("s")(time)  # log of the thickness ratio
    rate = sp.Symbol("dry_rate", real=True)
    b = left_tensor(3)
    return Scene(
        name="drying",
        labels=(xi, eta, zeta),
        map=(xi, eta, sp.exp(s) * zeta),
        drive={s: -3 * rate},
        contraction="dry_rate",
        params=PARAMS,
        state=LeftTensor(),
        plasticity=Bingham(yield_="yield"),
        schedule=Schedule("always"),
        observables={
            "sigma_xx": b[0, 0] - b[2, 2],
            "sigma_yy": b[1, 1] - b[2, 2],
            "sigma_xy": b[0, 1],
        },
        units={"sigma_xx": "S", "sigma_yy": "S", "sigma_xy": "S"},
        doc="a layer drying on a substrate: the natural metric contracts isotropically",
    )


def kernel_spec():
    """The committed drying kernel: the declaration's law, derived (natmetric.declaration.law)
    and printed by code generation (natmetric.codegen.declared)."""
    from natmetric.codegen.declared import kernel_spec as spec_of
    from natmetric.declaration.law import derive

    return spec_of(derive(scene()))
