"""The momentum equation (d1) and the free-surface condition (BC.TensorP).

(d1): rho (d_t v^i + v^j nabla_j v^i) = -nabla_j P^ij + F^i, in contravariant
components.  Projecting on the local basis d_k r (multiplying by g_ki) gives
the paper's component equations, e.g. (EqM.x) and (EqM.z) for the slope.
"""

from __future__ import annotations

import sympy as sp

from natmetric.symbolic import symbols as sy
from natmetric.symbolic.geometry import LagrangianMap


def momentum_residual(
    geom: LagrangianMap, P: sp.MatrixBase, body_force: sp.MatrixBase, rho: sp.Expr = sy.rho
) -> sp.Matrix:
    """Contravariant residual rho a^i + nabla_j P^ij - F^i of (d1); zero on solutions.

    ``body_force`` is the Cartesian force density F (e.g. rho G, (Gravity)).
    """
    force = geom.contravariant(sp.Matrix(body_force))
    return rho * geom.acceleration + geom.divergence(P) - force


def project_on_basis(geom: LagrangianMap, contravariant: sp.MatrixBase) -> sp.Matrix:
    """Components d_k r . (f^i d_i r) = g_ki f^i: (d1) "multiplied by d_k r"."""
    return geom.metric * sp.Matrix(contravariant)


def free_surface_residual(
    geom: LagrangianMap, P: sp.MatrixBase, surface: sp.Expr, p_atm: sp.Expr = 0
) -> sp.Matrix:
    """P^ij n_j - p_atm g^ij n_j with n_j = d_j(surface), (BC.TensorP).

    ``surface`` is a function of the labels vanishing on the free surface, e.g.
    z - H; it is evaluated on the surface by the caller.
    """
    n_cov = sp.Matrix([sp.diff(surface, x) for x in geom.labels])
    return sp.Matrix(P) * n_cov - p_atm * geom.inverse_metric * n_cov
