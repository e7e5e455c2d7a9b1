"""The drying scene's figures: the memory phase diagram and one crack's onset."""

from __future__ import annotations

import numpy as np

from natmetric.studies.figures import axes_for, colormap

#: marker and colour of each regime of the map
STYLE = {
    "cracked-at-rest": ("s", "0.35"),
    "memory": ("o", "tab:red"),
    "memory-erased": ("D", "tab:purple"),
    "no-memory": ("^", "tab:blue"),
    "no-cracks": ("x", "0.6"),
    "runaway": ("*", "k"),
}


def crack_map(rows: list[dict], ax=None):
    """The memory phase diagram: one marker per case at (x, sigma_Y/S), by regime, the
    tension ratio at onset written beside the oriented ones.  Returns the Figure."""
    fig, ax = axes_for(ax, figsize=(7.6, 4.6))
    for regime, (marker, color) in STYLE.items():
        sel = [r for r in rows if r["regime"] == regime]
        if sel:
            ax.scatter([r["x"] for r in sel], [r["yield"] for r in sel], marker=marker,
                       color=color, s=46, label=regime)  # fmt: skip
    xs = [r["x"] for r in rows]
    right = max(xs, default=1.0)
    for r in rows:
        if r["regime"] == "memory" and r["tension_ratio"]:
            last = r["x"] >= right  # the rightmost column: its label to the left
            ax.annotate(f"{r['tension_ratio']:.3g}", (r["x"], r["yield"]), fontsize=6,
                        xytext=(-5 if last else 4, 3), textcoords="offset points",
                        ha="right" if last else "left")  # fmt: skip
    ax.axvline(0.5, color="0.7", lw=0.7, ls=":")
    ax.axvline(1.0, color="0.7", lw=0.7, ls="--")
    first = rows[0] if rows else {}
    force = "amplitude" if first.get("history") == "shake" else r"$\rho G_x H$"
    ax.set_xlabel(f"forcing over yield stress, {force} / $\\sigma_Y$ [1]")
    ax.set_ylabel(r"yield stress $\sigma_Y / S$ [1]")
    if first:
        ax.set_title(
            f"cracks after drying: sigma_c/S = {first['strength']:g}, "
            f"R = {first['dry_rate']:g}/tau0 (numbers: tension ratio)",
            fontsize=8,
        )
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return fig


def onset(result, ax=None):
    """One crack: the in-plane tensions at the onset depth against the drying time, and the
    strength.  ``result`` is a :class:`~natmetric.scenes.drying.flow.DryingResult`.
    Returns the Figure."""
    fig, ax = axes_for(ax, figsize=(5.5, 4.0))
    zeta = result.zeta
    j = int(np.argmin(np.abs(zeta - (result.zeta_onset or 0.0))))
    b = result.history
    cmap = colormap("viridis")
    ax.plot(result.times, b[:, 0, j] - b[:, 2, j], color=cmap(0.1),
            label=r"streamwise tension $\sigma_{xx}$")  # fmt: skip
    ax.plot(result.times, b[:, 1, j] - b[:, 2, j], color=cmap(0.7),
            label=r"cross-stream tension $\sigma_{yy}$")  # fmt: skip
    ax.axhline(result.drying.strength, color="k", lw=0.8, ls="--",
               label=r"tensile strength $\sigma_c$")  # fmt: skip
    ax.set_xlabel(r"drying time $t$ [$\tau_0$]")
    ax.set_ylabel("in-plane tension [S]")
    ax.set_title(f"at zeta = {zeta[j]:.3g} l0: crack normal {result.crack_normal}, "
                 f"{result.regime}", fontsize=8)  # fmt: skip
    ax.legend(fontsize=7)
    return fig


def deposit(dep, cracks=None, ax=None):
    """A deposit along x: its shape coloured by the residual tension, the shallow-layer
    theory's thickness dashed (a release) or the yield thickness H_f dotted (a supply
    cut) and, with ``cracks`` (natmetric.scenes.drying.deposit.
    DepositCracks), each dried column's crack normal drawn above the surface (a
    horizontal bar: normal x, cracks across the flow; a vertical one: normal y; a circle:
    isotropic), the first crack starred; below it, the residual alpha (largest over the
    depth and at the wall) against the uniform layer's after the switch-off.  ``dep`` is
    a :class:`~natmetric.scenes.drying.deposit.Deposit`.  Returns the Figure."""
    from matplotlib.collections import PolyCollection
    from matplotlib.colors import Normalize

    fig, axes = axes_for(ax, nrows=2, figsize=(7.6, 5.6))
    top, low = axes
    x, h = dep.x, np.nan_to_num(dep.thickness)
    dx = float(x[1] - x[0])
    inside = h > 0
    tension = np.nan_to_num(dep.tension)
    norm = Normalize(0.0, max(float(tension[inside].max()) if inside.any() else 1.0, 1e-12))
    cmap = colormap("viridis")
    boxes = [[(xi - dx / 2, 0), (xi - dx / 2, hi), (xi + dx / 2, hi), (xi + dx / 2, 0)]
             for xi, hi in zip(x[inside], h[inside], strict=True)]  # fmt: skip
    top.add_collection(PolyCollection(boxes, array=tension[inside], cmap=cmap, norm=norm,
                                      edgecolors="none"))  # fmt: skip
    tail, front = dep.extent
    ceiling = float(h.max())
    if dep.history == "release":
        top.plot(x, dep.theory, color="k", lw=0.9, ls="--", label="shallow-layer theory")
        cmp = dep.comparison()
        if np.isfinite(cmp["tail_theory"]) and np.isfinite(cmp["front_theory"]):
            # room for the theory's deposit too
            tail, front = min(tail, cmp["tail_theory"]), max(front, cmp["front_theory"])
            ceiling = max(ceiling, float(np.nanmax(dep.theory)))
    else:
        top.axhline(dep.far_field["yield_thickness"], color="k", lw=0.9, ls=":",
                    label=r"yield thickness $H_f = \tau_Y/(\rho G_x)$")  # fmt: skip
    if dep.wall_quadrature is not None:  # where the grid's wall holds more than the paste
        from natmetric.scenes.drying.deposit import CROWDED

        crowded = inside & (np.nan_to_num(dep.wall_quadrature) > CROWDED)
        if crowded.any() and dep.run.wall_traction == "sum":  # the mean is not held by it
            top.plot(x, np.where(crowded, 0.0, np.nan), color="tab:orange", lw=4,
                     solid_capstyle="butt", clip_on=False,
                     label="wall's grid cell crowded: thickness the grid's")  # fmt: skip
    if cracks is not None and len(cracks.x):
        lift = 0.12 * float(h.max())
        for xc, r in zip(cracks.x, cracks.results, strict=True):
            y = float(np.interp(xc, x, h)) + lift
            n = r.crack_normal
            if n == "isotropic":
                top.plot(xc, y, "o", mfc="none", mec="tab:red", ms=4)
            elif n in ("x", "y"):
                dx_, dy_ = (0.8 * dx, 0.0) if n == "x" else (0.0, 0.35 * lift)
                top.plot([xc - dx_, xc + dx_], [y - dy_, y + dy_], color="tab:red", lw=1.2)
        first = cracks.summary()["first_crack_x"]
        if first is not None:
            top.plot(first, float(np.interp(first, x, h)) + 2 * lift, "*", color="tab:red",
                     ms=9, label="first crack")  # fmt: skip
    pad = 0.05 * (front - tail) if np.isfinite(front - tail) else 1.0
    top.set_xlim(tail - pad, front + pad)
    top.set_ylim(0, 1.5 * ceiling)
    top.set_ylabel(r"thickness $h$ [$l_0$]")
    fig.colorbar(top.collections[0], ax=top, label="residual tension [S]")
    top.legend(fontsize=7, loc="upper right")
    top.set_title(f"{dep.history}: {dep.regime}; crack normals (bar along x: cracks across "
                  "the flow)" if cracks is not None else f"{dep.history}: {dep.regime}",
                  fontsize=8)  # fmt: skip
    low.plot(x, dep.alpha_max, color=cmap(0.1), label=r"residual $\alpha$, largest in depth")
    low.plot(x, dep.alpha_wall, color=cmap(0.6), label=r"residual $\alpha$ at the wall")
    off = dep.switch_off.get("alpha_max")
    if off is not None:
        low.axhline(off, color="k", lw=0.8, ls=":", label="uniform layer, switch-off")
    low.set_xlim(top.get_xlim())
    low.set_xlabel(r"position along the incline $x$ [$l_0$]")
    low.set_ylabel(r"$\alpha = -\log b_{zz}$ [1]")
    if dep.history == "release":
        low.legend(fontsize=7)
    else:  # a long deposit's alpha fills the width: the legend above it, in a row
        finite = np.concatenate([np.ravel(v)[np.isfinite(np.ravel(v))]
                                 for v in (dep.alpha_max, dep.alpha_wall, [off or 0.0])])
        low.set_ylim(min(0.0, float(finite.min())), 1.45 * float(finite.max()))
        low.legend(fontsize=7, loc="upper center", ncol=3)
    return fig
