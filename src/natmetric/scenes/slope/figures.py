"""The slope's figures: the Fig. E panels, Fig. A1, Fig. A2, the shaken layer, convergence."""

from __future__ import annotations

import numpy as np

from natmetric.studies.figures import axes_for, colormap, markers


def slope_panels(result, ax=None):
    """alpha, sigma~ and U against zeta at the snapshot times, and max alpha against t
    (the paper's Fig. E); ``ax``: four Axes to draw in.  Returns the Figure."""
    own = ax is None
    if own:  # the legend below the panels, outside the data
        from matplotlib.figure import Figure

        fig = Figure(figsize=(15, 4.6), layout="constrained")
        axes = fig.subplots(1, 4)
    else:
        fig, axes = axes_for(ax, 1, 4)
    names = (r"natural-metric deformation $\alpha$ [1]",
             r"shear stress $\tilde\sigma = \sigma_{xz}/S$ [S]",
             r"streamwise velocity $U$ [$\ell_0/\tau_0$]")  # fmt: skip
    cmap = colormap("viridis")
    times = result.snapshot_times
    for k, t in enumerate(times):
        snap = result.snapshots[k]
        if not np.isfinite(snap).all():
            continue
        color = cmap(k / max(1, len(times) - 1))
        for f, ax in enumerate(axes[:3]):
            ax.plot(snap[f], result.zeta, color=color, label=f"t = {t:.4g}")
    for f, ax in enumerate(axes[:3]):
        ax.set_xlabel(names[f])
        ax.set_ylabel(r"height above the wall $\zeta$ [$\ell_0$]")
    if result.yield_height_steady is not None:
        for ax in axes[:3]:
            ax.axhline(result.yield_height_steady, color="0.5", lw=0.8, ls="--",
                       label="yield surface of the steady flow")  # fmt: skip
    axes[3].plot(result.times, result.alpha_max, color="k", label="largest alpha of the run")
    if result.alpha_max_steady is not None:
        axes[3].axhline(result.alpha_max_steady, color="r", lw=0.8, ls="--",
                        label="largest alpha of the steady yield flow, closed form")  # fmt: skip
    handles, labels = axes[0].get_legend_handles_labels()
    more, words = axes[3].get_legend_handles_labels()
    labels = [f"{x} tau0" if x.startswith("t = ") else x for x in labels]
    where = {"loc": "outside lower center"} if own else {"loc": "lower center"}
    fig.legend([*handles, *more], [*labels, *words], fontsize=7, ncol=min(8, len(labels) + 2),
               **where)  # fmt: skip
    axes[3].set_xlabel(r"time $t$ [$\tau_0$]")
    axes[3].set_ylabel(r"largest $\alpha$ across the layer [1]")
    c = result.case
    fig.suptitle(
        f"h = {c.h:g}, rho G_x H : sigma_Y : S = {c.forcing:g} : {c.yield_:g} : 1, "
        f"T* = {c.t_star:g}"
    )
    return fig


def fig_a1(rows: list[dict], spatial: list[dict] = (), ax=None):
    """Steady alpha during forcing against rho G_x H / S, with (z4) (the paper's Fig. A1).

    ``rows``: steady flows, alpha at the wall (the maximum of the flowing
    solution); ``spatial``: the paper's spatial maximum where it passes the
    steadiness test, drawn small and grey (near yield it holds a frozen band).
    Returns the Figure."""
    fig, ax = axes_for(ax)
    q = np.linspace(0, 0.75, 200)
    ax.plot(q, -0.5 * np.log(1 - q**2), "k-", lw=1, label="steady yield flow, closed form")
    if spatial:
        ax.scatter(
            [r["forcing"] for r in spatial],
            [r["alpha_max_forced"] for r in spatial],
            s=4,
            color="0.6",
            marker="x",
            linewidths=0.5,
            label="largest alpha across the layer (the paper's observable)",
        )
    markers(ax, rows, lambda r: r["forcing"], lambda r: r["alpha_wall_forced"])
    ax.set_xlabel(r"forcing $\rho G_x H / S$ [1]")
    ax.set_ylabel(r"steady $\alpha$ at the wall [1]")
    ax.set_title("circles T* = 100, triangles T* = 200; size/colour: sigma_Y/S", fontsize=8)
    ax.legend(fontsize=8)
    return fig


def fig_a2(rows: list[dict], ax=None):
    """Residual max alpha (S/sigma_Y)^2 against rho G_x H / sigma_Y, with the fit (*r)
    (the paper's Fig. A2).  Returns the Figure."""
    fig, ax = axes_for(ax)
    markers(
        ax,
        rows,
        lambda r: r["forcing"] / r["yield"],
        lambda r: r["alpha_max_residual"] / r["yield"] ** 2,
    )
    x = np.linspace(1.0, 1.3, 50)
    ax.plot(x, 0.75 * x - 0.2, "k--", lw=1, label="the paper's fit, 0.75 x - 0.2")
    ax.axvline(1.0, color="0.6", lw=0.6)
    ax.set_xlim(0.4, 3.2)  # the fitted range and around it; larger x are in the CSV
    ax.set_ylim(0, None)
    ax.set_xlabel(r"forcing over yield stress $x = \rho G_x H / \sigma_Y$ [1]")
    ax.set_ylabel(r"largest residual $\alpha \times (S/\sigma_Y)^2$ [1]")
    ax.legend(fontsize=8, loc="upper right")
    return fig


def fig_shake(rows: list[dict], ax=None):
    """Residual max alpha of the shaken layer against the amplitude, one line per omega.
    Returns the Figure."""
    fig, ax = axes_for(ax)
    omegas = sorted({r["omega"] for r in rows})
    cmap = colormap("plasma")
    for k, w in enumerate(omegas):
        sel = sorted((r for r in rows if r["omega"] == w), key=lambda r: r["forcing"])
        ax.plot(
            [r["forcing"] for r in sel],
            [r["alpha_max_residual"] for r in sel],
            "o-",
            ms=3,
            color=cmap(k / max(1, len(omegas) - 1)),
            label=f"omega = {w:g}/tau0",
        )
    y = rows[0]["yield"] if rows else 0.3
    ax.axvline(y, color="0.6", lw=0.6, ls="--")
    ax.set_xlabel(r"amplitude $\rho A \omega^2 H / S$ [1]")
    ax.set_ylabel(r"largest residual $\alpha$ [1]")
    ax.set_title(
        f"shaken layer, h = {rows[0]['h']:g}, sigma_Y/S = {y:g}" if rows else "", fontsize=9
    )
    ax.legend(fontsize=7)
    return fig


def fig_convergence(points: list, ax=None):
    """Error against cells and against wall time, one line per (regime, observable) of
    a convergence study (natmetric.scenes.slope.convergence.study).  Returns the Figure."""
    from matplotlib.ticker import LogLocator

    fig, (ax_n, ax_t) = axes_for(ax, 1, 2, figsize=(11, 5.2))
    keys = list(dict.fromkeys((p.regime, p.observable) for p in points))
    for key in keys:
        series = sorted((p for p in points if (p.regime, p.observable) == key),
                        key=lambda p: p.cells)  # fmt: skip
        series = [p for p in series if p.error > 0]
        if not series:
            continue
        label = f"{key[0]}: {key[1]}"
        ax_n.loglog([p.cells for p in series], [p.error for p in series], "o-", label=label)
        ax_t.loglog([p.seconds for p in series], [p.error for p in series], "o-", label=label)
    n = np.array([10, 320])
    ax_n.loglog(n, 0.5 / n, "k:", lw=1, label="first order")
    ax_n.loglog(n, 5.0 / n**2, "k--", lw=1, label="second order")
    ax_n.set_xlabel("cells across the layer [1]")
    ax_t.set_xlabel("wall time of the run, one core [s]")
    for ax in (ax_n, ax_t):
        ax.set_ylabel("relative error [1]")
        ax.grid(True, which="both", alpha=0.3)
        # within a decade a log axis labels every minor tick, and 3e-4 meets 4e-4
        ax.xaxis.set_minor_locator(LogLocator(subs=(2.0, 5.0)))
    ax_n.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0.0, -0.15), ncol=3,
                borderaxespad=0.0)  # fmt: skip
    return fig
