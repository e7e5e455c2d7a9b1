"""The 3-D slope's figure: residual normal-stress differences and alpha against the 2-D run."""

from __future__ import annotations

from natmetric.studies.figures import axes_for, colormap


def fig_3d(rows: list[dict], ax=None):
    """The 3-D slope: residual normal-stress differences and alpha against the 2-D run
    (two Axes in ``ax``); returns the Figure."""
    fig, axes = axes_for(ax, 1, 2, figsize=(10, 4.2))
    yields = sorted({r["yield"] for r in rows})
    cmap = colormap("viridis")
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
    axes[0].set_ylabel(r"residual $(\sigma_{xx}-\sigma_{yy})\,S/\sigma_Y^2$ at the wall [1]")
    axes[0].set_title("N1 (circles); N2 = (sigma_yy - sigma_zz)/S (crosses) is 0", fontsize=8)
    axes[1].set_ylabel(r"residual $\alpha\,(S/\sigma_Y)^2$ at the wall [1]")
    axes[1].set_title("alpha3 = -log b_zz (3-D) against alpha (2-D)", fontsize=8)
    for ax in axes:
        ax.set_xlabel(r"forcing over yield stress $\rho G_x H / \sigma_Y$ [1]")
        ax.axvline(1.0, color="0.8", lw=0.6)
        ax.legend(fontsize=6)
    return fig
