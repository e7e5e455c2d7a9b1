"""natmetric.symbolic.momentum: (d1) and (BC.TensorP) on states whose answer is known."""

import sympy as sp

from natmetric.symbolic import symbols as sy
from natmetric.symbolic.algebra import compare
from natmetric.symbolic.geometry import LagrangianMap, label_symbols
from natmetric.symbolic.momentum import free_surface_residual, momentum_residual

xi, zeta = label_symbols(2)


def test_hydrostatic_layer_is_in_equilibrium():
    m = LagrangianMap([xi, zeta], [xi, zeta])
    p = sy.rho * sy.G * (sy.H - zeta)
    P = p * m.inverse_metric
    res = momentum_residual(m, P, sy.rho * sp.Matrix([0, -sy.G]))
    assert compare(res, sp.zeros(2, 1)).equal
    bc = free_surface_residual(m, P, zeta - sy.H).subs(zeta, sy.H)
    assert compare(bc, sp.zeros(2, 1)).equal


def test_a_wrong_pressure_gradient_is_not_in_equilibrium():
    m = LagrangianMap([xi, zeta], [xi, zeta])
    P = (2 * sy.rho * sy.G * (sy.H - zeta)) * m.inverse_metric
    res = momentum_residual(m, P, sy.rho * sp.Matrix([0, -sy.G]))
    assert not compare(res, sp.zeros(2, 1)).equal
