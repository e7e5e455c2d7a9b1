"""Every NetCDF file natmetric writes follows CF-1.10: units UDUNITS-2 and pint read,
model quantities as pure numbers with their scale, flags, fill values, axes; and the
SI form of every quantity beside it when the material is known.

The check (:func:`cf_errors`) reads the file as written (no decoding) and applies the
rules of the conventions these files touch; cf_xarray finds the axes and pint-xarray
quantifies the Dataset.  A test shows that it catches each mistake it guards against.
"""

import json
import math
import re
from pathlib import Path

import cf_units
import cf_xarray  # noqa: F401  (the .cf accessor)
import numpy as np
import pint
import pint_xarray  # noqa: F401  (the .pint accessor)
import pytest
import xarray as xr

import natmetric as nm
from natmetric.cli import main

ROOT = Path(__file__).parent.parent.parent
#: the standard names these files use, with their canonical units (CF standard name table)
STANDARD_NAMES = {"status_flag": "1"}
#: an equation label in words a reader sees: (g1), (z4), (*r), (*3), (Eps), (sigma)
LABEL = re.compile(r"\((\*\w+|[a-zA-Z]\d+|Eps|sigma|eqs:\w+|BC\.\w+)\)")
UREG = pint.get_application_registry()
#: the kinds of quantity a natmetric file holds: pure numbers, stress, time, rate, length,
#: velocity, energy per length, viscosity, density ("S" would be siemens: not among them)
PHYSICAL = ("1", "Pa", "s", "1/s", "m", "m/s", "J/m", "Pa s", "kg/m3")
MATERIAL = {"S": 100.0, "sigma_Y": 30.0, "eta_p": 1.0}


def cf_errors(path) -> list[str]:
    """What breaks CF-1.10 in the NetCDF file at ``path`` (an empty list: nothing)."""
    raw = xr.open_dataset(path, decode_cf=False, mask_and_scale=False)
    out = []
    if raw.attrs.get("Conventions") != "CF-1.10":
        out.append(f"Conventions is {raw.attrs.get('Conventions')!r}, not CF-1.10")
    for k, v in raw.attrs.items():
        if isinstance(v, str) and v.strip().lower() in ("none", "nan"):
            out.append(f"global attribute {k} = {v!r}: a missing value as text")
    for name in (*raw.coords, *raw.data_vars):
        var = raw[name]
        a = var.attrs
        where = f"{name}:"
        if not a.get("long_name"):
            out.append(f"{where} no long_name")
        elif LABEL.search(a["long_name"]):
            out.append(f"{where} an equation label in long_name {a['long_name']!r}")
        if "flag_values" in a:
            if var.dtype != np.int8 or np.asarray(a["flag_values"]).dtype != np.int8:
                out.append(f"{where} a flag that is not int8")
            if len(np.atleast_1d(a["flag_values"])) != len(str(a.get("flag_meanings")).split()):
                out.append(f"{where} flag_values and flag_meanings differ in number")
        elif "units" not in a:
            out.append(f"{where} no units")
        if "units" in a:
            try:
                unit = cf_units.Unit(a["units"])
            except ValueError:
                out.append(f"{where} units {a['units']!r} UDUNITS-2 does not read")
                unit = None
            try:
                UREG.Quantity(1.0, a["units"])
            except Exception:  # pint's errors have no common base
                out.append(f"{where} units {a['units']!r} pint does not read")
            if unit is not None and not any(unit.is_convertible(cf_units.Unit(u)) for u in
                                            PHYSICAL):  # fmt: skip
                out.append(f"{where} units {a['units']!r} are no quantity of the model "
                           f"({unit.definition})")  # fmt: skip
            if unit is not None and a["units"] == "1" and "scale" not in a and name in (
                    "sigma", "U", "time", "zeta"):  # fmt: skip
                out.append(f"{where} a model quantity without its scale")
        sn = a.get("standard_name")
        if sn is not None:
            if sn not in STANDARD_NAMES:
                out.append(f"{where} standard_name {sn!r} not in the table")
            elif "units" in a and not cf_units.Unit(a["units"]).is_convertible(
                    cf_units.Unit(STANDARD_NAMES[sn])):  # fmt: skip
                out.append(f"{where} units {a['units']!r} do not fit standard_name {sn}")
        axis = a.get("axis")
        if axis is not None:
            if axis not in ("X", "Y", "Z", "T"):
                out.append(f"{where} axis {axis!r}")
            if axis == "T" and "since" not in str(a.get("units", "")):
                out.append(f"{where} a T axis without a reference time")
            if axis == "Z" and a.get("positive") not in ("up", "down"):
                out.append(f"{where} a Z axis without positive")
        if var.dtype.kind == "f" and np.isnan(var.values).any() and "_FillValue" not in a:
            out.append(f"{where} a missing value without _FillValue")
        for k, v in a.items():
            if isinstance(v, str) and v.strip().lower() == "none":
                out.append(f"{where} attribute {k} = 'none'")
    return out


@pytest.fixture(scope="module")
def fit_file(tmp_path_factory) -> Path:
    """A fit file with the worked example's material and data."""
    path = tmp_path_factory.mktemp("fit") / "fit.json"
    path.write_text(json.dumps({
        "parameters": MATERIAL, "uncertainties": dict.fromkeys(MATERIAL, 0.01),
        "data": [str(ROOT / "examples/rheometer/flow.csv"),
                 str(ROOT / "examples/rheometer/sweep.csv")]}))  # fmt: skip
    return path


SLOPE = ["slope", "--h", "2", "--forcing", "0.6", "--t-star", "20", "--t-end", "40"]
RHEO = {"flow-curve": ["--rates", "0.01,0.1,1"], "startup": [], "creep": ["--t-end", "50"],
        "relax": ["--t-after", "50"], "step": ["--t-end", "20"],
        "saos": ["--omegas", "0.1,1"], "laos": ["--amplitudes", "0.1,0.5,2"]}  # fmt: skip


def _save(tmp_path, argv, name="out.nc") -> Path:
    out = tmp_path / name
    assert main([*argv, "--save", str(out), "-q", "--json"]) == 0
    return out


@pytest.mark.parametrize("with_fit", [False, True], ids=["model units", "with a fit"])
def test_a_slope_run_saved_passes_the_cf_check_and_pint_quantifies_it(tmp_path, fit_file,
                                                                      capsys, with_fit):
    extra = ["--fit", str(fit_file), "--density", "1500"] if with_fit else ["--yield", "0.3"]
    path = _save(tmp_path, [*SLOPE, *extra])
    capsys.readouterr()
    assert cf_errors(path) == []
    ds = xr.open_dataset(path)
    assert ds.cf.axes["Z"] == ["zeta"] and "T" not in ds.cf.axes  # a model time is no date
    q = ds.pint.quantify()
    assert str(q["sigma"].pint.units) == "dimensionless"
    assert ds["forced_steady"].dtype == np.int8 and ds["forced_steady"].attrs["flag_meanings"]
    assert math.isnan(float(ds["settled_at"])) and ds["settled_at"].encoding["_FillValue"] != 0
    if with_fit:
        m = nm.Material(**MATERIAL)
        assert q["sigma_Pa"].pint.units == UREG.Pa and q["U_m_per_s"].pint.units == UREG("m/s")
        assert np.allclose(ds["sigma_Pa"], ds["sigma"] * m.S)
        assert np.allclose(ds["time_s"], ds["time"] * m.tau0)
        assert np.allclose(ds["zeta_m"], ds["zeta"] * m.l0(1500.0))
        assert ds.attrs["param_yield"] == pytest.approx(m.yield_)  # the fit's sigma_Y/S
        assert q["yield_height_m"].pint.units == UREG.m


@pytest.mark.parametrize("protocol", list(RHEO))
def test_every_rheometer_protocol_saved_passes_the_cf_check(tmp_path, fit_file, capsys,
                                                            protocol):  # fmt: skip
    plain = _save(tmp_path, ["rheo", protocol, *RHEO[protocol]], "plain.nc")
    si = _save(tmp_path, ["rheo", protocol, *RHEO[protocol], "--fit", str(fit_file)], "si.nc")
    capsys.readouterr()
    assert cf_errors(plain) == [] and cf_errors(si) == []
    ds = xr.open_dataset(si)
    ds.pint.quantify()
    stress = "sigma" if "sigma" in ds else "G_storage"
    assert np.allclose(ds[f"{stress}_Pa"], ds[stress] * MATERIAL["S"])


@pytest.mark.parametrize("spec,argv", [
    ("slope", ["--set", "h=2", "--set", "t_star=5", "--set", "t_end=10"]),
    ("shear", ["--t-end", "10"]),
], ids=["a column scene", "a homogeneous scene"])  # fmt: skip
def test_a_declared_scene_saved_passes_the_cf_check(tmp_path, fit_file, capsys, spec, argv):
    path = _save(tmp_path, ["run", spec, *argv, "--fit", str(fit_file)])
    capsys.readouterr()
    assert cf_errors(path) == []
    ds = xr.open_dataset(path)
    ds.pint.quantify()
    assert np.allclose(ds["time_s"], ds["time"] * MATERIAL["eta_p"] / MATERIAL["S"])


@pytest.mark.parametrize("spec,argv,name,factor", [
    ("drying", ["--set", "dry_rate=0.01", "--t-end", "5"], "sigma_xx", MATERIAL["S"]),
    ("shear_stress", ["--t-end", "20"], "rate", MATERIAL["S"] / MATERIAL["eta_p"]),
], ids=["drying's stresses", "the creep's rate"])  # fmt: skip
def test_an_observable_in_its_declared_units_gets_its_si_form(tmp_path, fit_file, capsys, spec,
                                                               argv, name, factor):
    """Scene.units: the drying's in-plane stresses are in S and the creep's rate in
    1/tau0, so a saved run carries them in Pa and 1/s (without the declaration they
    were pure numbers with no SI form)."""
    path = _save(tmp_path, ["run", spec, *argv, "--fit", str(fit_file)])
    capsys.readouterr()
    assert cf_errors(path) == []
    ds = xr.open_dataset(path)
    si = next(n for n in ds.data_vars if n.startswith(f"{name}_") and n != f"{name}_final"
              and "final" not in n)  # fmt: skip
    assert ds[name].attrs["units"] == "1" and ds[name].attrs["scale"] in ("S", "1/tau0")
    assert np.allclose(ds[si], ds[name] * factor)
    assert f"{name}_final" in ds and ds[f"{name}_final"].attrs["scale"] == ds[name].attrs["scale"]


def test_the_check_catches_each_mistake(tmp_path):
    ds = xr.Dataset(
        {"sigma": (("time",), [0.1, math.nan], {"long_name": "shear stress (sigma)",
                                                "units": "S"}),
         "alpha": (("time",), [0.0, 0.1], {"long_name": "alpha (g1)", "units": "1"}),
         "steady": ((), np.int64(1), {"long_name": "steady", "flag_values": [0, 1],
                                      "flag_meanings": "no"}),
         "U": (("time",), [0.0, 1.0], {"long_name": "velocity", "units": "l0/tau0"})},
        coords={"time": (("time",), [0.0, 1.0], {"long_name": "time", "units": "tau0",
                                                 "axis": "T"})},
        attrs={"regime": "none"})  # fmt: skip
    ds["sigma"].encoding["_FillValue"] = None
    path = tmp_path / "bad.nc"
    ds.to_netcdf(path, engine="scipy")
    found = "\n".join(cf_errors(path))
    for words in ("Conventions", "'S' are no quantity of the model",
                  "'l0/tau0' UDUNITS-2 does not read", "'tau0' UDUNITS-2",
                  "equation label in long_name 'alpha (g1)'",
                  "equation label in long_name 'shear stress (sigma)'", "not int8",
                  "differ in number", "without _FillValue", "T axis without a reference",
                  "regime = 'none'"):  # fmt: skip
        assert words in found, words


def test_the_si_form_needs_the_density_for_lengths_only():
    r = nm.run_slope(nm.SlopeCase(h=1, forcing=0.6, yield_=0.3, t_star=5, t_end=10))
    ds = r.to_dataset(nm.Material(**MATERIAL))
    assert "sigma_Pa" in ds and "time_s" in ds.coords and "zeta_m" not in ds.coords
    assert "U_m_per_s" not in ds and ds.attrs["tau0_s"] == pytest.approx(0.01)
