"""The slump run to arrest, beside the shallow yield-stress (lubrication) theory.

A block of height H0 and half-width L0 collapses under gravity rho g normal to
the wall, spreads and stops.  Where the deposit is shallow, the base stress
balance of lubrication theory, rho g h |dh/dx| = tau_Y, gives the arrested
profile (Matson & Hogg 2007, J. Non-Newtonian Fluid Mech. 142, 79; Liu,
Balmforth, Hormozi & Hewitt 2016, J. Non-Newtonian Fluid Mech. 238, 65):

    h^2 = 2 B (x_f - |x|),  B = tau_Y / (rho g),

and with the block's area 2 L0 H0 = (4/3) h_max x_f:

    h_max = (3 B L0 H0)^(1/3),   x_f = h_max^2 / (2 B).

tau_Y is the model's yield stress in steady simple shear: the flowing state
b_zz = K = sqrt(1 - s^2) reaches Eps = Y^2 at s = Y sqrt(4 + Y^2)/(2 + Y^2)
(slightly below Y in 2-D), natmetric.studies.plane.shear_yield_stress; tested against the
steady state of the scene's own generated point law.  Bn = tau_Y/(rho g H0).

:func:`run_slump` integrates the declared scene (natmetric.scenes.slump.declaration)
through the driver and reports the runout x_f (the front: the edge of the
block's right side, :func:`front`), the maximum height h_max, the final aspect
h_max/x_f, the Reynolds number rho U H0 / eta_p of the fastest motion, the approach to arrest (a fit
x_f(t) = x_inf - c t^-p over the last three quarters of the run) and the errors
against the theory, at t_end and extrapolated.  Units of section IV D (S = rho
= eta_p = 1): lengths in l0, times in tau0, gravity rho g in S/l0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.scenes.slump.params import PARAMS
from natmetric.studies.plane import shear_yield_stress, top_edge
from natmetric.studies.units import STANDARD_GRAVITY, body_in_model_units

#: the fit of the approach to arrest uses the samples after this fraction of the run
FIT_FROM = 0.25
#: a deposit is shallow, and lubrication theory applies, at h_max/x_f <= SHALLOW
SHALLOW = 0.2
#: the largest Reynolds number of a slow (viscous) slump
SLOW = 0.1


@dataclass(frozen=True)
class Arrest:
    """The shallow arrested state of a block (see the module docstring)."""

    h_max: float
    x_f: float
    B: float

    @classmethod
    def of(cls, h: float, width: float, gravity: float, yield_: float) -> Arrest:
        B = shear_yield_stress(yield_) / gravity
        h_max = (3.0 * B * width * h) ** (1.0 / 3.0)
        return cls(h_max=h_max, x_f=h_max * h_max / (2.0 * B), B=B)

    def profile(self, x: np.ndarray) -> np.ndarray:
        """h(x) = sqrt(2 B (x_f - |x|)), 0 beyond the front."""
        return np.sqrt(np.maximum(2.0 * self.B * (self.x_f - np.abs(x)), 0.0))


@dataclass
class SlumpResult:
    """A slump run and its comparison with the arrested state of lubrication theory."""

    run: object
    theory: Arrest
    bn: float
    runout: np.ndarray
    height: np.ndarray
    reynolds: float
    fit: tuple[float, float, float] | None

    def summary(self, material=None, density: float | None = None) -> dict:
        """The JSON object of ``natmetric slump --json``; with a ``material`` and its
        ``density``, the runout and height in metres and the units l0 (m) and tau0 (s)."""
        from natmetric.numerics.windows import finite_or_none

        k = self.run.reached - 1
        x_f, h_max = float(self.runout[k]), float(self.height[k])
        th = self.theory
        fit = self.fit or (None, None, None)
        out = {
            **self.run.summary(),
            "bn": self.bn,
            "runout": finite_or_none(x_f),
            "runout_theory": th.x_f,
            "runout_error": finite_or_none(x_f / th.x_f - 1),
            "height": finite_or_none(h_max),
            "height_theory": th.h_max,
            "height_error": finite_or_none(h_max / th.h_max - 1),
            "aspect": finite_or_none(h_max / x_f),
            "shallow": bool(h_max / x_f <= SHALLOW),
            "reynolds": finite_or_none(self.reynolds),
            "slow": bool(self.reynolds < SLOW),
            "runout_extrapolated": finite_or_none(fit[0]),
            "runout_extrapolated_error": finite_or_none(fit[0] / th.x_f - 1) if fit[0] else None,
            "approach_exponent": finite_or_none(fit[2]),
        }
        if material is not None and density is not None:
            l0 = material.l0(density)
            out.update({"l0_m": l0, "tau0_s": material.tau0,
                        "runout_m": finite_or_none(x_f * l0),
                        "height_m": finite_or_none(h_max * l0),
                        "runout_theory_m": th.x_f * l0})  # fmt: skip
        return out

    def to_dataset(self, material=None, density: float | None = None):
        """The run's Dataset (natmetric.studies.plane.PlaneRun.to_dataset) with the runout
        and height histories and the comparison with theory as results."""
        return self.run.to_dataset(material, density, values=self.summary(),
                                   series={"runout_history": self.runout,
                                           "height_history": self.height})  # fmt: skip



def model_inputs(material, density: float, height_m: float, half_width_m: float,
                 g: float = STANDARD_GRAVITY) -> dict[str, float]:  # fmt: skip
    """A block in metres of a material (SI, natmetric.studies.units.Material) of
    ``density`` (kg/m^3) under gravity ``g`` (m/s^2), in the model's units: h and width
    in l0, rho g in S/l0, sigma_Y/S; converted at the edge."""
    return body_in_model_units(material, density, {"height_m": ("h", height_m),
                                                   "half_width_m": ("width", half_width_m)},
                               g)  # fmt: skip


def front(x: np.ndarray) -> np.ndarray:
    """The runout at each sample: the edge of the label rectangle's right side xi = L0 (a
    free surface), each material point there plus half its distance to its neighbour
    inside, the farthest; ``x`` [time, xi, zeta]."""
    edge = x[:, -1, :] + 0.5 * (x[:, -1, :] - x[:, -2, :]) if x.shape[1] > 1 else x[:, -1, :]
    return np.max(edge, axis=1)


def fit_approach(t: np.ndarray, x: np.ndarray) -> tuple[float, float, float] | None:
    """(x_inf, c, p) of x(t) = x_inf - c t^-p by least squares over the given samples
    (None when they do not determine it: fewer than four, or a motion not slowing)."""
    from scipy.optimize import curve_fit

    ok = np.isfinite(x) & (t > 0)
    t, x = t[ok], x[ok]
    if len(t) < 4 or x[-1] <= x[0]:
        return None
    try:
        (x_inf, c, p), _ = curve_fit(lambda s, a, b, q: a - b * s ** (-q), t, x,
                                     p0=(x[-1] * 1.05, (x[-1] - x[0]) * t[0], 1.0),
                                     bounds=((x[-1], 0.0, 0.05), (10 * x[-1], np.inf, 5.0)),
                                     maxfev=20000)  # fmt: skip
    except (RuntimeError, ValueError):
        return None
    return float(x_inf), float(c), float(p)


def run_slump(h: float = 0.7, width: float = 0.7, gravity: float = 0.5714, yield_: float = 0.012,
              *, kappa: float = 400.0, slip: float = 0.0625, t_end: float = 1000.0,
              cells: int = 16, samples: int = 100,
              committed: bool = True) -> SlumpResult:  # fmt: skip
    """Run the slump from rest to ``t_end`` and compare it with the arrested state.

    Parameters
    ----------
    h, width : float
        The block's height H0 and half-width L0 (l0); H0 >= L0 for a block that slumps.
    gravity : float
        rho g (S/l0), with rho g H0 < S: this model's shear stress cannot exceed S.
    yield_, kappa, slip : float
        sigma_Y/S, the bulk modulus (S) and the wall's slip length (l0).
    t_end : float
        End of the run (tau0).
    cells, samples : int
        Grid cells across H0; output times.
    committed : bool
        Use the committed kernel (the built-in scene) instead of generating one.

    Returns
    -------
    SlumpResult
    """
    from natmetric.declaration.registry import declared
    from natmetric.studies.plane import run_plane

    sc = declared("slump")
    vals = sc.values({"h": h, "width": width, "gravity": gravity, "yield": yield_,
                      "kappa": kappa, "slip": slip, "t_end": t_end})  # fmt: skip
    if gravity * h >= 1.0:
        raise NatmetricInputError(
            f"rho g H0 = {gravity * h:g} S: the block's weight would shear it beyond S, where "
            "this model's flow runs away; keep gravity * h below 1", ("gravity", "h"))
    if yield_ <= 0:
        raise NatmetricInputError("a slump without a yield stress never stops: give yield > 0",
                                  ("yield",))  # fmt: skip
    theory = Arrest.of(h, width, gravity, yield_)
    reach = max(1.3 * theory.x_f - width, 0.5 * width) + 4 * h / cells
    run = run_plane(sc, vals, t_end, cells=cells, reach=(reach, 0.1 * h + 2 * h / cells),
                    samples=samples, committed=committed)  # fmt: skip
    runout = front(run.x)
    height = np.array([np.max(top_edge(run.x[k], run.z[k])[1]) if k < run.reached
                       else np.nan for k in range(len(run.times))])  # fmt: skip
    k = run.reached
    late = run.times[:k] >= FIT_FROM * run.times[k - 1]
    fit = fit_approach(run.times[:k][late], runout[:k][late]) if run.status == "ok" else None
    return SlumpResult(run=run, theory=theory, bn=shear_yield_stress(yield_) / (gravity * h),
                       runout=runout, height=height,
                       reynolds=float(run.budget[4]) * h, fit=fit)  # fmt: skip


__all__ = ["PARAMS", "Arrest", "SlumpResult", "fit_approach", "run_slump", "shear_yield_stress"]
