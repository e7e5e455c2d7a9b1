"""natmetric.symbolic.geometry: the slope map (u1), explicit maps, and bad input."""

import pytest
import sympy as sp

from natmetric import LabelCountError, SingularMapError
from natmetric.symbolic.algebra import compare
from natmetric.symbolic.geometry import LagrangianMap, T, generic_map, label_symbols

xi, zeta = label_symbols(2)


def test_slope_map_metric_is_u3():
    X = sp.Function("X")(zeta, T)
    m = LagrangianMap([xi + X, zeta], [xi, zeta])
    Xp = X.diff(zeta)
    assert compare(m.metric, sp.Matrix([[1, Xp], [Xp, 1 + Xp**2]])).equal
    assert compare(m.inverse_metric, sp.Matrix([[1 + Xp**2, -Xp], [-Xp, 1]])).equal
    assert compare(m.velocity, sp.Matrix([X.diff(T), 0])).equal


def test_christoffel_routes_agree_on_an_explicit_polar_like_map():
    m = LagrangianMap([xi * sp.cos(zeta), xi * sp.sin(zeta)], [xi, zeta], None)
    assert compare(m.christoffel, m.christoffel_from_metric).equal
    # polar coordinates: Gamma^xi_zeta,zeta = -xi, Gamma^zeta_xi,zeta = 1/xi
    assert sp.simplify(m.christoffel[0][1, 1] + xi) == 0
    assert sp.simplify(m.christoffel[1][0, 1] - 1 / xi) == 0


def test_dimension_one_works():
    (x1,) = label_symbols(1)
    m = LagrangianMap([x1**3 + x1], [x1], None)
    assert sp.simplify(m.inverse_metric[0, 0] * m.metric[0, 0] - 1) == 0


def test_singular_map_is_rejected_with_a_clear_message():
    with pytest.raises(SingularMapError, match="Jacobian"):
        LagrangianMap([xi + zeta, xi + zeta], [xi, zeta])
    with pytest.raises(SingularMapError, match="Jacobian"):  # zero only after simplification
        LagrangianMap([sp.sin(2 * xi) + zeta, 2 * sp.sin(xi) * sp.cos(xi) + zeta], [xi, zeta])


@pytest.mark.parametrize(
    ("r", "labels", "match"),
    [
        (["xi", "zeta", "xi"], ["xi", "zeta"], "3 Cartesian components but 2 labels"),
        (["xi"], ["xi", "zeta"], "1 Cartesian components but 2 labels"),
        (["a", "b", "c", "d"], ["a", "b", "c", "d"], "1, 2 or 3 labels"),
        (["xi", "xi"], ["xi", "xi"], "distinct"),
    ],
)
def test_label_count_mismatch_is_rejected(r, labels, match):
    with pytest.raises(LabelCountError, match=match):
        LagrangianMap([sp.Symbol(s) for s in r], [sp.Symbol(s) for s in labels])


def test_generic_map_has_time_and_n_d_components():
    m = generic_map(3)
    assert m.n_d == 3 and m.t == T and len(m.r) == 3
    with pytest.raises(ValueError, match="kind"):
        m.to_cartesian(sp.eye(3), kind="mixed")
    with pytest.raises(ValueError, match="no time"):
        _ = generic_map(2, time=False).velocity
