"""natmetric.studies.plane: the free surface of a deposit, the yield stress in shear, walls,
and the natural metric kept at every sample."""

import numpy as np
import pytest

from natmetric.studies.plane import (
    free_surface,
    not_definite,
    shear_yield_stress,
    shear_yield_under_tension,
)


def _slab(n: int = 8):
    """A slab of n label columns 0.1..2.9 and two rows at z = 0.25, 0.75: its top edge is
    1.0 (the top row plus half its distance to the row below)."""
    x = np.tile(np.linspace(0.1, 2.9, n)[:, None], (1, 2))
    z = np.tile(np.array([0.25, 0.75])[None, :], (n, 1))
    return x, z


def test_the_free_surface_is_the_top_edge_bridged_and_zero_beyond_the_ends():
    x, z = _slab()
    bins = np.arange(0.0, 4.0, 0.25)
    h = free_surface(x, z, bins, 0.25)
    assert h[:12] == pytest.approx(1.0) and (h[13:] == 0).all()


def test_a_face_folded_under_the_deposit_does_not_pull_the_surface_down():
    x, z = _slab()
    # the right side, its top corner too, folded under the middle of the deposit, in a
    # bin [1.0, 1.25) that no other top-row point reaches (they are 0.4 apart)
    x[-1, :] = [1.1, 1.15]
    z[-1, :] = [0.02, 0.06]
    bins = np.arange(0.0, 4.0, 0.25)
    h = free_surface(x, z, bins, 0.25)
    inside = (bins + 0.125 > 0.1) & (bins + 0.125 < 2.5)
    assert h[inside] == pytest.approx(1.0)  # bridged over the folded face, not its 0.08


def test_the_yield_stress_in_shear_is_slightly_below_sigma_y():
    assert shear_yield_stress(0.2) == pytest.approx(0.2 * np.sqrt(4.04) / 2.04)
    assert shear_yield_stress(0.0) == 0.0


def test_a_wall_with_a_negative_slip_length_is_refused():
    from natmetric.declaration.registry import declared
    from natmetric.errors import NatmetricInputError
    from natmetric.studies.plane import wall_arrays

    sc = declared("slump")
    walls, kinds = wall_arrays(sc, [(0, 1, 1.0, -0.0625, 0.0), (1, 1, 1.0, 0.0, 0.0)])
    assert kinds == [1, 1] and walls[0, 1] == -0.0625  # U - slip d_U, W = 0
    with pytest.raises(NatmetricInputError, match=r"slip length -0\.1 < 0"):
        wall_arrays(sc, [(0, 1, 1.0, 0.1, 0.0)])  # U + 0.1 d_U


def test_a_sample_where_b_is_not_positive_definite_is_named_with_its_time_and_labels():
    shape = (3, 2, 4)  # [time, xi, zeta]; the last sample not reached (NaN)
    fields = {"bxx": np.ones(shape), "bzz": np.ones(shape), "bxz": np.zeros(shape)}
    for f in fields.values():
        f[2] = np.nan
    times, xi, zeta = np.array([0.0, 1.0, 2.0]), np.array([0.5, 1.5]), np.arange(4) + 0.5
    assert not_definite(fields, times, xi, zeta) == ""
    fields["bxz"][1, 1, 2] = 1.5  # det b = 1 - 2.25 < 0: not a natural metric
    msg = not_definite(fields, times, xi, zeta)
    assert "t = 1 tau0" in msg and "(1.5, 2.5)" in msg


@pytest.mark.parametrize("y", [0.05, 0.2, 0.35])
def test_tension_lowers_the_shear_stress_at_yield_from_steady_shears_own(y):
    import math

    tau = shear_yield_stress(y)
    steady = 2 * tau * tau / math.sqrt(1 - tau * tau)  # b_xx - b_zz of steady shear at tau_Y
    assert shear_yield_under_tension(y, steady) == pytest.approx(tau, rel=1e-12)
    assert shear_yield_under_tension(y, 0.0) == pytest.approx(y / 2 * math.sqrt(4 + y * y))
    assert shear_yield_under_tension(y, y * math.sqrt(4 + y * y)) == pytest.approx(0, abs=1e-7)
    assert shear_yield_under_tension(y, 2 * steady) < tau  # a stretched layer yields sooner
