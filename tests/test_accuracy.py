"""natmetric.accuracy: the resolution a target accuracy asks for, and that it holds."""

import pytest

from natmetric import NatmetricInputError
from natmetric.accuracy import DEFAULT_ACCURACY, cells_for, predicted_error
from natmetric.slope_flow import SlopeCase, run_slope


def test_cells_grow_as_the_target_tightens_and_thick_layers_need_more():
    assert cells_for(1.0, 0.1) < cells_for(1.0, 0.03) < cells_for(1.0, 0.01)
    assert cells_for(8.0) > cells_for(1.0)
    for h in (0.2, 1.0, 8.0):
        assert predicted_error(h, cells_for(h)) <= DEFAULT_ACCURACY
        assert predicted_error(h, cells_for(h) - 1) > DEFAULT_ACCURACY or cells_for(h) == 16
    assert SlopeCase(h=2, forcing=0.5, yield_=0.3).cells == cells_for(2.0)
    assert SlopeCase(h=2, forcing=0.5, yield_=0.3, accuracy=0.01).cells == cells_for(2.0, 0.01)


@pytest.mark.parametrize("tol", [0.0, -1.0, 0.9, float("nan")])
def test_bad_accuracy_is_refused(tol):
    with pytest.raises(NatmetricInputError, match="--accuracy"):
        cells_for(1.0, tol)


def test_cells_and_accuracy_together_are_refused():
    with pytest.raises(NatmetricInputError, match="not both"):
        SlopeCase(h=1, forcing=0.5, yield_=0.3, cells=40, accuracy=0.03)


def test_the_target_holds_where_the_residual_error_is_largest():
    """The unsteady regime (x = 0.66), the worst of the calibration sample at 40 cells:
    at the default accuracy the residual alpha is within 3 % of a 640-cell run, while
    a quarter of those cells misses it (the check can fail)."""
    kw = dict(h=2.25, forcing=0.0636, yield_=0.0963)
    ref = run_slope(SlopeCase(**kw, cells=640), energy=False).alpha_max_residual
    chosen = SlopeCase(**kw)
    err = abs(run_slope(chosen, energy=False).alpha_max_residual / ref - 1)
    assert err < DEFAULT_ACCURACY
    coarse = SlopeCase(**kw, cells=chosen.cells // 4)
    assert abs(run_slope(coarse, energy=False).alpha_max_residual / ref - 1) > err
