"""natmetric.scenes.slump: a block of paste slumps on a wall, against lubrication theory."""

import json
import math

import numpy as np
import pytest
from scipy.optimize import root

from natmetric.cli import main
from natmetric.errors import NatmetricInputError
from natmetric.generated import slump_kernel
from natmetric.scenes.slump.flow import Arrest, fit_approach, run_slump, shear_yield_stress
from natmetric.scenes.slump.params import PARAMS


@pytest.fixture(scope="module")
def short():
    """A coarse block run for 20 tau0: it collapses and spreads."""
    return run_slump(1.0, 1.0, 0.4, 0.05, cells=8, t_end=20.0, samples=20)


@pytest.mark.parametrize("Y", [0.02, 0.1, 0.3])
def test_the_yield_stress_in_shear_is_where_the_point_laws_steady_shear_stops(Y):
    """The steady state of the generated point law in simple shear L = [[0, rate], [0, 0]]
    at a vanishing rate: its shear stress b_xz is Y sqrt(4 + Y^2)/(2 + Y^2), below Y."""
    p = [PARAMS[n].default for n in PARAMS]
    p[list(PARAMS).index("yield")] = Y

    def steady(u, rate):  # on det b = 1; scaled by the rate: O(1) as the rate vanishes
        bzz, bxz = u
        bxx = (1 + bxz * bxz) / bzz
        r = slump_kernel.rates_numpy(bxx, bzz, bxz, 0, 0, 0, 1.0, 0, rate, 0, 0, *p)
        return np.array(r[1:]) / rate

    s0 = 1.05 * Y  # a guess above yield: the flowing branch
    _, bxz = root(steady, [math.sqrt(1 - s0 * s0), s0], args=(1e-9,), method="hybr",
                    tol=1e-14).x  # fmt: skip
    assert bxz == pytest.approx(shear_yield_stress(Y), rel=1e-3)  # the root's precision
    if Y >= 0.1:  # the check tells tau_Y from Y (3 Y^2 / 8 apart)
        assert bxz != pytest.approx(Y, rel=1e-3)
    assert shear_yield_stress(Y) < Y


def test_the_arrested_state_holds_the_blocks_area_and_the_base_stress_balance():
    th = Arrest.of(1.0, 1.0, 0.4, 0.02)
    assert 4 / 3 * th.h_max * th.x_f == pytest.approx(2 * 1.0 * 1.0, rel=1e-12)
    x = np.linspace(0, th.x_f * 0.99, 50)
    h = th.profile(x)
    dh = np.gradient(h, x)
    tau = shear_yield_stress(0.02)
    assert np.allclose(0.4 * h[5:-5] * np.abs(dh[5:-5]), tau, rtol=1e-2)  # rho g h |h'| = tau_Y
    assert th.profile(np.array([th.x_f + 1]))[0] == 0


def test_the_block_spreads_keeping_its_area_and_nothing_is_nan(short):
    s = short.summary()
    assert s["status"] == "ok" and s["unresolved"] is None
    assert s["area_drift"] < 1e-3 and s["max_j_error"] < 1e-2
    assert short.runout[-1] > 1.2 and short.height[-1] < 0.95  # it slumped
    assert all(np.isfinite(v) for v in (short.runout[-1], short.height[-1]))
    assert s["reynolds"] == pytest.approx(short.run.budget[4] * 1.0)
    assert 0 < s["largest_strain"] < 20
    # the energy budget closes to the transfers' few per cent
    assert abs(s["energy_residual"]) < 0.1
    json.dumps(s)  # plain numbers, None where undefined


def test_the_run_as_a_cf_dataset(short):
    ds = short.to_dataset()
    assert ds["x"].dims == ("time", "xi", "zeta") and ds["h"].dims == ("time", "x_bin")
    assert ds.attrs["Conventions"].startswith("CF-")
    assert ds["runout_history"].dims == ("time",)
    assert ds["runout"].attrs["long_name"].startswith("runout")
    assert float(ds["runout_theory"]) == pytest.approx(short.theory.x_f)
    assert np.isfinite(ds["z"].values).all()


def test_the_figure_draws_without_layout_problems(short, tmp_path):
    from natmetric.scenes.slump.figures import slump_figure
    from natmetric.studies.figures import layout_problems

    fig = slump_figure(short, tmp_path / "slump.png")
    assert (tmp_path / "slump.png").stat().st_size > 10_000
    assert layout_problems(fig) == []


def test_a_grid_too_small_for_the_flow_stops_unresolved_saying_where():
    from natmetric.declaration.registry import declared
    from natmetric.studies.plane import run_plane

    sc = declared("slump")
    r = run_plane(sc, sc.values({"yield": 0.01}), 30.0, cells=4, reach=(0.3, 0.2), samples=30,
                  committed=True)  # fmt: skip
    assert r.status == "unresolved"
    assert "left the grid" in r.unresolved and "labels (xi, zeta)" in r.unresolved
    assert r.summary()["t_reached"] < 30.0
    assert np.isfinite(r.x[: r.reached]).all()


def test_a_soft_bulk_modulus_is_refused_as_unresolved_not_reported():
    """kappa = 10 with rho g H0 = 0.9: |J - 1| passes 0.1 as the block is compressed."""
    from natmetric.declaration.registry import declared
    from natmetric.studies.plane import run_plane

    sc = declared("slump")
    r = run_plane(sc, sc.values({"kappa": 10.0, "gravity": 3.0, "yield": 0.5}), 5.0, cells=4,
                  samples=5, committed=True)  # fmt: skip
    assert r.status == "unresolved" and "|J - 1|" in r.unresolved


def test_the_approach_fit_recovers_a_known_power_law():
    t = np.linspace(100, 1000, 50)
    fit = fit_approach(t, 3.0 - 20.0 * t**-0.8)
    assert fit == pytest.approx((3.0, 20.0, 0.8), rel=1e-4)
    assert fit_approach(t[:3], t[:3]) is None


def test_slump_bad_input_is_refused_before_running(capsys):
    with pytest.raises(NatmetricInputError, match="rho g H0"):
        run_slump(2.0, 1.0, 0.6, 0.02)
    with pytest.raises(NatmetricInputError, match="never stops"):
        run_slump(1.0, 1.0, 0.4, 0.0)
    assert main(["slump", "--cells", "2"]) == 2
    assert "cells" in capsys.readouterr().err
    assert main(["slump", "--kappa", "1"]) == 2


def test_slump_and_run_from_the_command_line(capsys, tmp_path):
    out = tmp_path / "slump.nc"
    assert main(["slump", "--t-end", "2", "--cells", "4", "--samples", "4", "--json",
                 "--out", str(out)]) == 0  # fmt: skip
    data = json.loads(capsys.readouterr().out)
    assert data["status"] == "ok" and data["runout_theory"] > 2 and out.exists()
    assert main(["run", "slump", "--set", "t_end=2", "--cells", "4", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["status"] == "ok" and data["particles"] == 64
    assert math.isfinite(data["area_drift"])


def test_a_block_in_metres_of_a_fitted_material_runs_converted_at_the_edge(capsys, tmp_path):
    """S = 1000 Pa, sigma_Y = 12 Pa, eta_p = 10 Pa s, rho = 1500 kg/m^3: l0 = 8.2 mm; a
    block 2 cm high is h = 2.45 l0 with rho g H0 = 0.29 S."""
    from natmetric.scenes.slump.flow import model_inputs
    from natmetric.studies.units import Material

    fit = {"parameters": {"S": 1000.0, "sigma_Y": 12.0, "eta_p": 10.0}}
    path = tmp_path / "fit.json"
    path.write_text(json.dumps(fit))
    m = Material(**fit["parameters"])
    given = model_inputs(m, 1500.0, 0.02, 0.02)
    l0 = 10.0 / math.sqrt(1500.0 * 1000.0)
    assert given["h"] == pytest.approx(0.02 / l0) and given["yield_"] == 0.012
    assert given["gravity"] * given["h"] == pytest.approx(1500 * 9.80665 * 0.02 / 1000)
    out = tmp_path / "si.nc"
    assert main(["slump", "--fit", str(path), "--density", "1500", "--height-m", "0.02",
                 "--half-width-m", "0.02", "--t-end", "2", "--cells", "4", "--samples", "2",
                 "--json", "--out", str(out)]) == 0  # fmt: skip
    data = json.loads(capsys.readouterr().out)
    assert data["l0_m"] == pytest.approx(l0)
    assert data["runout_theory_m"] == pytest.approx(data["runout_theory"] * l0)
    import xarray as xr

    with xr.open_dataset(out) as ds:
        assert "x_m" in ds and ds["x_m"].attrs["units"] == "m"
    assert main(["slump", "--height-m", "0.02"]) == 2  # metres need the material


def test_a_runs_numbers_do_not_depend_on_its_threads():
    """The particles are scattered into P2G_CHUNKS grids whatever the thread count, so one
    and two threads give the same numbers, bit for bit."""
    import numba

    from natmetric.declaration.registry import declared
    from natmetric.studies.plane import run_plane

    sc = declared("slump")
    runs = [run_plane(sc, sc.values({"t_end": 3.0}), 3.0, cells=4, samples=3, committed=True,
                      threads=t) for t in sorted({1, min(2, numba.get_num_threads())})]  # fmt: skip
    assert all(np.array_equal(r.x, runs[0].x) and np.array_equal(r.fields["bxz"],
                                                                  runs[0].fields["bxz"])
               for r in runs)  # fmt: skip
    with pytest.raises(NatmetricInputError, match="threads"):
        run_plane(sc, sc.values({}), 1.0, cells=4, committed=True, threads=0)
