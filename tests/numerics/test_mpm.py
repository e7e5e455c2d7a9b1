"""natmetric.numerics.mpm: the B-spline weights, their gradient and the wall's parabola."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from natmetric.numerics.mpm import _slopes, _wall_value, _weights

offsets = st.floats(0.5, 1.4999)
coefficients = st.floats(-3.0, 3.0)


def _field(f, a, b, c):
    """v(z) = a + b z + c z^2 at the three nodes around a point at offset f (in cells)."""
    z = np.arange(3.0) - f  # the nodes relative to the point
    return a + b * z + c * z * z


@settings(deadline=None)  # the first call compiles
@given(offsets, coefficients, coefficients, coefficients)
def test_the_b_spline_gradient_is_exact_for_a_parabola(f, a, b, c):
    v = _field(f, a, b, c)
    assert sum(np.array(_weights(f))) == pytest.approx(1.0)
    assert float(np.dot(_slopes(f), v)) == pytest.approx(b, abs=1e-12)  # v'(0) = b


def test_apics_affine_gradient_is_not_exact_for_a_parabola():
    # the reason the law takes the B-splines' gradient: C = 4 sum w v (x_i - x_p) errs by
    # 3/32 v'' dx, a term that changes sign with the point's place in its cell
    errs = []
    for f in (0.75, 1.25):
        w, z = np.array(_weights(f)), np.arange(3.0) - f
        errs.append(4 * np.dot(w * _field(f, 0.0, 1.0, 1.0), z) - 1.0)
    assert errs[0] == pytest.approx(-errs[1]) and abs(errs[0]) == pytest.approx(3 / 16)


@settings(deadline=None)
@given(st.floats(0.0, 2.0), st.floats(-2.0, 2.0), st.floats(0.05, 1.0))
def test_the_walls_value_puts_a_navier_parabola_on_its_condition(slip, c, dx):
    # v = a + b z + c z^2 with a = slip * b (U - slip dU/dz = 0 at z = 0): the condition
    # read on the parabola through the wall and the two rows above gives a back exactly
    b = 1.0
    a = slip * b
    v1, v2 = a + b * dx + c * dx**2, a + 2 * b * dx + 4 * c * dx**2
    cond = np.array([1.0, -slip, 0.0])
    assert _wall_value(1, cond, v1, v2, dx, True) == pytest.approx(a, abs=1e-12)
    assert _wall_value(2, cond, v1, v2, dx, True) == v1  # no normal gradient


@settings(deadline=None)
@given(st.floats(0.0, 10.0), st.floats(0.05, 1.0))
def test_a_film_one_row_thick_reads_its_wall_on_a_line_not_on_an_empty_row(slip, dx):
    # a plug U = 1 whose second row is empty (its velocity 0, not the paste's): the line
    # through the wall and the first row keeps the wall's value between 0 and the paste's
    cond = np.array([1.0, -slip, 0.0])
    wall = _wall_value(1, cond, 1.0, 0.0, dx, False)
    assert 0.0 <= wall <= 1.0
    assert wall == pytest.approx(slip / (slip + dx))  # U = slip (1 - U)/dx
