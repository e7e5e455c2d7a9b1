"""natmetric.scenes.layer2d: the slope's layer on the 2-D solver against the 1-D column."""

import json

import pytest

from natmetric.cli import main
from natmetric.scenes.layer2d.flow import _yield_height, run_layer2d


@pytest.fixture(scope="module")
def coarse():
    # Fig. E's layer forced for T* = 50, 30 cells across (dx = h/30), kappa = 200 S
    return run_layer2d(t_star=50.0, t_end=100.0, cells=30, columns=2, kappa=200.0)


def test_a_layer_uniform_in_xi_stays_uniform_and_yields_where_the_column_does(coarse):
    s = coarse.summary()
    assert s["status"] == "ok" and s["area_drift"] < 1e-2
    assert s["xi_spread_2d"] < 1e-6  # uniform in xi to round-off
    dz = 5.0 / 30
    assert abs(s["yield_height_2d"] - s["yield_height_column"]) < dz  # within one cell
    assert s["largest_strain"] > 5  # sustained shear: no tangling


def test_the_layer_reduces_to_the_columns_fig_e_observables(coarse):
    # the wall's value of alpha while forced, and the residual alpha, within 1 % at 30
    # cells (the docs' table: 0.12 % and 0.65 % at 90 cells, kappa = 800 S)
    s = coarse.summary()
    assert abs(s["alpha_wall_forced_error"]) < 0.01
    assert abs(s["alpha_max_residual_error"]) < 0.01
    assert s["max_j_error"] < 3e-3


def test_the_two_rows_of_points_in_a_cell_shear_alike(coarse):
    # the velocity gradient of the B-splines is exact for a parabolic profile: no odd-even
    # pattern between the rows of a cell (APIC's C would give +-0.5 % in alpha)
    import numpy as np

    r = coarse.run
    forced = (r.times >= 25.0) & (r.times <= 37.5)
    alpha = -np.log(r.fields["bzz"])[forced].mean(axis=(0, 1))
    step = np.diff(alpha[:12])  # from row to row: smooth, not alternating
    kink = np.abs(step[1:-1] - 0.5 * (step[:-2] + step[2:]))
    assert kink.max() < 0.1 * np.abs(step).mean()


def test_the_residual_alpha_is_smooth_next_to_the_wall(coarse):
    # J-bar over cells from one row of nodes to the next: over cells centred on the rows
    # instead, a pattern of two cells' wavelength grows in the residual near the wall
    # (its largest second difference over the lowest 16 rows 1.3e-3 here, against 4e-4;
    # +-0.007 in alpha at 90 cells)
    import numpy as np

    r = coarse.run
    alpha = -np.log(r.fields["bzz"][r.reached - 1]).mean(axis=0)
    assert np.abs(np.diff(alpha[:16], 2)).max() < 8e-4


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


def test_a_layer_in_metres_on_a_slope_runs_converted_at_the_edge(capsys, tmp_path):
    """S = 1000 Pa, sigma_Y = 300 Pa, eta_p = 10 Pa s, rho = 1500 kg/m^3 (l0 = 8.2 mm): a
    layer 4 cm thick at 1.2 rad has the wall stress rho g sin(theta) H = 548 Pa, 0.55 S."""
    import math

    path = tmp_path / "fit.json"
    path.write_text(json.dumps({"parameters": {"S": 1000.0, "sigma_Y": 300.0, "eta_p": 10.0}}))
    argv = ["layer2d", "--fit", str(path), "--density", "1500", "--thickness-m", "0.04",
            "--angle", "1.2", "--cells", "8", "--columns", "2", "--t-star", "4",
            "--t-end", "8", "--json"]  # fmt: skip
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    l0 = 10.0 / math.sqrt(1500.0 * 1000.0)
    assert data["l0_m"] == pytest.approx(l0) and data["thickness_m"] == pytest.approx(0.04)
    assert data["forcing_pa"] == pytest.approx(1500 * 9.80665 * math.sin(1.2) * 0.04)
    assert data["yield_height_2d_m"] == pytest.approx(data["yield_height_2d"] * l0)


def test_a_layer_in_metres_needs_its_angle_and_a_forcing_in_range(capsys, tmp_path):
    path = tmp_path / "fit.json"
    path.write_text(json.dumps({"parameters": {"S": 1000.0, "sigma_Y": 300.0, "eta_p": 10.0}}))
    assert main(["layer2d", "--fit", str(path), "--thickness-m", "0.04"]) == 2
    assert "also needs --density, --angle" in capsys.readouterr().err  # every one missing
    base = ["layer2d", "--fit", str(path), "--density", "1500", "--thickness-m", "0.04"]
    assert main([*base, "--angle", "2"]) == 2
    assert "(0, 1.5]" in capsys.readouterr().err
    base[-1] = "0.1"  # 10 cm at 1.2 rad: rho g sin(theta) H = 1.37 S, beyond S
    assert main([*base, "--angle", "1.2"]) == 2
    assert "runs away" in capsys.readouterr().err


def _top_speed(ratio: float, cells: int) -> float:
    """The top row's mean speed over t = 280 to 300 of the periodic layer h = 0.8
    (sigma_Y/S = 0.2, kappa = 100 S, 2 label columns) held at a wall stress of ``ratio``
    tau_Y from rest: its displacement unwrapped across the period (the elastic ringing of
    the start has died down by then)."""
    from natmetric.declaration.registry import declared
    from natmetric.studies.plane import run_plane, shear_yield_stress

    h = 0.8
    span = 2 * h / cells
    sc = declared("layer2d")
    vals = sc.values({"h": h, "width": span, "forcing": ratio * shear_yield_stress(0.2),
                      "yield": 0.2, "t_star": 1e6, "kappa": 100.0, "t_end": 300.0})
    r = run_plane(sc, vals, 300.0, cells=cells, samples=60, committed=True)
    assert r.status == "ok"
    d = (r.x[-1, :, -1] - r.x[-5, :, -1] + span / 2) % span - span / 2
    return float(d.mean() / (r.times[-1] - r.times[-5]))


def test_a_layer_flows_above_its_yield_thickness_and_stops_below_it_on_four_cells():
    # the wall midway between two rows of nodes: the first cell's points carry the wall's
    # stress, so the layer yields at its yield thickness tau_Y/(rho G_x) even at 4 cells
    # across (with the former wall, a row of nodes pinned on it that took the weight
    # within dx/2, this layer stopped at 1.04 tau_Y, 4e-6 l0/tau0; the 1-D column flows
    # at 1.3e-4)
    assert _top_speed(1.04, 4) > 5e-5
    assert abs(_top_speed(0.96, 4)) < 5e-6
