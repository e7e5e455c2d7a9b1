"""The rheometer's figures, as rheologists draw them: log-log where usual, units labelled."""

from __future__ import annotations

from itertools import cycle
from pathlib import Path

import numpy as np

from natmetric.studies.figures import axes_for, colormap


def _unit(ds, name: str, si: bool) -> tuple[str, str]:
    """(variable, unit) of a stress-like variable, in SI when the dataset has it."""
    if si and f"{name}_Pa" in ds:
        return f"{name}_Pa", "Pa"
    return name, "S"


def _result(ds, name: str) -> float | None:
    """A protocol's result (a 0-d variable), None where it is not known."""
    if name not in ds:
        return None
    v = float(ds[name].values)
    return v if np.isfinite(v) else None


#: the markers of measured data, one per data file (the colour says the quantity)
MARKERS = ("^", "v", "D", "P", "X", "*")


def flow_curve(ds, ax=None, data=()):
    """Steady shear stress against the shear rate (log-log), with its closed form; ``data``:
    measured flow curves (natmetric.scenes.rheo.data.Data, SI units) drawn beside the
    model's curves in SI units (a Dataset with a material)."""
    fig, ax = axes_for(ax)
    si = "shear_rate_per_s" in ds.coords
    x = ds["shear_rate_per_s"].values if si else ds["shear_rate"].values
    s, unit = _unit(ds, "sigma", si)
    c, _ = _unit(ds, "sigma_closed_form", si)
    for d, marker in zip(data if si else (), cycle(MARKERS)):
        ax.loglog(d.columns["shear_rate"], d.columns["stress"], marker, color="tab:red", ms=4,
                  mfc="none", label=f"measured ({Path(d.source).name})")  # fmt: skip
    ax.loglog(x, ds[s].values, "o", mfc="none", label="model, integrated to steady")
    ax.loglog(x, ds[c].values, "k-", lw=1, label="model, steady state in closed form")
    ax.set_xlabel(f"shear rate [{'1/s' if si else '1/tau0'}]")
    ax.set_ylabel(f"shear stress [{unit}]")
    ax.set_title(f"steady flow curve, sigma_Y/S = {ds.attrs['yield']:g}", fontsize=9)
    ax.legend(fontsize=8, loc="upper left")
    return fig


def time_series(ds, ax=None):
    """A transient protocol (startup, creep, relaxation, step strain): the shear stress
    and N1 against time, and the strain where the protocol records it."""
    fig, ax = axes_for(ax, figsize=(7.4, 4.2))
    t = ds["time"].values
    ax.plot(t, ds["sigma"].values, color="k", label="shear stress sigma_xz")
    ax.plot(t, ds["n1"].values, color="tab:red", lw=0.8, label="first normal stress "
            "difference N1")  # fmt: skip
    ax.set_xlabel(f"{ds['time'].attrs.get('long_name', 'time')} [tau0]")
    ax.set_ylabel("stress [S]")
    handles = []
    if "strain" in ds and ds.attrs.get("protocol") == "creep":
        twin = ax.twinx()
        (line,) = twin.plot(t, ds["strain"].values, color="tab:blue", label="shear strain")
        twin.set_ylabel("shear strain [1]", color="tab:blue")
        handles.append(line)
    words = {"closed_form_residual": "residual stress in closed form",
             "closed_form_stress": "steady stress in closed form"}  # fmt: skip
    for key, label in words.items():
        v = _result(ds, key)
        if v is not None:
            ax.axhline(v, color="0.5", ls="--", lw=0.8, label=label)
    ax.set_title(f"{ds.attrs.get('protocol')}, sigma_Y/S = {ds.attrs['yield']:g}", fontsize=9)
    own, labels = ax.get_legend_handles_labels()
    ax.legend([*own, *handles], [*labels, *(h.get_label() for h in handles)], fontsize=7,
              loc="upper left", bbox_to_anchor=(1.12 if handles else 1.02, 1.0),
              borderaxespad=0.0)  # fmt: skip
    return fig


def moduli(ds, ax=None, data=()):
    """G' and G'' of the first harmonic (log-log) against the frequency (SAOS) or the
    strain amplitude (LAOS, with I3/I1, the crossover and the yield amplitude); ``data``:
    measured sweeps (SI units) beside the model's curves in SI units."""
    fig, ax = axes_for(ax, figsize=(7.4, 4.2))
    axis = "omega" if "omega" in ds.coords else "strain_amplitude"
    si = "G_storage_Pa" in ds
    x = ds[axis].values
    if axis == "omega" and si and "omega_per_s" in ds.coords:
        x = ds["omega_per_s"].values
    g1, unit = _unit(ds, "G_storage", si)
    g2, _ = _unit(ds, "G_loss", si)
    column = "angular_frequency" if axis == "omega" else "strain_amplitude"
    for d, marker in zip(data if si else (), cycle(MARKERS)):
        name = Path(d.source).name
        ax.loglog(d.columns[column], d.columns["G'"], marker, color="tab:red", ms=4,
                  mfc="none", label=f"G' measured ({name})")  # fmt: skip
        pos = d.columns["G''"] > 0
        ax.loglog(d.columns[column][pos], d.columns["G''"][pos], marker, color="tab:purple",
                  ms=4, mfc="none", label=f"G'' measured ({name})")  # fmt: skip
    ax.loglog(x, np.abs(ds[g1].values), "o-", ms=3, label="storage modulus G'")
    pos = ds[g2].values > 1e-6 * np.abs(ds[g1].values)  # G'' = 0 (to round-off) not drawn
    ax.loglog(x[pos], ds[g2].values[pos], "s-", ms=3, label="loss modulus G'' (where > 0)")
    extra = []
    if axis == "strain_amplitude":
        ya = _result(ds, "yield_amplitude")
        if ya is not None:
            ax.axvline(ya, color="0.5", ls=":", lw=0.8,
                       label="yield amplitude (elastic stress reaches yield)")  # fmt: skip
        cross = _result(ds, "crossover_amplitude")
        if cross is not None:
            ax.axvline(cross, color="k", ls="--", lw=0.8, label="crossover G' = G''")
        twin = ax.twinx()
        (line,) = twin.semilogx(x, ds["I3_I1"].values, color="0.6", lw=0.8,
                                label="third over first harmonic I3/I1")  # fmt: skip
        twin.set_ylabel("I3/I1 [1]", color="0.5")
        extra.append(line)
    top = float(np.abs(ds[g1].values).max())
    shown = np.concatenate([np.abs(ds[g1].values), ds[g2].values[pos]])
    ax.set_ylim(max(1e-4 * top, 0.5 * float(shown.min())), 2 * top)  # not the rounding
    if axis == "omega":
        ax.set_xlabel(f"angular frequency [{'rad/s' if si else '1/tau0'}]")
    else:
        ax.set_xlabel("strain amplitude [1]")
    ax.set_ylabel(f"modulus [{unit}]")
    y = ds.attrs["yield"]
    title = (f"frequency sweep at amplitude {ds.attrs['amplitude']:.3g}" if axis == "omega"
             else f"amplitude sweep at omega = {ds.attrs['omega']:g}/tau0")  # fmt: skip
    ax.set_title(f"{title}, sigma_Y/S = {y:g}", fontsize=9)
    own, labels = ax.get_legend_handles_labels()
    ax.legend([*own, *extra], [*labels, *(h.get_label() for h in extra)], fontsize=7,
              loc="upper left", bbox_to_anchor=(1.12 if extra else 1.02, 1.0),
              borderaxespad=0.0)  # fmt: skip
    return fig


def lissajous(cycles: list, ax=None):
    """Lissajous-Bowditch curves: stress against strain and against strain rate, one per
    oscillation Dataset in ``cycles`` (natmetric.scenes.rheo.flow.oscillation)."""
    fig, axes = axes_for(ax, 1, 2, figsize=(11, 4.2))
    cmap = colormap("viridis")
    for k, ds in enumerate(cycles):
        c = cmap(k / max(1, len(cycles) - 1))
        label = f"strain amplitude {ds.attrs['amplitude']:.3g}"
        axes[0].plot(ds["strain"].values, ds["sigma"].values, color=c, label=label)
        axes[1].plot(ds["strain_rate"].values, ds["sigma"].values, color=c, label=label)
    axes[0].set_xlabel("shear strain [1]")
    axes[1].set_xlabel("shear rate [1/tau0]")
    for a in axes:
        a.set_ylabel("shear stress [S]")
    axes[1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    return fig


def _standard(name: str):
    from natmetric.scenes.rheo.models import FLOW_MODELS, OSCILLATION_MODELS

    return {m.name: m for m in (*FLOW_MODELS, *OSCILLATION_MODELS)}[name]


def _curves(result, d, grid) -> list[tuple[str, dict, dict]]:
    """(model name, values on the grid, values at the data) of every compared model of the
    data set's kind (each standard model once, though it is compared in several pairs)."""
    import numpy as np

    from natmetric.scenes.rheo.fit import predict_data

    out = [("natmetric", predict_data(result.material, grid), predict_data(result.material, d))]
    seen = set()
    for row in result.compare().to_dict("records"):
        if row["model"].startswith("natmetric"):
            continue
        for part in row["model"].split(" + "):
            m = _standard(part)
            if m.kind == d.kind and part not in seen:
                seen.add(part)
                p = np.array([row["parameters"][k] for k in m.parameters])
                out.append((part, m.curve(p, grid), m.curve(p, d)))
    return out


def fit_curves(result, ax=None):
    """The data of a fit, the fitted curves of natmetric's model and of each standard model
    beside it, and their relative residuals: one column per data set, with units."""
    import numpy as np

    from natmetric.scenes.rheo.data import Data
    from natmetric.scenes.rheo.diagnostics import scale_of

    sets = result.data
    fig, axes = axes_for(ax, 2, len(sets), figsize=(5.2 * len(sets), 7.0))
    axes = np.asarray(axes, dtype=object).reshape(2, len(sets))
    cmap = colormap("tab10")
    for j, d in enumerate(sets):
        top, bottom = axes[0, j], axes[1, j]
        x = d.columns[d.axis]
        xs = np.geomspace(x.min(), x.max(), 60 if d.kind == "flow-curve" else 25)
        cols = {d.axis: xs}
        if d.kind == "oscillation":
            other = "angular_frequency" if d.axis == "strain_amplitude" else "strain_amplitude"
            cols[other] = np.full(xs.shape, float(np.median(d.columns[other])))
        grid = Data(d.kind, "grid", cols)
        names = ("stress",) if d.kind == "flow-curve" else ("G'", "G''")
        for i, name in enumerate(names):
            y = d.columns[name]
            shown = y > 0
            top.loglog(x[shown], y[shown], "o^"[i], mfc="none", color="k", ms=5,
                       label=f"{name} measured")  # fmt: skip
        for k, (model, curve, at) in enumerate(_curves(result, d, grid)):
            c = cmap(k % 10)
            for i, name in enumerate(names):
                v = np.asarray(curve[name], dtype=float)
                pos = v > 0
                top.loglog(xs[pos], v[pos], "-" if i == 0 else "--", color=c, lw=1.2,
                           label=model if i == 0 else None)  # fmt: skip
                r = 100 * (np.asarray(at[name]) - d.columns[name]) / scale_of(d.columns[name])
                bottom.semilogx(
                    x,
                    r,
                    "o^"[i] + "-",
                    color=c,
                    ms=3,
                    lw=0.6,
                    label=f"{model} ({name})" if len(names) > 1 else model,
                )
        bottom.axhline(0, color="0.5", lw=0.8)
        unit = {"shear_rate": "shear rate [1/s]", "strain_amplitude": "strain amplitude [1]",
                "angular_frequency": "angular frequency [rad/s]"}[d.axis]  # fmt: skip
        top.set_xlabel(unit)
        bottom.set_xlabel(unit)
        top.set_ylabel("shear stress [Pa]" if d.kind == "flow-curve" else "modulus [Pa]")
        bottom.set_ylabel("residual, (model - data)/data [%]")
        if d.kind == "oscillation":  # not the round-off of a G'' that is 0
            big = float(np.abs(d.columns["G'"]).max())
            top.set_ylim(1e-3 * big, 3 * big)
        top.set_title(d.source, fontsize=8)
        top.legend(fontsize=6)
        if j == 0:
            bottom.legend(fontsize=5)
    return fig
