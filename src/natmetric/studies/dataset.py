"""Results that describe themselves: runs as xarray Datasets, files with their provenance.

A column run becomes a :class:`xarray.Dataset` with the dims ``time`` (the
step times of the recorded snapshots) and ``zeta`` (the label across the
layer), one data variable per field, the scalar histories on the dim
``history_time``, the run's results as 0-d variables (:func:`results`), and as
attributes the case's parameters, the scene, the natmetric version and the
sha256 of the declaration the kernel was generated from.  The metadata follow
CF-1.10 (natmetric.studies.cf): every variable has a ``long_name`` in words and
``units`` "1" with its model unit in ``scale`` (section IV D: stress S, length
l0 = eta_p/sqrt(rho S), time tau0 = eta_p/S), and its SI form beside it when the
material is known.

Files: :func:`to_netcdf` writes NetCDF with scipy's writer (no compiled
NetCDF library needed; xarray reads it back with any engine), and
:func:`write_metadata` puts a JSON file of the same attributes beside a CSV.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Mapping
from pathlib import Path

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.studies.cf import (
    add_si,
    fill_encoding,
    flag_attrs,
    flag_data,
    global_attrs,
    number,
    quantity,
)
from natmetric.studies.units import Material

#: long_name and scale (the model unit, section IV D; "1" a pure number) of the fields and
#: observables natmetric's scenes use; a field of a user's scene that is not here gets its
#: own name and scale "1".  Words only: the equation labels are in the docstrings.
FIELD_INFO: dict[str, tuple[str, str]] = {
    "alpha": ("shear deformation of the natural metric, alpha", "1"),
    "sigma": ("shear stress sigma_xz", "S"),
    "U": ("streamwise velocity U", "l0/tau0"),
    "V": ("cross-stream velocity V", "l0/tau0"),
    "alpha_max": ("largest alpha across the layer", "1"),
    "alpha_wall": ("alpha at the wall", "1"),
    "U_surface": ("velocity U at the free surface", "l0/tau0"),
    "sigma_surface": ("shear stress at the free surface", "S"),
    "alpha_surface": ("alpha at the free surface", "1"),
    "n1": ("first normal stress difference N1", "S"),
    "n2": ("second normal stress difference N2", "S"),
    # the slope's results (natmetric slope --json)
    "alpha_max_forced": ("largest alpha while forced, mean over T*/2 to 3T*/4", "1"),
    "alpha_wall_forced": ("alpha at the wall while forced, mean over T*/2 to 3T*/4", "1"),
    "alpha_max_residual": ("largest residual alpha at the end of the run", "1"),
    "alpha_max_steady": ("largest alpha of the steady yield flow, closed form", "1"),
    "forced_spread": ("relative spread of the largest alpha over T*/2 to 3T*/4", "1"),
    "yield_height": ("height of the yield surface, where the flow turns rigid", "l0"),
    "yield_height_steady": ("height of the yield surface of the steady flow, closed form",
                            "l0"),
    "dt": ("time step", "tau0"),
    "settled_at": ("time the forced flow was found steady (the run then skipped to T*)",
                   "tau0"),
    "frozen_at": ("time the layer was found never to yield (the run stopped)", "tau0"),
    "blow_up_at": ("time the run blew up", "tau0"),
    "energy_work": ("work done by the body force, per unit streamwise length", "S l0^2"),
    "energy_dissipation": ("energy dissipated by the plastic relaxation, per unit "
                           "streamwise length", "S l0^2"),
    "energy_kinetic": ("kinetic energy at the end, per unit streamwise length", "S l0^2"),
    "energy_elastic": ("elastic energy at the end, per unit streamwise length", "S l0^2"),
    "energy_balance_residual": ("work - dissipation - kinetic - elastic energy", "S l0^2"),
    "oscillation": ("relative spread of the observables over the last tenth of the run", "1"),
    "steady_tolerance": ("tolerance the regime was judged at", "1"),
    "t_end": ("end time of the run", "tau0"),
}
#: yes/no results: long_name and the meanings of 0 and 1
FLAG_INFO: dict[str, tuple[str, tuple[str, str]]] = {
    "forced_steady": ("largest alpha steady over T*/2 to 3T*/4 (2 % criterion)",
                      ("unsteady", "steady")),
    "wall_steady": ("alpha at the wall steady over T*/2 to 3T*/4 (2 % criterion)",
                    ("unsteady", "steady")),
    "flow_steady": ("surface velocity steady over T*/2 to 3T*/4 (2 % criterion)",
                    ("unsteady", "steady")),
    "residual_steady": ("largest alpha at rest by the end of the run (2 % criterion)",
                        ("changing", "at_rest")),
    "steady": ("stress steady over the last 10 tau0", ("unsteady", "steady")),
}
#: results that are counts: attributes (absent when they do not apply)
COUNTS = frozenset({"cells", "steps"})
#: windows of a declared scene's observables (natmetric.studies.run): suffix -> words
WINDOWS = {"_wall_end": "at the wall at t_end", "_max_end": "largest across the layer at t_end",
           "_wall_forced": "at the wall while forced, mean over t*/2 to 3t*/4",
           "_max_forced": "largest across the layer while forced, mean over t*/2 to 3t*/4",
           "_wall_residual": "at the wall at t_end, after the forcing",
           "_max_residual": "largest across the layer at t_end, after the forcing",
           "_final": "at t_end"}  # fmt: skip

COORD_INFO: dict[str, tuple[str, str]] = {
    "time": ("time t", "tau0"),
    "requested_time": ("time the snapshot was asked for", "tau0"),
    "zeta": ("height above the wall zeta (label)", "l0"),
    "history_time": ("time t of the history sample", "tau0"),
}
#: CF attributes a coordinate carries besides its quantity: the height is the Z axis
AXES: dict[str, dict[str, str]] = {"zeta": {"axis": "Z", "positive": "up"}}


def info(name: str, known: Mapping[str, tuple[str, str]] | None = None) -> dict[str, object]:
    """The CF attributes of a field, observable or coordinate: its long_name, ``units``
    "1" and its ``scale`` (natmetric.studies.cf), or flag_values and flag_meanings for a
    yes/no result; ``known`` adds (long_name, scale) of a scene's own names; generic (its
    name, a pure number) for a name not known."""
    if name in FLAG_INFO:
        long_name, meanings = FLAG_INFO[name]
        return flag_attrs(long_name, meanings)
    known = (known or {}).get(name) or FIELD_INFO.get(name) or COORD_INFO.get(name)
    if known is None:
        base = next((name[: -len(s)] for s in WINDOWS if name.endswith(s)), None)
        if base is not None and base in FIELD_INFO:
            long_name, scale = FIELD_INFO[base]
            known = (f"{long_name}, {WINDOWS[name[len(base):]]}", scale)
    long_name, scale = known or (name.replace("_", " "), "1")
    return {**quantity(long_name, scale), **AXES.get(name, {})}


def results(values: Mapping[str, object], known: Mapping[str, tuple[str, str]] | None = None):
    """A run's results split for a Dataset: (global attributes, 0-d variables).

    Strings and integers (a status, a count of cells) are attributes; a yes/no result
    (a bool, or a name of FLAG_INFO) is an int8 flag; every other number is a float
    variable with its long_name and scale, NaN (the file's _FillValue) where the run
    could not give it (None); ``known`` as for :func:`info`.  Nested mappings are
    flattened as ``key_subkey``."""
    import xarray as xr

    attrs: dict[str, object] = {}
    data: dict[str, object] = {}
    for key, v in values.items():
        if isinstance(v, Mapping):
            sub_attrs, sub_data = results({f"{key}_{k}": x for k, x in v.items()}, known)
            attrs.update(sub_attrs)
            data.update(sub_data)
        elif isinstance(v, bool | np.bool_) or key in FLAG_INFO:
            raw, encoding = flag_data(v)
            attrs_ = info(key) if key in FLAG_INFO else flag_attrs(key.replace("_", " "))
            var = xr.Variable((), raw, attrs_)
            var.encoding.update(encoding)
            data[key] = var
        elif isinstance(v, str | int | np.integer):
            attrs[key] = v
        elif v is None and key in COUNTS:
            continue  # a count that does not apply (the cells of a homogeneous run)
        elif v is None or isinstance(v, float | np.floating):
            data[key] = xr.Variable((), number(v), info(key, known))
        else:
            attrs[key] = v
    return attrs, data


def results_of(ds) -> dict[str, object]:
    """A Dataset's attributes and results (its 0-d variables, None where not known) as
    one mapping: what :func:`results` split, joined again."""
    out: dict[str, object] = dict(ds.attrs)
    for name, var in ds.data_vars.items():
        if var.ndim == 0:
            v = var.values.item()
            out[str(name)] = None if isinstance(v, float) and not np.isfinite(v) else v
    return out


def attr_value(v):
    """A value as a file's global attribute stores it (natmetric.studies.cf.global_attrs):
    numbers and strings as they are, booleans as "true"/"false", None (absent) as None."""
    return global_attrs({"v": v}).get("v")


def provenance(scene: str, params: Mapping[str, object], kernel=None) -> dict[str, object]:
    """The attributes every result carries: scene, version, declaration hash, parameters."""
    from natmetric.version import __version__

    out: dict[str, object] = {
        "title": f"natmetric: {scene}",
        "scene": scene,
        "natmetric_version": __version__,
        "source": "natmetric (T. Ooshida's natural-metric model, arXiv:0804.0966)",
        "references": "T. Ooshida, Continuum theory of memory effect in crack patterns of "
        "drying pastes, arXiv:0804.0966",
        "units_note": "model quantities have units 1 and their model unit in the attribute "
        "scale: stress S, time tau0 = eta_p/S, length l0 = eta_p/sqrt(rho S)",
    }
    if kernel is not None:
        out["declaration_sha256"] = getattr(kernel, "DECLARATION_SHA256", None) or getattr(
            kernel, "SOURCE_SHA256", "unknown"
        )
    out.update({f"param_{k}": v for k, v in params.items()})
    return out


def finish(ds, material: Material | None = None, density: float | None = None):
    """A Dataset made CF-1.10: its global attributes as a file stores them (with the
    Conventions), the SI forms beside the model quantities when ``material`` is given,
    and the ``_FillValue`` of every variable with a missing value."""
    ds.attrs = global_attrs(ds.attrs)
    ds = add_si(ds, material, density)
    ds.attrs = global_attrs(ds.attrs)
    fill_encoding(ds)
    return ds


def column_dataset(
    fields: tuple[str, ...],
    snapshots: np.ndarray,
    coords: Mapping[str, np.ndarray],
    histories: Mapping[str, np.ndarray] | None = None,
    attrs: Mapping[str, object] | None = None,
    *,
    values: Mapping[str, object] | None = None,
    known: Mapping[str, tuple[str, str]] | None = None,
):
    """A Dataset of ``snapshots[time, field, node]`` on ``coords`` (``time``, ``zeta`` and
    optionally ``requested_time`` and ``history_time``) with scalar ``histories`` on
    ``history_time`` and the run's results ``values`` (:func:`results`); every variable
    gets its CF attributes (:func:`info`, with a scene's own names ``known``).  Call
    :func:`finish` on it for a file."""
    import xarray as xr

    data = {
        f: (("time", "zeta"), np.asarray(snapshots[:, i, :], dtype=float), info(f, known))
        for i, f in enumerate(fields)
    }
    for name, series in (histories or {}).items():
        data[name] = (("history_time",), np.asarray(series, dtype=float), info(name))
    cs = {}
    for name, values_ in coords.items():
        dim = "time" if name == "requested_time" else name
        cs[name] = ((dim,), np.asarray(values_, dtype=float), info(name))
    more, scalars = results(values or {}, known)
    return xr.Dataset({**data, **scalars}, coords=cs, attrs={**(attrs or {}), **more})


def series_dataset(
    fields: tuple[str, ...],
    times: np.ndarray,
    samples: np.ndarray,
    attrs: Mapping[str, object] | None = None,
    *,
    values: Mapping[str, object] | None = None,
    known: Mapping[str, tuple[str, str]] | None = None,
):
    """A Dataset of a homogeneous run, ``samples[time, field]``, on the dim ``time``, with
    the run's results ``values`` (:func:`results`); ``known`` as for :func:`column_dataset`."""
    import xarray as xr

    data = {f: (("time",), np.asarray(samples[:, i], dtype=float), info(f, known))
            for i, f in enumerate(fields)}  # fmt: skip
    coords = {"time": (("time",), np.asarray(times, dtype=float), info("time"))}
    more, scalars = results(values or {}, known)
    return xr.Dataset({**data, **scalars}, coords=coords, attrs={**(attrs or {}), **more})


def check_output(
    path: str | Path,
    suffixes: tuple[str, ...],
    what: str,
    sources: Iterable[Path] = (),
    parameter: str = "",
) -> Path:
    """An output file checked before anything runs, or an error saying why: it ends in one
    of ``suffixes`` (any, if empty), its folder exists and is writable, it is not a folder
    and not one of the inputs (``sources``); ``what`` names it in the message,
    ``parameter`` in the error's parameters."""
    path = Path(path)
    names = (parameter,) if parameter else ()

    def refuse(message: str):
        raise NatmetricInputError(f"{what} {path}{message}", names)

    parent = path.parent
    if suffixes and path.suffix.lower() not in suffixes:
        refuse(f": the file name must end in {' or '.join(suffixes)}")
    if not parent.exists():
        refuse(f": the folder {parent} does not exist")
    if not parent.is_dir():
        refuse(f": {parent} is not a folder")
    if path.is_dir():
        refuse(" is a folder; give a file name")
    if any(path.resolve() == Path(src).resolve() for src in sources):
        refuse(" is also the input; give another file")
    if not writable(parent):
        refuse(f": the folder {parent} is not writable")
    return path


def writable(folder: Path) -> bool:
    """Whether a file can be created in ``folder``: tried (a probe file, removed at once),
    since permission bits do not tell (root, read-only mounts)."""
    import tempfile

    try:
        fd, probe = tempfile.mkstemp(dir=folder, prefix=".natmetric-probe-")
    except OSError:
        return False
    os.close(fd)
    os.unlink(probe)
    return True


def check_distinct(outputs: Mapping[str, str | Path | None]) -> None:
    """Outputs given by name ({"--out": path, "--plot": path, ...}; None: not asked for)
    on distinct files, or an error naming the two that share one: a second output
    would overwrite the first."""
    seen: dict[Path, str] = {}
    for what, path in outputs.items():
        if path is None:
            continue
        real = Path(path).resolve()
        if real in seen:
            raise NatmetricInputError(
                f"{seen[real]} and {what} are the same file {path}: give each its own"
            )
        seen[real] = what


def to_netcdf(ds, path: str | Path) -> Path:
    """Write ``ds`` to ``path`` (NetCDF, scipy's writer) atomically: a temporary file in the
    same folder, renamed into place, so that no half-written file is ever left."""
    import xarray as xr

    if not isinstance(ds, xr.Dataset):
        raise NatmetricInputError(
            f"ds must be an xarray.Dataset (a result's to_dataset()), got {type(ds).__name__}",
            ("ds",),
        )
    path = check_output(path, (".nc",), "NetCDF file")
    ds = finish(ds.copy())  # CF attributes and fill values, whoever built ds
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        ds.to_netcdf(tmp, engine="scipy")
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def metadata_path(path: str | Path) -> Path:
    """The JSON file of metadata beside a result file: ``results.csv`` -> ``results.csv.json``."""
    path = Path(path)
    return path.with_name(path.name + ".json")


def write_metadata(path: str | Path, meta: Mapping[str, object]) -> Path:
    """Write ``meta`` (with the natmetric version) as JSON beside ``path``, atomically."""
    from natmetric.version import __version__

    out = metadata_path(path)
    tmp = out.with_name(f".{out.name}.{os.getpid()}.tmp")
    body = {"natmetric_version": __version__, **meta}
    try:
        tmp.write_text(json.dumps(body, indent=2, default=str) + "\n", encoding="utf-8")
        os.replace(tmp, out)
    finally:
        tmp.unlink(missing_ok=True)
    return out
