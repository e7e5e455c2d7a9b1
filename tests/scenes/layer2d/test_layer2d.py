"""natmetric.scenes.layer2d: the slope's layer on the 2-D solver against the 1-D column."""

import json

import pytest

from natmetric.cli import main
from natmetric.scenes.layer2d.flow import _yield_height, run_layer2d


@pytest.fixture(scope="module")
def coarse():
    return run_layer2d(t_star=50.0, t_end=100.0, cells=15, columns=4)


def test_a_layer_uniform_in_xi_stays_uniform_and_yields_where_the_column_does(coarse):
    s = coarse.summary()
    assert s["status"] == "ok" and s["area_drift"] < 1e-2
    assert s["xi_spread_2d"] < 1e-6  # uniform in xi to round-off
    dz = 5.0 / 15
    assert abs(s["yield_height_2d"] - s["yield_height_column"]) < dz  # within one cell
    # the forced flow is the column's to a few per cent in the bulk; the wall value
    # carries the material point method's boundary-layer error (the docs' table)
    assert abs(s["alpha_max_residual_error"]) < 0.2
    assert s["largest_strain"] > 5  # sustained shear: no tangling


def test_the_yield_height_interpolates_where_eps_falls_below_yield():
    import numpy as np

    z = np.array([0.0, 1.0, 2.0, 3.0])
    eps = np.array([0.2, 0.1, 0.05, 0.0])
    assert _yield_height(z, eps, 0.3) == pytest.approx(1.0 + 0.01 / 0.05)  # 0.09 at z = 1.2
    assert _yield_height(z, eps * 0, 0.3) == 0.0
    assert _yield_height(z, eps + 1, 0.3) == 3.0


def test_layer2d_from_the_command_line(capsys):
    assert main(["layer2d", "--cells", "8", "--columns", "2", "--t-star", "4", "--t-end", "8",
                 "--json"]) == 0  # fmt: skip
    data = json.loads(capsys.readouterr().out)
    assert data["status"] == "ok" and "alpha_wall_forced_column" in data
