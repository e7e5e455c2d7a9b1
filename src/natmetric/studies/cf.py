"""CF-1.10 metadata of natmetric's Datasets: model quantities, their SI forms, flags.

The model is nondimensional (section IV D: stress S, time tau0 = eta_p/S, length
l0 = eta_p/sqrt(rho S)).  A model quantity is therefore a pure number for the CF
conventions: ``units: "1"``, with the model unit it is measured in named by the
attribute ``scale`` (``"S"``, ``"tau0"``, ``"l0/tau0"``, ...), a string that
UDUNITS-2 and pint leave alone.  When the material is known (a fit), :func:`add_si`
puts beside each such quantity its SI form, ``NAME_UNIT`` (``sigma_Pa``,
``time_s``, ``U_m_per_s``), in units both UDUNITS-2 and pint read (``"Pa"``,
``"1/s"``, ``"m/s"``).  Lengths need the paste's density too (l0 depends on it);
without it only stresses, times and rates are converted.

A yes/no result is an ``int8`` variable with ``flag_values`` and ``flag_meanings``
(:func:`flag_attrs`); a number that a run could not give is NaN in memory and the
variable's ``_FillValue`` in a file.  The height above the wall is the coordinate
with ``axis: "Z"``; time carries no ``axis`` attribute, because CF's T axis is a
date (a time since a reference), which a model time is not.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from natmetric.studies.units import Material

CONVENTIONS = "CF-1.10"
#: a model scale -> its SI units, written so that UDUNITS-2 and pint both read them
SI_UNITS = {"S": "Pa", "tau0": "s", "1/tau0": "1/s", "l0": "m", "l0/tau0": "m/s",
            "S l0": "N/m", "S l0^2": "J/m", "l0^2": "m2"}  # fmt: skip
#: the name suffix of an SI variable, by its units (``sigma`` -> ``sigma_Pa``)
SUFFIX = {"Pa": "Pa", "s": "s", "1/s": "per_s", "m": "m", "m/s": "m_per_s", "N/m": "N_per_m",
          "J/m": "J_per_m", "m2": "m2"}  # fmt: skip
#: the fill value of a flag (int8) that a run could not give
FLAG_FILL = np.int8(-1)


def quantity(long_name: str, scale: str = "1") -> dict[str, str]:
    """The attributes of a model quantity: its long_name, ``units: "1"`` and, unless it
    is a pure number, the model unit it is measured in (``scale``)."""
    out = {"long_name": long_name, "units": "1"}
    if scale not in ("1", "", "-"):
        if scale not in SI_UNITS:
            raise ValueError(f"unknown model scale {scale!r}; one of {', '.join(SI_UNITS)}")
        out["scale"] = scale
    return out


def flag_attrs(long_name: str, meanings: tuple[str, str] = ("no", "yes")) -> dict[str, object]:
    """The attributes of a yes/no result stored as int8 0/1 (CF's flag_values and
    flag_meanings; standard_name status_flag)."""
    return {"long_name": long_name, "standard_name": "status_flag",
            "flag_values": np.array([0, 1], dtype=np.int8),
            "flag_meanings": " ".join(meanings)}  # fmt: skip


def flag_data(values) -> tuple[np.ndarray, dict[str, object]]:
    """(int8 array, encoding) of yes/no values; None (not known) is FLAG_FILL, said as the
    ``_FillValue`` of the file."""
    raw = np.asarray(values, dtype=object)
    missing = np.vectorize(lambda v: v is None, otypes=[bool])(raw) if raw.size else raw
    out = np.where(missing, FLAG_FILL, raw).astype(np.int8) if raw.size else np.int8(0)
    encoding = {"_FillValue": FLAG_FILL} if np.any(missing) else {}
    return out, encoding


def number(value) -> float:
    """A result as a float: None and non-finite values are NaN (the file's _FillValue)."""
    if value is None or isinstance(value, bool):
        return math.nan if value is None else float(value)
    v = float(value)
    return v if math.isfinite(v) else math.nan


def global_attrs(values: Mapping[str, object]) -> dict[str, object]:
    """The attributes a file can store, with the Conventions: strings and finite
    numbers as they are, booleans as "true"/"false"; None and non-finite numbers are
    left out (an absent attribute), anything else is written as its text."""
    out: dict[str, object] = {"Conventions": CONVENTIONS}
    for k, v in values.items():
        if v is None:
            continue
        if isinstance(v, bool | np.bool_):
            out[k] = "true" if v else "false"
        elif isinstance(v, int | np.integer):
            out[k] = int(v)
        elif isinstance(v, float | np.floating):
            if math.isfinite(v):
                out[k] = float(v)
        elif isinstance(v, str):
            out[k] = v
        else:
            import json

            out[k] = json.dumps(v, default=str)
    return out


def fill_encoding(ds) -> None:
    """Give every float variable with a NaN the ``_FillValue`` NaN in the file (in place)."""
    for name in (*ds.data_vars, *ds.coords):
        var = ds[name]
        if var.dtype.kind == "f" and "_FillValue" not in var.encoding:
            var.encoding["_FillValue"] = np.nan if np.isnan(var.values).any() else None


def si_factor(scale: str, material: Material, density: float | None = None) -> float | None:
    """The factor from a model ``scale`` to its SI units for ``material`` (None: a length
    without the density)."""
    tau0, S = material.tau0, material.S
    l0 = material.l0(density) if density is not None else None
    factors = {"S": S, "tau0": tau0, "1/tau0": 1 / tau0, "l0": l0,
               "l0/tau0": None if l0 is None else l0 / tau0,
               "S l0": None if l0 is None else S * l0,
               "S l0^2": None if l0 is None else S * l0 * l0,
               "l0^2": None if l0 is None else l0 * l0}  # fmt: skip
    return factors[scale]


def material_attrs(material: Material, density: float | None = None) -> dict[str, float]:
    """The material of a Dataset's SI variables, as global attributes."""
    out = {"S_Pa": material.S, "sigma_Y_Pa": material.sigma_Y, "eta_p_Pa_s": material.eta_p,
           "tau0_s": material.tau0}  # fmt: skip
    if density is not None:
        out.update({"density_kg_m3": float(density), "l0_m": material.l0(density)})
    return out


def add_si(ds, material: Material | None, density: float | None = None):
    """``ds`` with the SI form of every model quantity beside it (``NAME_UNIT``), and the
    material as attributes; ``ds`` itself when ``material`` is None.  A coordinate's SI
    form is an auxiliary coordinate on the same dimension."""
    if material is None:
        return ds
    coords, data = {}, {}
    for name in (*ds.coords, *ds.data_vars):
        var = ds[name]
        scale = var.attrs.get("scale")
        if scale is None or var.attrs.get("units") != "1":
            continue
        factor = si_factor(scale, material, density)
        if factor is None:
            continue
        units = SI_UNITS[scale]
        si = var.copy(data=np.asarray(var.values, dtype=float) * factor)
        si.attrs = {"long_name": var.attrs.get("long_name", str(name)), "units": units}
        si.encoding = {}
        (coords if name in ds.coords else data)[f"{name}_{SUFFIX[units]}"] = si
    out = ds.assign_coords({k: (v.dims, v.values, v.attrs) for k, v in coords.items()})
    for k, v in data.items():
        out[k] = v
    out.attrs.update(material_attrs(material, density))
    return out
