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
