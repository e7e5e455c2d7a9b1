"""natmetric.studies.plane.Inflow: a supply at the upstream end of a 2-D run (the grid's
reservoir held at the steady layer's velocity profile, natmetric.numerics.mpm), its
flux, its cut, and the wall's value of a layer over some of its labels."""

import math

import numpy as np
import pytest

from natmetric.declaration.registry import declared
from natmetric.errors import NatmetricInputError
from natmetric.studies.lubrication import ShallowLayer
from natmetric.studies.plane import Inflow, run_plane, wall_value

#: a layer 1 thick at the Fig. E forcing ratio (rho G_x H = 0.6 S, sigma_Y/S = 0.3)
H, ANGLE, YIELD = 1.0, 0.3, 0.3
GRAVITY = 0.6 / math.sin(ANGLE)
LAYER = ShallowLayer(0.6, GRAVITY * math.cos(ANGLE), YIELD)
T_CUT, T_END = 20.0, 30.0


def _fed(cells: int = 8, t_end: float = T_END, t_cut: float = T_CUT, gate: float = 4.0):
    sc = declared("incline")
    vals = sc.values({"h": H, "length": gate + 6.0, "gravity": GRAVITY, "angle": ANGLE,
                      "yield": YIELD, "kappa": 200.0, "slip": 0.0, "t_end": t_end})  # fmt: skip
    inflow = Inflow(gate=gate, t_cut=t_cut, profile=lambda z: LAYER.profile(H, z))
    return run_plane(sc, vals, t_end, cells=cells, reach=(20.0, 0.6), samples=6,
                     committed=True, inflow=inflow), vals  # fmt: skip


@pytest.fixture(scope="module")
def fed():
    return _fed()


def test_the_reservoir_moves_at_the_steady_profile_and_feeds_the_steady_flux(fed):
    run, vals = fed
    k = int(np.argmin(np.abs(run.times - T_CUT)))  # the last sample before the cut
    gate = 4.0
    # the points that stayed well inside the reservoir moved by u(z) t
    x0, z0 = run.x[0], run.z[0]
    inside = (run.x[k] < gate - 2 * run.dx) & (x0 > 2 * run.dx)
    moved = (run.x[k] - x0)[inside]
    expected = LAYER.profile(H, z0[inside]) * run.times[k]
    top = z0[inside] > 0.75 * H  # the plug moves as one
    assert moved[top] == pytest.approx(expected[top], rel=1e-9)
    # the sheared part within 2 % of the plug's motion (the quadratic B-splines smooth u)
    assert np.abs(moved - expected).max() < 0.02 * expected.max()
    assert np.abs(run.z[k] - z0)[inside].max() < 0.02 * H  # W = 0 in the reservoir
    # the paste past the gate grows at the steady layer's flux q
    area = H * vals["length"] / run.x[0].size
    past = [np.sum(run.x[j] > gate) * area for j in range(k + 1)]
    q, _ = LAYER.flux(H, LAYER.g_x)
    assert (past[k] - past[1]) / (run.times[k] - run.times[1]) == pytest.approx(float(q),
                                                                                rel=0.015)


def test_the_cut_takes_the_reservoir_away_and_the_layer_runs_on(fed):
    run, _ = fed
    k = int(np.argmin(np.abs(run.times - T_CUT)))
    gone = run.x[k] < 4.0  # upstream of the gate at the cut
    assert gone.any() and not gone.all()
    assert np.isnan(run.x[k + 1][gone]).all() and np.isfinite(run.x[k + 1][~gone]).all()
    assert np.isfinite(run.x[-1][~gone]).all() and np.nanmin(run.x[-1]) >= 4.0 - run.dx
    s = run.summary()
    assert s["status"] == "ok" and s["t_reached"] == T_END
    assert s["energy_residual"] is None  # the supply's work is not in the budget
    assert s["area_drift"] < 0.01  # counted from the cut, not across it
    assert run.area[k + 1] < 0.9 * run.area[k]


def test_a_supply_the_run_cannot_hold_is_refused():
    with pytest.raises(NatmetricInputError, match="t_cut"):
        _fed(t_cut=12.5)  # not an output time (multiples of 5)
    with pytest.raises(NatmetricInputError, match="gate"):
        _fed(gate=-1.0)
    sc = declared("layer2d")
    vals = sc.values({"h": 1.0, "width": 0.5, "forcing": 0.6, "yield": 0.3, "t_star": 10.0,
                      "kappa": 200.0, "t_end": 10.0})  # fmt: skip
    with pytest.raises(NatmetricInputError, match="free upstream end"):
        run_plane(sc, vals, 10.0, cells=4, samples=2, committed=True,
                  inflow=Inflow(gate=0.2, t_cut=5.0, profile=np.zeros_like))  # fmt: skip


def test_the_wall_value_is_the_quadratic_through_the_rows_over_the_labels_given():
    z = np.tile((np.arange(10) + 0.5) * 0.1, (6, 1))
    field = 0.3 - 0.5 * z + 0.7 * z * z  # a quadratic profile: its value at the wall exactly
    assert wall_value(z, field) == pytest.approx(0.3, rel=1e-12)
    where = np.zeros(z.shape, dtype=bool)
    where[2:4] = True
    field[:2] += 1.0  # labels left out do not count
    assert wall_value(z, field, where) == pytest.approx(0.3, rel=1e-12)
    where[:, 4] = False  # a wall row with no label: not known
    assert math.isnan(wall_value(z, field, where))
