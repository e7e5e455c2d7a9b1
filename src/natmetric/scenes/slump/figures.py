"""The slump's figure: the deposit coloured by Eps with the yielded paste outlined, against
the arrested profile of lubrication theory, h(x, t) in space and time, and the approach
of the runout to arrest."""

from __future__ import annotations

import numpy as np

from natmetric.studies.figures import colormap, plot_target, save


def slump_figure(result, path=None, times: tuple[float, ...] = ()):
    """Three panels: the particles at ``times`` (default: the start, a tenth of the run and
    the end) coloured by the strain energy Eps = tr b - 2, the paste where Eps > Y^2
    (yielded) marked, and the arrested shallow profile; h(x, t) as a space-time map; the
    runout's distance to its extrapolated arrest against t, with the 1/t approach of
    Matson & Hogg.  Saved to ``path`` when given.  Returns the Figure."""
    from matplotlib.figure import Figure

    if path is not None:
        path = plot_target(path)
    run, th = result.run, result.theory
    k_end = run.reached - 1
    t = run.times
    picks = [*sorted({int(np.argmin(np.abs(t[: k_end + 1] - s))) for s in times}
                     or {0, max(1, k_end // 10)}), k_end]  # fmt: skip
    fig = Figure(figsize=(15, 4.8), layout="constrained")
    ax_d, ax_h, ax_a = fig.subplots(1, 3)
    yield_ = run.params["yield"]
    cmap = colormap("viridis")
    eps_end = run.fields["bxx"][k_end] + run.fields["bzz"][k_end] - 2
    vmax = float(np.nanmax(eps_end)) or 1.0
    for k in picks[:-1]:  # the earlier times: their free surface
        ax_d.plot(run.bins + 0.5 * run.dx, run.surface[k], color="0.6", lw=0.8,
                  label=f"free surface at t = {t[k]:.4g} tau0")  # fmt: skip
    x, z = run.x[k_end].ravel(), run.z[k_end].ravel()
    eps = eps_end.ravel()
    shown = ax_d.scatter(x, z, c=eps, s=2, cmap=cmap, vmin=0, vmax=vmax)
    yielded = eps > yield_ * yield_
    ax_d.scatter(x[yielded], z[yielded], s=6, facecolors="none", edgecolors="r",
                 linewidths=0.4, label=r"yielded at the end ($\mathcal{E} > Y^2$)")  # fmt: skip
    xs = np.linspace(0, th.x_f, 200)
    ax_d.plot(xs, th.profile(xs), "k--", lw=1, label="arrested state, lubrication theory")
    ax_d.set_xlabel(r"$x$ [$\ell_0$]")
    ax_d.set_ylabel(r"$z$ [$\ell_0$]")
    ax_d.set_title(f"t = {t[k_end]:.4g} tau0, Bn = {result.bn:.3g}")
    fig.colorbar(shown, ax=ax_d, label=r"strain energy $\mathcal{E}$ = tr b - 2 [1]")
    ax_d.legend(fontsize=7, loc="upper right")
    mesh = ax_h.pcolormesh(run.bins + 0.5 * run.dx, t[: k_end + 1], run.surface[: k_end + 1],
                           shading="nearest", cmap=colormap("magma"))  # fmt: skip
    fig.colorbar(mesh, ax=ax_h, label=r"free surface $h$ [$\ell_0$]")
    ax_h.set_xlabel(r"$x$ [$\ell_0$]")
    ax_h.set_ylabel(r"time $t$ [$\tau_0$]")
    ax_h.set_title("h(x, t)")
    if result.fit is not None:
        x_inf = result.fit[0]
        late = (t > 0) & (t <= t[k_end])
        gap = x_inf - result.runout[late]
        ax_a.loglog(t[late], np.where(gap > 0, gap, np.nan), "k.", ms=3,
                    label=r"$x_\infty - x_f(t)$, $x_\infty$ fitted")
        ref = t[late][len(t[late]) // 2]
        g_ref = x_inf - result.runout[late][len(t[late]) // 2]
        ax_a.loglog(t[late], g_ref * ref / t[late], "r--", lw=0.8, label="1/t (Matson & Hogg)")
    else:
        ax_a.plot(t[: k_end + 1], result.runout[: k_end + 1], "k-", label="runout x_f(t)")
        ax_a.axhline(th.x_f, color="r", ls="--", lw=0.8, label="arrested runout, theory")
    ax_a.set_xlabel(r"time $t$ [$\tau_0$]")
    ax_a.set_ylabel(r"distance of the front to arrest [$\ell_0$]")
    ax_a.legend(fontsize=7)
    if path is not None:
        save(fig, path)
    return fig
