"""Figures (matplotlib, the ``plot`` extra): the Fig. E panels of a slope run."""

from __future__ import annotations

import numpy as np


def slope_panels(result, path: str) -> None:
    """alpha, sigma~ and U against zeta at the snapshot times (the paper's Fig. E)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
