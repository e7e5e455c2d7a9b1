"""Figures of a run's Dataset (see :mod:`natmetric.studies.dataset`), for notebooks.

Each function draws on ``ax`` when given (so it composes with a user's own
figures) or on a new Figure that belongs to no pyplot state, and returns the
Figure; none switches the backend.  Labels come from the variables' long_name
and units (the model unit of a model quantity, its ``scale``).
"""

from __future__ import annotations

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.studies.figures import axes_for, colormap


def _label(var) -> str:
    """An axis label: the long_name and the units, the model unit (``scale``) for a
    model quantity, [1] for a pure number."""
    name = var.attrs.get("long_name", var.name)
    units = var.attrs.get("scale") or var.attrs.get("units") or "1"
    return f"{name} [{units}]"


def _variable(ds, name: str):
    if name not in ds.data_vars:
        raise NatmetricInputError(
            f"the dataset has no variable {name!r}; it has {', '.join(map(str, ds.data_vars))}",
            ("field",),
        )
    return ds[name]


def profiles(ds, field: str = "alpha", ax=None, max_lines: int = 12):
    """``field`` against zeta, one line per snapshot (at most ``max_lines``, evenly
    chosen), coloured by time.  Returns the Figure."""
    var = _variable(ds, field)
    fig, ax = axes_for(ax, figsize=(4.5, 4.2))
    n = var.sizes["time"]
    picks = np.unique(np.linspace(0, n - 1, min(n, max_lines)).round().astype(int)) if n else []
    cmap = colormap("viridis")
    for i, k in enumerate(picks):
        snap = var.isel(time=int(k))
        ax.plot(snap.values, ds["zeta"].values, color=cmap(i / max(1, len(picks) - 1)),
                label=f"t = {float(snap['time']):.4g}")  # fmt: skip
    ax.set_xlabel(_label(var))
    ax.set_ylabel(_label(ds["zeta"]))
    if len(picks):
        ax.legend(fontsize=7)
    return fig


def spacetime(ds, field: str = "alpha", ax=None, cmap: str = "magma"):
    """A space-time diagram: ``field`` over t (horizontal) and zeta (vertical), as a
    colour map with its colour bar.  Needs two or more snapshots (``history_every``).
    Returns the Figure."""
    var = _variable(ds, field)
    if var.sizes.get("time", 0) < 2:
        raise NatmetricInputError(
            "a space-time diagram needs two or more snapshots: run with history_every",
            ("history_every",),
        )
    fig, ax = axes_for(ax, figsize=(7.0, 3.8))
    mesh = ax.pcolormesh(ds["time"].values, ds["zeta"].values, var.values.T,
                         shading="nearest", cmap=colormap(cmap))  # fmt: skip
    fig.colorbar(mesh, ax=ax, label=_label(var))
    ax.set_xlabel(_label(ds["time"]))
    ax.set_ylabel(_label(ds["zeta"]))
    ax.set_title(f"{var.attrs.get('long_name', field)} over zeta and t", fontsize=9)
    return fig


def timeseries(ds, names: str | tuple[str, ...] = ("alpha_wall", "U_surface"), ax=None):
    """Scalar series against t, one panel each: a column run's histories (on
    ``history_time``) or a homogeneous run's fields and observables (on ``time``).
    ``names``: one name or several.  Returns the Figure."""
    names = (names,) if isinstance(names, str) else tuple(names)
    vars_ = [_variable(ds, n) for n in names]
    for var in vars_:
        if var.ndim != 1:
            raise NatmetricInputError(
                f"{var.name} depends on {', '.join(map(str, var.dims))}: a time series needs "
                "one dimension (draw a field over zeta with profiles or spacetime)",
                ("field",),
            )
    fig, axes = axes_for(ax, len(vars_), 1, figsize=(6.5, 2.2 * len(vars_) + 0.6))
    for a, var in zip(np.atleast_1d(axes), vars_, strict=True):
        t = ds[var.dims[0]]
        a.plot(t.values, var.values, color="k", lw=1)
        a.set_ylabel(_label(var), fontsize=8)
        a.set_xlabel(_label(t))
        a.grid(True, alpha=0.3)
    return fig
