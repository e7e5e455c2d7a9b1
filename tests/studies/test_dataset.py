"""natmetric.studies.dataset: runs as Datasets that describe themselves, written whole."""

import json

import numpy as np
import pytest
import xarray as xr

import natmetric as nm
from natmetric.cli import main
from natmetric.errors import NatmetricInputError
from natmetric.studies.dataset import attr_value, to_netcdf, write_metadata

CASE = nm.SlopeCase(h=2, forcing=0.6, yield_=0.3, t_star=50, t_end=100)


@pytest.fixture(scope="module")
def result():
    return nm.run_slope(CASE, snapshot_times=(0.123, 75.0), history_every=10.0)


def test_snapshots_are_at_the_step_times_and_say_what_was_asked(result):
    dt = result.dt
    asked = list(result.requested_times)
    assert asked == [0.0, 0.123, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 75.0, 80.0, 90.0, 100.0]
    assert np.array_equal(result.snapshot_times, np.round(np.array(asked) / dt) * dt)
    k = asked.index(0.123)
    assert result.snapshot_times[k] != 0.123 and abs(result.snapshot_times[k] - 0.123) <= dt / 2
    # no times were added that were not asked for (3T*/4 = 37.5 is used inside only)
    assert 37.5 not in asked and result.snapshots.shape == (len(asked), 3, CASE.cells + 1)


def test_the_state_at_t_end_when_nothing_is_asked():
    r = nm.run_slope(CASE)
    assert list(r.requested_times) == [100.0] and r.snapshots.shape[0] == 1


def test_the_dataset_has_time_zeta_fields_histories_units_and_provenance(result):
    ds = result.to_dataset()
    assert dict(ds["alpha"].sizes) == {"time": 13, "zeta": CASE.cells + 1}
    for name, scale in (
        ("alpha", None),
        ("sigma", "S"),
        ("U", "l0/tau0"),
        ("zeta", "l0"),
        ("time", "tau0"),
        ("alpha_wall", None),
        ("U_surface", "l0/tau0"),
    ):
        attrs = ds[name].attrs
        assert attrs["units"] == "1" and attrs.get("scale") == scale and attrs["long_name"], name
    assert ds["U_surface"].dims == ("history_time",)
    assert np.array_equal(ds["alpha_wall"].values, result.alpha_wall)
    # the histories are the run's own: the surface U in the history is the snapshots' U(H)
    t_last = ds["history_time"].values[-1]
    assert t_last == pytest.approx(100.0) and ds["U_surface"].values[-1] == ds["U"].values[-1, -1]
    assert ds.attrs["scene"] == "slope" and ds.attrs["natmetric_version"] == nm.__version__
    assert ds.attrs["param_yield"] == 0.3 and float(ds["alpha_max_residual"]) > 0
    assert len(ds.attrs["declaration_sha256"]) == 64


def test_netcdf_round_trip(result, tmp_path):
    ds = result.to_dataset()
    path = to_netcdf(ds, tmp_path / "run.nc")
    back = xr.open_dataset(path)
    assert np.array_equal(back["alpha"].values, ds["alpha"].values)
    assert back.attrs["param_h"] == 2.0 and back["sigma"].attrs["scale"] == "S"
    assert [p.name for p in tmp_path.iterdir()] == ["run.nc"]  # no temporary file left


def test_the_cli_saves_the_run_as_netcdf(tmp_path):
    out = tmp_path / "run.nc"
    args = ["slope", "--h", "2", "--forcing", "0.6", "--yield", "0.3", "--t-star", "50",
            "--t-end", "100", "--save", str(out), "-q", "--json"]  # fmt: skip
    assert main(args) == 0
    ds = xr.open_dataset(out)
    assert {"time", "zeta"} <= set(ds.dims) and {"alpha", "sigma", "U"} <= set(ds.data_vars)
    assert ds.sizes["time"] == 201 and all(ds[v].attrs["units"] for v in ("alpha", "sigma", "U"))


def test_bad_outputs_and_grids_are_refused_before_anything_runs(tmp_path):
    for bad in (tmp_path / "x.txt", tmp_path / "missing" / "x.nc", tmp_path):
        with pytest.raises(NatmetricInputError):
            to_netcdf(xr.Dataset(), bad)
    for every in (0.0, -1.0, 1e-6, float("nan"), "1"):
        with pytest.raises(NatmetricInputError, match="history_every"):
            nm.run_slope(CASE, history_every=every)


def test_attributes_netcdf_can_store():
    assert attr_value(True) == "true" and attr_value(None) is None and attr_value(np.int64(3)) == 3
    assert attr_value(float("inf")) is None and json.loads(attr_value({"a": 1})) == {"a": 1}


def test_metadata_beside_a_file(tmp_path):
    path = write_metadata(tmp_path / "t.csv", {"scene": "slope"})
    assert path.name == "t.csv.json"
    meta = json.loads(path.read_text())
    assert meta == {"natmetric_version": nm.__version__, "scene": "slope"}


def test_a_declared_scene_run_as_a_dataset():
    col = nm.run(nm.get_scene("slope"), {"h": 2.0, "t_star": 5.0, "t_end": 10.0}).to_dataset()
    assert set(col["alpha"].dims) == {"time", "zeta"} and col.attrs["scene"] == "slope"
    ode = nm.run(nm.get_scene("shear"), {"rate": 0.2}, t_end=10.0).to_dataset()
    assert ode["sigma"].dims == ("time",) and ode.attrs["param_rate"] == 0.2
