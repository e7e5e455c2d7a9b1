"""Duran's brick's figure: Fig. H, x (and x_nat) against theta."""

from __future__ import annotations

import numpy as np

from natmetric.studies.figures import axes_for


def fig_h(results: list, ax=None):
    """x against theta, forward (solid) and backward (broken), x_nat in red: the paper's
    Fig. H, one panel (Axes in ``ax``) per result; returns the Figure."""
    fig, axes = axes_for(ax, 1, len(results), figsize=(4.2 * len(results), 3.6))
    for ax, r in zip(np.atleast_1d(axes), results, strict=True):
        turn = int(np.argmax(r.theta))
        ax.plot(r.theta[: turn + 1], r.x[: turn + 1], "k-", lw=1, label="x, theta rising")
        ax.plot(r.theta[turn:], r.x[turn:], "k--", lw=1, label="x, theta falling")
        if r.x_nat is not None:
            ax.plot(r.theta[: turn + 1], r.x_nat[: turn + 1], "r-", lw=2, label="x_nat")
            ax.plot(r.theta[turn:], r.x_nat[turn:], "r--", lw=2)
        ax.set_xlabel(r"tilt angle $\theta$ [rad]")
        ax.set_ylabel("brick position x [m G/k]")
        ax.set_title(
            f"({'abc'[['coulomb', 'bingham', 'unified'].index(r.variant)]}) "
            f"{r.variant}: {r.slip_events} slips",
            fontsize=9,
        )
        ax.legend(fontsize=7)
    return fig
