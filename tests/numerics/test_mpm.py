"""natmetric.numerics.mpm: the B-spline weights, their gradient and the wall's condition."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from natmetric.numerics.mpm import _ghosts, _slopes, _wall_value, _weights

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
@given(st.floats(0.0, 2.0), st.floats(-2.0, 2.0), st.floats(-2.0, 2.0), st.floats(0.05, 1.0))
def test_the_wall_holds_its_navier_condition_exactly_on_the_b_spline_field(slip, v1, v2, dx):
    # the wall midway between the ghost row (-dx/2) and the first row (dx/2): the
    # B-spline field at z = 0 reads only those two rows (weights 1/2, slopes -+1/dx), so
    # with the ghosts the odd image about the wall's value, U - slip dU/dz = 0 holds at
    # z = 0 exactly for any rows above
    cond = np.array([1.0, -slip, 0.0])
    wall = _wall_value(1, cond, v1, dx)
    g1, g2 = _ghosts(1, wall, v1, v2)
    wx = _weights(1.5)  # a point at z = 0: offset 1.5 cells from the ghost row at -3 dx/2
    sx = _slopes(1.5)
    field = (g2, g1, v1)
    value = sum(w * f for w, f in zip(wx, field, strict=True))
    slope = sum(s * f for s, f in zip(sx, field, strict=True)) / dx
    assert value == pytest.approx(wall, abs=1e-12)
    assert value - slip * slope == pytest.approx(0.0, abs=1e-9)
    assert _wall_value(2, cond, v1, dx) == v1  # no normal gradient
    assert _ghosts(2, wall, v1, v2) == (v1, v2)  # the even image


@settings(deadline=None)
@given(st.floats(0.0, 10.0), st.floats(0.05, 1.0))
def test_a_slipping_walls_value_lies_between_rest_and_the_first_rows(slip, dx):
    # a plug U = 1 over the wall: the wall slips at slip/(slip + dx/2) of its speed, never
    # beyond it (the second row, empty or not, does not enter)
    cond = np.array([1.0, -slip, 0.0])
    wall = _wall_value(1, cond, 1.0, dx)
    assert 0.0 <= wall <= 1.0
    assert wall == pytest.approx(slip / (slip + 0.5 * dx))  # U = 2 slip (1 - U)/dx


@pytest.mark.parametrize("crowd", [False, True])
def test_the_walls_mean_traction_counts_the_mirror_image_at_a_symmetry_line(crowd):
    """The slump's block, mirrored about x = 0: the ghost columns' share of the wall's
    quadrature is folded onto the real columns with the matter, so that on the solver's
    lattice of points the wall's mean traction is the sum's column by column (the
    quadrature 1 there too), and crowded toward the wall it is the paste's own stress:
    the summed traction over the quadrature's."""
    import math

    from natmetric.declaration.registry import committed_kernel, declared
    from natmetric.numerics.mpm import GHOST
    from natmetric.studies.plane import _particles

    sc = declared("slump")
    vals = sc.values({"t_end": 1.0})
    kernel = committed_kernel(sc).module
    got = {}
    for traction in ("sum", "mean"):
        P, G, _, _, dx, _, _ = _particles(kernel, sc, vals, 4, (0.5, 0.5),
                                          wall_traction=traction)  # fmt: skip
        P.q[:, 0] = P.q[:, 1] = math.sqrt(1 + 0.04)
        P.q[:, 2] = 0.2  # uniform simple shear, det b = 1
        if crowd:
            first = P.x[:, 1] < dx
            P.x[first, 1] *= 0.5
        kernel.p2g(P, G, 1e-3)
        kernel.grid_update(G, 1e-3, 0.0, 0.0, 0.0)
        quadrature = G.held[0][:, 1].copy()  # the mirror's folded in
        got[traction] = G.nodes[0][GHOST + 1:, GHOST:, 0].sum(axis=1)  # the wall's, x > 0
    q = quadrature[GHOST + 1:]
    x = np.arange(1, len(q) + 1) * dx
    inside = x + 1.5 * dx <= vals["width"]  # the columns whose points all lie in the block
    assert inside.sum() == 2  # x = dx, whose points reach across the line, and 2 dx
    if crowd:
        assert q[inside].min() > 1.2
    else:
        assert np.allclose(q[inside], 1.0, rtol=1e-12, atol=0.0)
    # the mean: the paste's own stress, the sum over the quadrature
    assert np.allclose(got["mean"][inside], got["sum"][inside] / q[inside], rtol=1e-9,
                       atol=0.0)  # fmt: skip
    assert (got["sum"][inside] < 0).all()  # the wall holds the paste back
