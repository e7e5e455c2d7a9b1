"""Simple shear's figure: the flow curve at imposed stress and rate."""

from __future__ import annotations

import numpy as np

from natmetric.studies.figures import axes_for


def fig_shear(stress_runs: list, rate_runs: list, ax=None):
    """Flow curve of simple shear: shear rate against stress, imposed stress (line) and
    imposed rate (points), with Bingham's law rate = (sigma - sigma_Y)/eta_p; returns
    the Figure."""
    fig, ax = axes_for(ax)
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
    ax.plot(s, np.maximum(0, s - y), "r--", lw=1, label="Bingham's law, (sigma - sigma_Y)/eta_p")
    ax.set_xlabel(r"shear stress $\sigma_{xz}$ [S]")
    ax.set_ylabel(r"shear rate $\dot\gamma$ [1/$\tau_0$]")
    ax.set_title(f"simple shear, sigma_Y/S = {y:g}", fontsize=9)
    ax.legend(fontsize=7)
    return fig
