"""Figures (matplotlib, the ``plot`` extra): the Fig. E panels of a slope run."""

from __future__ import annotations

import numpy as np

from natmetric.errors import NatmetricInputError


def require_matplotlib() -> None:
    """A clear error (not a traceback) when the `plot` extra is missing."""
    try:
        import matplotlib  # noqa: F401
    except ImportError as exc:  # pragma: no cover - depends on the installed extras
        raise NatmetricInputError("--plot needs matplotlib: pip install 'natmetric[plot]'") from exc


def _pyplot():
    """matplotlib's pyplot on the Agg backend (files only, no screen)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(plt, fig, path: str) -> None:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def slope_panels(result, path: str) -> None:
    """alpha, sigma~ and U against zeta at the snapshot times (the paper's Fig. E)."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, 4, figsize=(15, 3.8))
    names = (r"$\alpha$", r"$\tilde\sigma$", r"$U$")
    cmap = plt.get_cmap("viridis")
    times = result.snapshot_times
    for k, t in enumerate(times):
        snap = result.snapshots[k]
        if not np.isfinite(snap).all():
            continue
        color = cmap(k / max(1, len(times) - 1))
        for f, ax in enumerate(axes[:3]):
            ax.plot(snap[f], result.zeta, color=color, label=f"t = {t:g}")
    for f, ax in enumerate(axes[:3]):
        ax.set_xlabel(names[f])
        ax.set_ylabel(r"$\zeta / \ell_0$")
    if result.yield_height_steady is not None:
        for ax in axes[:3]:
            ax.axhline(result.yield_height_steady, color="0.5", lw=0.8, ls="--")
    axes[0].legend(fontsize=7)
    axes[3].plot(result.times, result.alpha_max, color="k")
    if result.alpha_max_steady is not None:
        axes[3].axhline(result.alpha_max_steady, color="r", lw=0.8, ls="--", label="(z4)")
        axes[3].legend(fontsize=7)
    axes[3].set_xlabel(r"$t / \tau_0$")
    axes[3].set_ylabel(r"$\max_\zeta \alpha$")
    c = result.case
    fig.suptitle(
        f"h = {c.h:g}, rho G_x H : sigma_Y : S = {c.forcing:g} : {c.yield_:g} : 1, "
        f"T* = {c.t_star:g}"
    )
    _save(plt, fig, path)


def _markers(ax, rows, x_of, y_of, cmap_name="viridis"):
    import matplotlib.pyplot as plt

    cmap = plt.get_cmap(cmap_name)
    for r in rows:
        color = cmap((r["yield"] - 0.05) / 0.25)
        marker = "o" if r["t_star"] <= 100 else "^"
        ax.scatter(
            x_of(r),
            y_of(r),
            s=12 + 80 * r["yield"],
            marker=marker,
            facecolors="none",
            edgecolors=[color],
            linewidths=0.8,
        )


def fig_a1(rows: list[dict], path: str, spatial: list[dict] = ()) -> None:
    """Steady alpha during forcing against rho G_x H / S, with (z4) (the paper's Fig. A1).

    ``rows``: steady flows, alpha at the wall (the maximum of the flowing
    solution); ``spatial``: the paper's spatial maximum where it passes the
    steadiness test, drawn small and grey (near yield it holds a frozen band)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    q = np.linspace(0, 0.75, 200)
    ax.plot(q, -0.5 * np.log(1 - q**2), "k-", lw=1, label="(z4)")
    if spatial:
        ax.scatter(
            [r["forcing"] for r in spatial],
            [r["alpha_max_forced"] for r in spatial],
            s=4,
            color="0.6",
            marker="x",
            linewidths=0.5,
            label=r"spatial max (paper's observable)",
        )
    _markers(ax, rows, lambda r: r["forcing"], lambda r: r["alpha_wall_forced"])
    ax.set_xlabel(r"$\rho G_x H / S$")
    ax.set_ylabel(r"steady $\alpha$ at the wall")
    ax.set_title("circles T* = 100, triangles T* = 200; size/colour: sigma_Y/S", fontsize=8)
    ax.legend(fontsize=8)
    _save(plt, fig, path)


def fig_a2(rows: list[dict], path: str) -> None:
    """Residual max alpha (S/sigma_Y)^2 against rho G_x H / sigma_Y, with the fit (*r)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    _markers(
        ax,
        rows,
        lambda r: r["forcing"] / r["yield"],
        lambda r: r["alpha_max_residual"] / r["yield"] ** 2,
    )
    x = np.linspace(1.0, 1.3, 50)
    ax.plot(x, 0.75 * x - 0.2, "k--", lw=1, label="(*r): 0.75 x - 0.2")
    ax.axvline(1.0, color="0.6", lw=0.6)
    ax.set_xlim(0.4, 3.2)  # the fitted range and around it; larger x are in the CSV
    ax.set_ylim(0, None)
    ax.set_xlabel(r"$\rho G_x H / \sigma_Y$")
    ax.set_ylabel(r"residual $\max_\zeta \alpha \; (S/\sigma_Y)^2$")
    ax.legend(fontsize=8)
    _save(plt, fig, path)


def fig_shake(rows: list[dict], path: str) -> None:
    """Residual max alpha of the shaken layer against the amplitude, one line per omega."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    omegas = sorted({r["omega"] for r in rows})
    cmap = plt.get_cmap("plasma")
    for k, w in enumerate(omegas):
        sel = sorted((r for r in rows if r["omega"] == w), key=lambda r: r["forcing"])
        ax.plot(
            [r["forcing"] for r in sel],
            [r["alpha_max_residual"] for r in sel],
            "o-",
            ms=3,
            color=cmap(k / max(1, len(omegas) - 1)),
            label=f"omega = {w:g}",
        )
    y = rows[0]["yield"] if rows else 0.3
    ax.axvline(y, color="0.6", lw=0.6, ls="--")
    ax.set_xlabel(r"amplitude $\rho A \omega^2 H / S$")
    ax.set_ylabel(r"residual $\max_\zeta \alpha$")
    ax.set_title(
        f"shaken layer, h = {rows[0]['h']:g}, sigma_Y/S = {y:g}" if rows else "", fontsize=9
    )
    ax.legend(fontsize=7)
    _save(plt, fig, path)


def fig_h(results: list, path: str) -> None:
    """x against theta, forward (solid) and backward (broken), x_nat in red: the paper's Fig. H."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, len(results), figsize=(4.2 * len(results), 3.6), squeeze=False)
    for ax, r in zip(axes[0], results, strict=True):
        turn = int(np.argmax(r.theta))
        ax.plot(r.theta[: turn + 1], r.x[: turn + 1], "k-", lw=1, label="x, theta rising")
        ax.plot(r.theta[turn:], r.x[turn:], "k--", lw=1, label="x, theta falling")
        if r.x_nat is not None:
            ax.plot(r.theta[: turn + 1], r.x_nat[: turn + 1], "r-", lw=2, label="x_nat")
            ax.plot(r.theta[turn:], r.x_nat[turn:], "r--", lw=2)
        ax.set_xlabel(r"$\theta$")
        ax.set_ylabel("x")
        ax.set_title(
            f"({'abc'[['coulomb', 'bingham', 'unified'].index(r.variant)]}) "
            f"{r.variant}: {r.slip_events} slips",
            fontsize=9,
        )
        ax.legend(fontsize=7)
    _save(plt, fig, path)


def fig_shear(stress_runs: list, rate_runs: list, path: str) -> None:
    """Flow curve of simple shear: shear rate against stress, imposed stress (line) and
    imposed rate (points), with Bingham's law rate = (sigma - sigma_Y)/eta_p."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    ax.plot(
        [r.stress for r in stress_runs],
        [r.shear_rate for r in stress_runs],
        "k-",
        lw=1,
        label="imposed stress (steady)",
    )
    ax.plot(
        [r.sigma for r in rate_runs],
        [r.shear_rate for r in rate_runs],
        "o",
        ms=4,
        mfc="none",
        label="imposed rate (steady)",
    )
    y = stress_runs[0].yield_
    s = np.linspace(0, max(r.stress for r in stress_runs), 100)
    ax.plot(s, np.maximum(0, s - y), "r--", lw=1, label="Bingham: (sigma - sigma_Y)/eta_p")
    ax.set_xlabel(r"shear stress $\sigma_{xz}/S$")
    ax.set_ylabel(r"shear rate $\dot\gamma\,\tau_0$")
    ax.set_title(f"simple shear, sigma_Y/S = {y:g}", fontsize=9)
    ax.legend(fontsize=7)
    _save(plt, fig, path)


def fig_3d(rows: list[dict], path: str) -> None:
    """The 3-D slope: residual normal-stress differences and alpha against the 2-D run."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    yields = sorted({r["yield"] for r in rows})
    cmap = plt.get_cmap("viridis")
    for k, y in enumerate(yields):
        sel = [r for r in rows if r["yield"] == y]
        c = cmap(k / max(1, len(yields) - 1))
        x = [r["x"] for r in sel]
        axes[0].plot(x, [r["n1_residual_wall"] / y**2 for r in sel], "o-", color=c,
                     label=f"N1, sigma_Y/S = {y:g}")  # fmt: skip
        axes[0].plot(x, [r["n2_residual_wall"] / y**2 for r in sel], "x--", color=c, lw=0.8)
        axes[1].plot(x, [r["alpha3_wall_residual"] / y**2 for r in sel], "o-", color=c,
                     label=f"3-D, sigma_Y/S = {y:g}")  # fmt: skip
        axes[1].plot(x, [r["alpha2_wall_residual"] / y**2 for r in sel], "^:", color=c,
                     label=f"2-D, sigma_Y/S = {y:g}")  # fmt: skip
    axes[0].axhline(0, color="0.6", lw=0.6)
    axes[0].set_ylabel(r"residual $(\sigma_{xx}-\sigma_{yy})/S\;(S/\sigma_Y)^2$ at the wall")
    axes[0].set_title("N1 (circles); N2 = (sigma_yy - sigma_zz)/S (crosses) is 0", fontsize=8)
    axes[1].set_ylabel(r"residual $\alpha$ at the wall $\;(S/\sigma_Y)^2$")
    axes[1].set_title("alpha3 = -log b_zz (3-D) against alpha (2-D)", fontsize=8)
    for ax in axes:
        ax.set_xlabel(r"$\rho G_x H / \sigma_Y$")
        ax.axvline(1.0, color="0.8", lw=0.6)
        ax.legend(fontsize=6)
    _save(plt, fig, path)


def fig_convergence(points: list, path: str) -> None:
    """Error against wall time, one line per (regime, observable) of a convergence
    study (natmetric.scenes.slope.convergence.study), labelled with the cells at each point."""
    plt = _pyplot()
    fig, (ax_n, ax_t) = plt.subplots(1, 2, figsize=(11, 4.2))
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
    ax_n.set_xlabel("cells across the layer")
    ax_t.set_xlabel("wall time of the run (s, one core)")
    for ax in (ax_n, ax_t):
        ax.set_ylabel("relative error")
        ax.grid(True, which="both", alpha=0.3)
    ax_n.legend(fontsize=7)
    _save(plt, fig, path)
