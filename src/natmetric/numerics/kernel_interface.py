"""The functions every generated kernel module defines, as the templates call them.

The integrator templates (:mod:`.richtmyer`, :mod:`.rk4`) import these names
from here so that they are plain, importable Python; in a generated module
the kernel defines them above the copied template.  Calling a stub is an error.
"""

from __future__ import annotations


def _generated_only(name: str):
    raise NotImplementedError(f"{name} is defined by a generated kernel module")


def rates_into(q, dq, p, out):
    """d_t q at one node from the fields q, their d/dzeta dq and the parameters p."""
    _generated_only("rates_into")


def interior(q, half, new, dz, dt, p):
    """Richtmyer's midpoint and interior stages over a column, fields unrolled."""
    _generated_only("interior")


def apply_boundary(q, side, p):
    """Set the fields the boundary conditions fix at the bottom (side 0) or top node q."""
    _generated_only("apply_boundary")


def wave_speed(q, p):
    """The largest characteristic speed at a node (the Courant check)."""
    _generated_only("wave_speed")


def budget_into(q, p, out):
    """The energy densities at a node, in the order of the module's BUDGET."""
    _generated_only("budget_into")


def point_rates(b0, b1, b2, lxx, lxz, lzx, lzz, p):
    """d_t of the natural left tensor (b_xx, b_zz, b_xz) at a material point whose
    velocity gradient is L (2-D label scenes), the scene's parameters p."""
    _generated_only("point_rates")


def deviatoric_stress(b0, b1, b2):
    """The deviatoric Cauchy stress (s_xx, s_xz, s_zz) of (e6) at b = (b_xx, b_zz, b_xz)."""
    _generated_only("deviatoric_stress")


def stored_energy(b0, b1, b2):
    """The elastic energy per unit volume at b = (b_xx, b_zz, b_xz)."""
    _generated_only("stored_energy")


def body_force(p):
    """The body force per unit volume (G_x, G_z) with the scene's parameters p."""
    _generated_only("body_force")
