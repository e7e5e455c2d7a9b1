"""The periodic layer on the 2-D solver against the 1-D column of the same slope.

:func:`run_layer2d` integrates the declared layer (natmetric.scenes.layer2d.declaration)
by the material point method and the same layer as the 1-D slope column (the
registry's ``slope`` scene, Richtmyer's scheme) through the driver, and compares
the paper's observables of Fig. E: alpha = -log b_zz at the wall while forced
(the mean over T*/2 to 3T*/4), the largest residual alpha at t_end, and the
height of the yield surface at 3T*/4 (where Eps first falls below Y^2 going up
from the wall).  The 2-D layer's wall value is the quadratic through its third to
eighth rows of material points, at z = 0
(natmetric.studies.plane.WALL_ROWS); its uniformity in xi is the
largest spread of alpha across the label columns.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class LayerComparison:
    """The 2-D run, the column's and the observables of both."""

    run: object
    plane: dict
    column: dict
    #: the layer's thickness H (l0) and its forcing rho G_x H (S)
    h: float = 5.0
    forcing: float = 0.6

    def summary(self, material=None, density: float | None = None) -> dict:
        """The JSON object of ``natmetric layer2d --json``; with a ``material`` and its
        ``density``, the thickness and the yield heights in metres, the forcing's wall
        stress in Pa and the units l0 (m) and tau0 (s)."""
        from natmetric.numerics.windows import finite_or_none

        out = {**self.run.summary()}
        for key, value in self.plane.items():
            ref = self.column.get(key)
            out[f"{key}_2d"] = finite_or_none(value)
            out[f"{key}_column"] = finite_or_none(ref)
            if key != "xi_spread" and ref:
                out[f"{key}_error"] = finite_or_none(value / ref - 1)
        if material is not None and density is not None:
            l0 = material.l0(density)
            out.update({"l0_m": l0, "tau0_s": material.tau0, "thickness_m": self.h * l0,
                        "forcing_pa": self.forcing * material.S,
                        "yield_height_2d_m": finite_or_none(self.plane["yield_height"] * l0),
                        "yield_height_column_m":
                            finite_or_none(self.column["yield_height"] * l0)})  # fmt: skip
        return out


def incline_forcing(gravity: float, angle: float, h: float) -> float:
    """The forcing rho G_x H (S) of a layer of thickness ``h`` (l0) under rho g =
    ``gravity`` (S/l0) on an incline at ``angle`` (rad): how a layer in metres on a slope
    gives the paper's forcing."""
    import math

    return gravity * math.sin(angle) * h


def _yield_height(zeta: np.ndarray, eps: np.ndarray, yield_: float) -> float:
    """The lowest height above which Eps <= Y^2 (the yield surface), interpolated."""
    above = np.nonzero(eps <= yield_ * yield_)[0]
    if len(above) == 0:
        return float(zeta[-1])
    j = int(above[0])
    if j == 0:
        return 0.0
    e0, e1 = eps[j - 1] - yield_**2, eps[j] - yield_**2
    return float(zeta[j - 1] + (zeta[j] - zeta[j - 1]) * e0 / (e0 - e1))


def run_layer2d(h: float = 5.0, forcing: float = 0.6, yield_: float = 0.3,
                t_star: float = 100.0, *, columns: int = 8, cells: int = 90,
                kappa: float = 800.0, t_end: float = 200.0,
                committed: bool = True) -> LayerComparison:  # fmt: skip
    """The layer on ``columns`` label columns of ``cells`` cells across H, and the column."""
    from natmetric.declaration.registry import declared
    from natmetric.params import check_number
    from natmetric.studies.plane import run_plane, wall_values
    from natmetric.studies.run import run

    columns = int(check_number("columns", columns, "[1, 1000]", "", integer=True))
    sc = declared("layer2d")
    vals = sc.values({"h": h, "width": h / cells * columns, "forcing": forcing, "yield": yield_,
                      "t_star": t_star, "kappa": kappa, "t_end": t_end})  # fmt: skip
    if not t_end > t_star:  # Fig. E reads the forced state over T*/2-3T*/4, the residual after T*
        from natmetric.errors import NatmetricInputError

        raise NatmetricInputError(
            f"the run must end after the forcing's switch-off: t_end = {t_end:g} tau0 is not "
            f"after t_star = {t_star:g} tau0 (the residual state is read after it)",
            ("t_end", "t_star"))
    samples = round(t_end)  # one sample per tau0: the forcing window holds 25 or more
    r = run_plane(sc, vals, t_end, cells=cells, samples=samples, committed=committed)
    t = r.times
    alpha = -np.log(r.fields["bzz"])
    wall = wall_values(r.z, alpha)
    window = (t >= t_star / 2) & (t <= 0.75 * t_star)
    k = r.reached - 1
    k34 = int(np.argmin(np.abs(t - 0.75 * t_star)))
    eps = (r.fields["bxx"][k34] + r.fields["bzz"][k34] - 2).mean(axis=0)
    plane = {"alpha_wall_forced": float(np.mean(wall[window])),
             "alpha_max_residual": float(np.max(alpha[k].mean(axis=0))),
             "yield_height": _yield_height(r.z[k34].mean(axis=0), eps, yield_),
             "xi_spread": float(np.nanmax(np.ptp(alpha[: k + 1], axis=1)))}  # fmt: skip
    col = run(declared("slope"), {"h": h, "forcing": forcing, "yield": yield_,
                                  "t_star": t_star}, t_end=t_end, cells=cells, committed=True)
    ct, cq = col.times, col.samples
    cz = col.zeta
    cwin = (ct >= t_star / 2) & (ct <= 0.75 * t_star)
    c34 = int(np.argmin(np.abs(ct - 0.75 * t_star)))
    c_alpha = cq[:, 0, :]
    c_sigma = cq[:, 1, :]
    c_eps = 2 * np.cosh(c_alpha[c34]) - 2 + c_sigma[c34] ** 2 * np.exp(c_alpha[c34])
    column = {"alpha_wall_forced": float(np.mean(c_alpha[cwin, 0])),
              "alpha_max_residual": float(np.max(c_alpha[-1])),
              "yield_height": _yield_height(cz, c_eps, yield_)}  # fmt: skip
    return LayerComparison(run=r, plane=plane, column=column, h=h, forcing=forcing)
