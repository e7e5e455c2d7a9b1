"""Fitting S, sigma_Y and eta_p to rheometer data, with uncertainties and diagnostics.

Data come from natmetric's CSV files or an instrument's export
(:mod:`natmetric.scenes.rheo.data`).  The model is the natural-metric paste in
steady and oscillatory 3-D simple shear (:mod:`natmetric.scenes.rheo.flow`): the
steady stress from the closed form of (*3), K^3 + K s^2 = 1, without integrating;
the moduli from the integrated oscillation, except where the strain never reaches
yield, where (*3) gives nu = 0, b = F F^T and the closed form G' = S, G'' = 0.

The fit is scipy's ``least_squares`` on the logarithms of the three parameters (so
they stay positive, within bounds), jointly over every data set, each residual
relative to its data point (:func:`natmetric.scenes.rheo.diagnostics.residuals`).
It starts from the closed forms: S from the elastic plateau of G', sigma_Y and eta_p
from the flow curve's closed form.  The model needs sigma_Y < S; a fit that pushes
sigma_Y to CEILING S is at the model's ceiling.  Uncertainties come from the
Jacobian at the solution, cov = s^2 (J^T J)^-1 with s^2 the residuals' variance,
with every parameter held by a bound or by the ceiling fixed; a parameter whose
relative uncertainty still exceeds UNIDENTIFIED is unidentified by the data (the worst
first), and the others' uncertainties are then given with it held too.

Every fit carries its diagnostics (:mod:`.diagnostics`: the residuals' rms against
the noise, their systematic structure, the parameters held by a bound or the
ceiling) and compares itself with the standard models (:mod:`.models`) ranked by
AIC (:meth:`FitResult.compare`).
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.numerics.windows import finite_json
from natmetric.params import check_number
from natmetric.scenes.rheo.data import Data, check_data, read_any, read_data, write_data
from natmetric.scenes.rheo.diagnostics import (
    ALPHA,
    SetCheck,
    check_set,
    information,
    noise_of,
    residuals,
)
from natmetric.scenes.rheo.flow import (
    harmonics,
    shear_yield_stress,
    steady_state,
    steady_stresses,
)
from natmetric.studies.units import (
    CEILING,
    DEFAULT_BOUNDS,
    HELD,
    PARAMETERS,
    UNITS_OF,
    Material,
    MaterialFit,
    fit_object,
)

__all__ = ["Data", "Diagnostics", "FitResult", "fit", "predict_data", "read_data", "read_fit",
           "write_data"]  # fmt: skip
LOG = logging.getLogger(__name__)
#: relative uncertainty above which a parameter is reported as unidentified
UNIDENTIFIED = 1.0
#: the optimizer's tolerances: the cost settles to 1e-9 of itself (which leaves the
#: parameters within about sqrt(1e-9 N) of their uncertainties of the optimum, N residuals)
#: and a step of 1e-6 (relative) in the parameters ends the fit
TOL, XTOL = 1e-9, 1e-6
#: oscillation cycles integrated for the moduli (the last two are analysed)
CYCLES = 8
#: points per data set below which, without a noise level, its residuals cannot be tested
FEW = 8
#: how a parameter not determined by the data is held, as the text says it

def _elastic(amplitude: float, omega: float, yield_: float) -> bool:
    """Whether the integrated oscillation never yields: with nu = 0 (*3) the kernel's
    strain is amplitude x/sin(x) sin(omega t), x = omega dt/2, and Eps = gamma^2 reaches
    at most amplitude^2 ((x/sin x)^2 + x^2) in an RK4 stage."""
    period = 2 * math.pi / omega
    dt = period / max(400, math.ceil(period / 0.02))
    x = omega * dt / 2
    return amplitude**2 * ((x / math.sin(x)) ** 2 + x * x) < yield_**2 * (1 - 1e-12)


@lru_cache(maxsize=8192)
def moduli(amplitude: float, omega: float, yield_: float) -> tuple[float, float]:
    """(G', G'') in S at a strain amplitude, omega in 1/tau0 and sigma_Y/S: the closed form
    G' = 1, G'' = 0 where the strain never reaches yield, else the integrated oscillation
    over CYCLES cycles (cached: a fit asks for the same point more than once)."""
    if _elastic(amplitude, omega, yield_):
        return 1.0, 0.0
    n = harmonics(amplitude, omega, yield_, cycles=CYCLES)
    return n["G_storage"], n["G_loss"]


def predict_data(material, data: Data) -> dict[str, np.ndarray]:
    """The model's values of a data set's measured columns, in SI units, for a
    :class:`Material` or a fit (:class:`FitResult`, its material)."""
    if not isinstance(material, Material):
        material = getattr(material, "material", None)
        if not isinstance(material, Material):
            raise NatmetricInputError("material must be a Material or a fit", ("material",))
    y, tau0, S = material.yield_, material.tau0, material.S
    if data.kind == "flow-curve":
        rates = data.columns["shear_rate"] * tau0
        return {"stress": S * steady_stresses(rates, y)}
    pairs = [moduli(float(a), float(w) * tau0, y)
             for a, w in zip(data.columns["strain_amplitude"], data.columns["angular_frequency"],
                             strict=True)]  # fmt: skip
    return {"G'": S * np.array([p[0] for p in pairs]), "G''": S * np.array([p[1] for p in pairs])}


def _width(d: Data) -> int:
    """The residuals of a data set: one per point of a flow curve, two of an oscillation."""
    return d.size * (1 if d.kind == "flow-curve" else 2)


@dataclass(frozen=True)
class Diagnostics:
    """Whether the fit describes its data: per data set the residuals' rms against the
    noise and their structure (:class:`~natmetric.scenes.rheo.diagnostics.SetCheck`),
    the parameters the data do not determine (name -> ``lower-bound``, ``upper-bound``,
    ``ceiling`` or ``unidentified``), the flags in words, and the verdict."""

    sets: dict[str, SetCheck]
    held: dict[str, str]
    flags: tuple[str, ...]
    verdict: str
    good: bool

    @property
    def misfit(self) -> bool:
        """The model does not describe the data: systematic residuals, outliers or
        residuals above the noise in a data set."""
        return any(c.systematic or c.excess or c.outliers for c in self.sets.values())

    def to_dict(self) -> dict:
        return {"good": self.good, "misfit": self.misfit, "verdict": self.verdict,
                "flags": list(self.flags), "held": dict(self.held),
                "sets": {k: v.to_dict() for k, v in self.sets.items()}}  # fmt: skip


def _diagnose(sets: list[Data], r_sets: list[np.ndarray], status: dict[str, str], noise,
              params: dict[str, float]) -> Diagnostics:  # fmt: skip
    """The diagnostics of a fit (see :class:`Diagnostics`)."""
    total = sum(r.size for r in r_sets)
    checks, flags = {}, []
    for d, r in zip(sets, r_sets, strict=True):
        given = noise.get(d.source) if isinstance(noise, dict) else noise
        c = check_set(d, r, len(PARAMETERS) * r.size / total, noise_of(d, given))
        checks[d.source] = c
        if c.systematic:
            worst = min(c.structure.items(), key=lambda kv: min(kv[1]["runs_p"], kv[1]["lag1_p"]))
            s = worst[1]
            flags.append(
                f"{d.source}: systematic residuals in {worst[0]} ({s['runs']} runs "
                f"where {s['expected_runs']:.1f} are expected, p = {s['runs_p']:.2g}; "
                f"lag-1 autocorrelation {s['lag1']:+.2f}, p = {s['lag1_p']:.2g})"
            )
        if c.outliers:
            rows = ", ".join(f"{col} row {k}" for col, k in c.outliers)
            flags.append(f"{d.source}: outliers ({rows}): residuals the others' scatter "
                         f"does not explain (generalised ESD test, p < {ALPHA})")  # fmt: skip
        if c.excess:
            flags.append(
                f"{d.source}: the residuals exceed the noise (rms {100 * c.rms:.2g} % "
                f"against a noise of {100 * c.noise.level:.2g} % ({c.noise.source}), "
                f"p = {c.excess_p:.2g})"
            )
    held = {p: s for p, s in status.items() if s != "identified"}
    for p, s in held.items():
        if s == "ceiling":
            flags.append(
                f"sigma_Y is at the model's ceiling (sigma_Y/S = {CEILING}): the data ask "
                f"for sigma_Y >= S, which the model cannot give"
            )
        elif s in ("lower-bound", "upper-bound"):
            flags.append(
                f"{p} = {params[p]:.5g} {UNITS_OF[p]} is {HELD[s]}: the bound, not the "
                f"data, sets it"
            )
        else:
            flags.append(f"{p} is unidentified by the data")
    misfit = any(c.systematic or c.excess or c.outliers for c in checks.values())
    bad_sets = [k for k, c in checks.items() if c.systematic or c.excess or c.outliers]
    # without a noise level and with few points neither test can find anything
    blind = [k for k, c in checks.items() if c.noise.level is None and c.points < FEW]
    for k in blind:
        flags.append(f"{k}: {checks[k].points} points and no noise level: too few to test "
                     f"the residuals (give the noise level)")  # fmt: skip
    if any(checks[k].systematic for k in bad_sets):
        verdict = (
            "the model does not describe these data (systematic residuals in "
            + ", ".join(k for k in bad_sets if checks[k].systematic)
            + ")"
        )
    elif any(checks[k].outliers for k in bad_sets):
        verdict = ("the model does not describe these data (outliers in "
                   + ", ".join(k for k in bad_sets if checks[k].outliers) + ")")  # fmt: skip
    elif misfit:
        verdict = (
            "the model does not describe these data (residuals above the noise in "
            + ", ".join(bad_sets)
            + ")"
        )
    elif blind:
        verdict = "too few points to tell whether the model describes " + ", ".join(blind)
    elif any(s != "unidentified" for s in held.values()):
        verdict = "the model describes these data, but " + ", ".join(
            f"{p} is {HELD[s]}" for p, s in held.items() if s != "unidentified"
        )
    elif held:
        verdict = "the model describes these data; they do not determine " + ", ".join(held)
    else:
        verdict = "the model describes these data: residuals at the noise level, no structure"
    good = not misfit and all(s == "unidentified" for s in held.values())
    return Diagnostics(checks, held, tuple(flags), verdict, good)


@dataclass
class FitResult:
    """A fit of natmetric's model: the parameters (SI), their standard uncertainties and
    correlations, how each is determined (``status``: ``identified``, ``unidentified``,
    ``lower-bound``, ``upper-bound`` or ``ceiling``), the residuals' rms per data set,
    the bounds, the :class:`Diagnostics` and the comparison with the standard models.

    Read back from its JSON (:func:`read_fit`) it has everything but the data, so that
    :meth:`compare` gives the table that was stored."""

    parameters: dict[str, float]
    uncertainties: dict[str, float | None]
    relative_uncertainties: dict[str, float | None]
    status: dict[str, str]
    correlation: list[list[float | None]]
    residuals: dict[str, float]  # root mean square per data set
    cost: float
    converged: bool
    message: str
    bounds: dict[str, tuple[float, float]]
    diagnostics: Diagnostics | dict | None = None
    sources: list[str] = field(default_factory=list)
    data: list[Data] = field(default_factory=list, repr=False)
    set_residuals: list[np.ndarray] = field(default_factory=list, repr=False)
    _comparison: list[dict] | None = field(default=None, repr=False)

    @property
    def material(self) -> Material:
        return Material(**self.parameters)

    @property
    def identified(self) -> dict[str, bool]:
        """Which parameters the data determine."""
        return {p: self.status[p] == "identified" for p in PARAMETERS}

    @property
    def held(self) -> dict[str, str]:
        """The parameters the data do not determine and how they are held."""
        return {p: s for p, s in self.status.items() if s != "identified"}

    @property
    def success(self) -> bool:
        """The optimizer converged and the diagnostics found nothing wrong."""
        good = (self.diagnostics.good if isinstance(self.diagnostics, Diagnostics)
                else bool((self.diagnostics or {}).get("good", True)))  # fmt: skip
        return self.converged and good

    def compare(self):
        """The standard models beside this one on the same data, ranked by AIC: a pandas
        DataFrame, one row per model (``model``, ``k``, ``aic``, ``bic``, ``delta_aic``,
        ``weight``, ``rms``, ``parameters`` with uncertainties and units)."""
        import pandas as pd

        if self._comparison is None:
            if not self.data:
                raise NatmetricInputError("this fit holds no comparison and no data to make "
                                          "one", ("fit",))  # fmt: skip
            self._comparison = compare_models(self)
        return pd.DataFrame(self._comparison)

    def summary(self) -> dict:
        """The JSON object of ``natmetric fit --json`` (the fit file ``predict`` reads)."""
        diag = (self.diagnostics.to_dict() if isinstance(self.diagnostics, Diagnostics)
                else self.diagnostics)  # fmt: skip
        if self._comparison is None and self.data:
            self._comparison = compare_models(self)
        y = self.parameters["sigma_Y"] / self.parameters["S"]
        return finite_json({
            "model": "natural-metric paste, T. Ooshida arXiv:0804.0966, (d6), (d7), (*3)",
            "parameters": self.parameters,
            "units": UNITS_OF,
            "uncertainties": self.uncertainties,
            "relative_uncertainties": self.relative_uncertainties,
            "status": self.status,
            "identified": self.identified,
            "bounds": {p: list(b) for p, b in self.bounds.items()},
            "derived": {"tau0_s": self.parameters["eta_p"] / self.parameters["S"],
                        "yield_ratio": y,
                        "steady_yield_stress_Pa": self.parameters["S"] * shear_yield_stress(y)},
            "uncertainties_hold": [p for p, st in self.status.items() if st != "identified"],
            "correlation": {"order": list(PARAMETERS), "matrix": self.correlation},
            "residuals_rms": self.residuals,
            "diagnostics": diag,
            "comparison": self._comparison,
            "ranking": ranking(self._comparison) if self._comparison else None,
            "cost": self.cost,
            "converged": self.converged,
            "success": self.success,
            "message": self.message,
            "data": self.sources,
        })  # fmt: skip

    def to_json(self, indent: int | None = 1) -> str:
        """The fit as JSON (no NaN or Infinity: a number that is not finite is null)."""
        return json.dumps(self.summary(), indent=indent, allow_nan=False)

    @classmethod
    def from_summary(cls, obj: dict, source: str = "the fit") -> FitResult:
        """A fit from its JSON object (:meth:`summary`), checked
        (:meth:`natmetric.studies.units.MaterialFit.from_json`)."""
        m = MaterialFit.from_json(obj, source)
        rel = {p: (u / m.parameters[p] if u is not None else None)
               for p, u in m.uncertainties.items()}  # fmt: skip
        return cls(parameters=m.parameters, uncertainties=m.uncertainties,
                   relative_uncertainties=rel, status=m.status, correlation=m.correlation,
                   cost=float(obj.get("cost", 0.0)),
                   residuals=dict(obj.get("residuals_rms") or {}),
                   converged=bool(obj.get("converged", obj.get("success", True))),
                   message=str(obj.get("message", "")), bounds=m.bounds,
                   diagnostics=obj.get("diagnostics"), sources=list(obj.get("data") or []),
                   _comparison=obj.get("comparison"))  # fmt: skip


def _sets_of(data) -> list[Data]:
    """Data sets from Data, paths, or lists of them."""
    out: list[Data] = []
    for item in data:
        if isinstance(item, Data):
            out.append(item)
        elif isinstance(item, str | Path):
            out.extend(read_any(item))
        elif isinstance(item, list | tuple):
            out.extend(_sets_of(item))
        else:
            raise NatmetricInputError(f"data: give Data, paths or lists of them, got "
                                      f"{type(item).__name__}", ("data",))  # fmt: skip
    return out


def _bounds(bounds: dict | None) -> dict[str, tuple[float, float]]:
    out = {}
    for p, b in (bounds or {}).items():
        if p not in PARAMETERS:
            raise NatmetricInputError(f"bounds: unknown parameter {p!r}; give S, sigma_Y or "
                                      f"eta_p", ("bounds",))  # fmt: skip
        try:
            lo, hi = (float(v) for v in b)
        except (TypeError, ValueError):
            raise NatmetricInputError(f"bounds[{p!r}] must be (low, high), got {b!r}",
                                      ("bounds",)) from None  # fmt: skip
        if not (0 < lo < hi and math.isfinite(hi)):
            raise NatmetricInputError(f"bounds[{p!r}] must have 0 < low < high (SI units), got "
                                      f"({lo}, {hi})", ("bounds",))  # fmt: skip
        out[p] = (lo, hi)
    return {p: out.get(p, DEFAULT_BOUNDS) for p in PARAMETERS}


def _material_of(x) -> Material:
    S, sy, eta = np.exp(x)
    return Material(float(S), float(min(sy, CEILING * S)), float(eta))


def _residual_sets(material: Material, sets: list[Data]) -> list[np.ndarray]:
    return [residuals(predict_data(material, d), d) for d in sets]


def _flow_start(flows: list[Data], S: float | None, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """A start from the flow curve's closed form alone (cheap: no integration): sigma_Y
    and eta_p with S held (from G'), or all three from a few sigma_Y/S if S is unknown."""
    from scipy.optimize import least_squares

    rate = np.concatenate([d.columns["shear_rate"] for d in flows])
    stress = np.concatenate([d.columns["stress"] for d in flows])
    low, high, top = float(stress[np.argmin(rate)]), float(stress.max()), float(rate.max())
    best = None
    for y in (0.3,) if S else (0.05, 0.3, 0.6, 0.9):
        S0 = S or low / shear_yield_stress(y)
        s_top = max(high / S0, 1.05 * shear_yield_stress(y))
        rate_top = steady_state(s_top, y)[0]
        x0 = np.log([S0, y * S0, max(S0 * rate_top / top, 1e-30)])
        free = [1, 2] if S else [0, 1, 2]

        def resid(z, x0=x0, free=free):
            x = x0.copy()
            x[free] = z
            try:
                return np.concatenate(_residual_sets(_material_of(x), flows))
            except NatmetricInputError:
                return np.full(rate.size, 1e3)

        z0 = np.clip(x0[free], lo[free] + 1e-9, hi[free] - 1e-9)
        sol = least_squares(resid, z0, bounds=(lo[free], hi[free]), diff_step=1e-4,
                            xtol=1e-10, ftol=1e-10, max_nfev=200)  # fmt: skip
        if best is None or sol.cost < best[0]:
            x = x0.copy()
            x[free] = sol.x
            best = (sol.cost, x)
    return best[1]


def _initial(sets: list[Data], lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """A starting point from the closed forms: S from the elastic plateau of G' (the
    median of the G' within 3 % of the largest), sigma_Y and eta_p from the flow curve's
    closed form; without a flow
    curve, sigma_Y/S from the amplitude where G' leaves its plateau and omega tau0 = 0.1."""
    osc = [d for d in sets if d.kind == "oscillation"]
    flows = [d for d in sets if d.kind == "flow-curve"]
    S = None
    if osc:  # the elastic plateau: the median of the G' within 3 % of the largest
        g1 = np.concatenate([d.columns["G'"] for d in osc])
        S = float(np.median(g1[g1 >= 0.97 * g1.max()]))
    if flows:
        return _flow_start(flows, S, lo, hi)
    amp = np.concatenate([d.columns["strain_amplitude"] for d in osc])
    g1 = np.concatenate([d.columns["G'"] for d in osc])
    plateau = amp[g1 >= 0.97 * S]
    y = float(min(max(plateau.max() if plateau.size else amp.min(), 1e-3), 0.9))
    omega = float(np.median(np.concatenate([d.columns["angular_frequency"] for d in osc])))
    return np.log([S, y * S, 0.1 * S / omega])


class _OutOfTime(Exception):
    """A fit ran past its time budget (max_seconds)."""


#: the time a fit may take (s) before it stops unconverged and says so: an hour's budget
#: would hide a fit the model cannot make (the worked example takes seconds)
MAX_FIT_SECONDS = 300.0


def fit(*data, bounds: dict | None = None, start: dict | None = None,
        noise: float | dict | None = None,
        max_seconds: float = MAX_FIT_SECONDS) -> FitResult:  # fmt: skip
    """Fit S, sigma_Y and eta_p to one or more data sets jointly (see the module docstring).

    Parameters
    ----------
    *data : Data, str or Path, or lists of them
        Data sets (:func:`read_data`), or files: natmetric's CSV or an instrument's
        export (:func:`natmetric.scenes.rheo.data.read_export`).
    bounds : dict, optional
        {parameter: (low, high)} in SI units; default (1e-3, 1e12) for each.
    start : dict, optional
        A starting point in SI units; default from the closed forms (:func:`_initial`).
    noise : float or dict, optional
        The data's relative noise level (0.02 for 2 %), or {source: level}; default
        estimated from replicates or a smooth fit of each data set.
    max_seconds : float, optional
        The time the fit may take (default MAX_FIT_SECONDS); past it the fit stops at
        its best point so far with ``converged`` False and a message saying so.

    Returns
    -------
    FitResult
        ``.parameters``, ``.uncertainties``, ``.status``, ``.diagnostics``,
        ``.compare()``, ``.to_json()``.
    """
    from scipy.optimize import least_squares

    sets = _sets_of(data)
    if not sets:
        raise NatmetricInputError("give one or more data files", ("data",))
    check_number("max_seconds", max_seconds, "> 0", "s")
    for d in sets:
        check_data(d)
    points = sum(d.size for d in sets)
    if points < len(PARAMETERS) or (points == len(PARAMETERS) and noise is None):
        # fewer points than parameters determine nothing; as many, without a noise
        # level, fit exactly and leave no scatter to give an uncertainty
        raise NatmetricInputError(
            f"data: {points} point(s) for {len(PARAMETERS)} parameters (S, sigma_Y, eta_p); "
            f"give at least {len(PARAMETERS) + 1}, or {len(PARAMETERS)} with the noise "
            "level", ("data",))  # fmt: skip
    levels = noise.values() if isinstance(noise, dict) else [] if noise is None else [noise]
    for level in levels:
        if isinstance(level, bool) or not (isinstance(level, int | float) and 0 < level < 1):
            raise NatmetricInputError(f"noise must be a relative level in (0, 1), got {level!r}",
                                      ("noise",))  # fmt: skip
    box = _bounds(bounds)
    lo = np.log([box[p][0] for p in PARAMETERS])
    hi = np.log([box[p][1] for p in PARAMETERS])
    t0 = time.perf_counter()
    x0 = np.log([start[p] for p in PARAMETERS]) if start else _initial(sets, lo, hi)
    x0 = np.clip(x0, lo + 1e-9, hi - 1e-9)
    LOG.info("fit: starting from the closed forms, S = %.4g Pa, sigma_Y = %.4g Pa, "
             "eta_p = %.4g Pa s (%.1f s)", *np.exp(x0), time.perf_counter() - t0)  # fmt: skip
    width = sum(_width(d) for d in sets)
    calls = {"n": 0, "shown": time.perf_counter(), "best": (math.inf, x0), "budget": True}

    def residual(x):
        if calls["budget"] and time.perf_counter() - t0 > max_seconds:
            raise _OutOfTime
        calls["n"] += 1
        try:
            r = np.concatenate(_residual_sets(_material_of(x), sets))
        except NatmetricInputError:  # outside the model's range: far from any data
            return np.full(width, 1e3)
        now = time.perf_counter()
        if now - calls["shown"] > 1.0:
            calls["shown"] = now
            LOG.info("fit: %d evaluations, rms %.3g (relative), %.0f s", calls["n"],
                     float(np.sqrt(np.mean(r * r))), now - t0)  # fmt: skip
        if float(r @ r) < calls["best"][0]:
            calls["best"] = (float(r @ r), np.array(x, dtype=float))
        return r

    options = dict(bounds=(lo, hi), x_scale=1.0, diff_step=1e-4, xtol=XTOL, ftol=TOL, gtol=TOL)
    try:
        sol = least_squares(residual, x0, max_nfev=400, **options)
    except _OutOfTime:  # the best point so far, with its Jacobian, marked not converged
        calls["budget"] = False
        LOG.warning("fit: stopped after %.0f s (%d evaluations), the time budget, before "
                    "converging", time.perf_counter() - t0, calls["n"])  # fmt: skip
        sol = least_squares(residual, calls["best"][1], max_nfev=1, **options)
        sol.success = False
        sol.message = (f"stopped after {max_seconds:g} s ({calls['n']} evaluations), the "
                       "time budget, before converging: the result is not a fit")
    LOG.info("fit: done after %d evaluations (%.1f s)", calls["n"], time.perf_counter() - t0)
    x = sol.x.copy()
    S_fit = math.exp(x[0])
    status: dict[str, str] = {}
    for i, p in enumerate(PARAMETERS):
        if x[i] <= lo[i] + 1e-6 or sol.active_mask[i] < 0:
            status[p] = "lower-bound"
        elif x[i] >= hi[i] - 1e-6 or sol.active_mask[i] > 0:
            status[p] = "upper-bound"
    if "sigma_Y" not in status and math.exp(x[1]) >= CEILING * S_fit * (1 - 1e-6):
        status["sigma_Y"] = "ceiling"
        x[1] = math.log(CEILING * S_fit)
    m = _material_of(x)
    r_sets = _residual_sets(m, sets)
    r = np.concatenate(r_sets)
    dof = max(1, r.size - len(PARAMETERS))
    s2 = float(r @ r) / dof
    J = sol.jac
    # a parameter the data leave undetermined has a huge uncertainty and drags the others'
    # with it through the correlations: hold those a bound or the ceiling holds, drop the
    # worst until every one left is determined, and give the others' uncertainties with
    # the held and dropped ones fixed
    free = [i for i, p in enumerate(PARAMETERS) if p not in status]
    cov = np.full((3, 3), np.nan)
    rel = np.full(3, np.inf)
    while free:
        cov = np.full((3, 3), np.nan)
        _, sv, vt = np.linalg.svd(J[:, free], full_matrices=False)
        inv = np.where(sv > 1e-150 * max(sv.max(), 1e-300), 1.0 / np.maximum(sv, 1e-150) ** 2,
                       np.inf)  # fmt: skip
        with np.errstate(invalid="ignore", over="ignore"):
            c = (vt.T * inv) @ vt * s2
        for a, i in enumerate(free):
            for b_, j in enumerate(free):
                cov[i, j] = c[a, b_]
        rel = np.sqrt(np.abs(np.diag(cov)))
        rel = np.where(np.isfinite(rel), rel, np.inf)
        worst = max(free, key=lambda i: rel[i])
        if rel[worst] <= UNIDENTIFIED:
            break
        status[PARAMETERS[worst]] = "unidentified"
        free.remove(worst)
    for p in PARAMETERS:
        status.setdefault(p, "identified")
    status = {p: status[p] for p in PARAMETERS}
    ok = np.array([status[p] == "identified" for p in PARAMETERS])
    rel = np.where(ok, rel, np.inf)
    cov = np.where(np.outer(ok, ok), cov, np.nan)
    corr = [[float(cov[i, j] / math.sqrt(cov[i, i] * cov[j, j]))
             if np.isfinite(cov[i, j]) and cov[i, i] * cov[j, j] > 0 else None
             for j in range(3)] for i in range(3)]  # fmt: skip
    params = {"S": m.S, "sigma_Y": m.sigma_Y, "eta_p": m.eta_p}
    result = FitResult(
        parameters=params,
        uncertainties={p: (params[p] * float(rel[i]) if ok[i] else None)
                       for i, p in enumerate(PARAMETERS)},
        relative_uncertainties={p: (float(rel[i]) if ok[i] else None)
                                for i, p in enumerate(PARAMETERS)},
        status=status,
        correlation=corr,
        residuals={d.source: float(np.sqrt(np.mean(rs**2))) for d, rs in zip(sets, r_sets,
                                                                             strict=True)},
        cost=float(0.5 * r @ r),
        converged=bool(sol.success),
        message=str(sol.message),
        bounds=box,
        diagnostics=_diagnose(sets, r_sets, status, noise, params),
        sources=[d.source for d in sets],
        data=sets,
        set_residuals=r_sets,
    )  # fmt: skip
    return result


def compare_models(result: FitResult) -> list[dict]:
    """natmetric's fit beside the standard models (:mod:`.models`) on the same data, with
    the same residuals, ranked by AIC: for flow curves Bingham, Herschel-Bulkley and
    Casson, for oscillations the elastic, perfectly plastic element, and for data of
    both kinds each flow model with that element (their parameters counted together)."""
    from natmetric.scenes.rheo.models import FLOW_MODELS, OSCILLATION_MODELS, fit_standard

    sets = result.data
    LOG.info("fit: the standard models on the same data")
    kinds = {d.kind for d in sets}
    by_kind = {
        kind: [fit_standard(m, [d for d in sets if d.kind == kind]) for m in models]
        for kind, models in (("flow-curve", FLOW_MODELS), ("oscillation", OSCILLATION_MODELS))
        if kind in kinds
    }
    combos = [[f] for f in by_kind.get("flow-curve", [None])]
    if "oscillation" in by_kind:
        combos = [[*c, o] for c in combos for o in by_kind["oscillation"]]
    rows = [_row("natmetric (S, sigma_Y, eta_p)", dict(zip(PARAMETERS, ((result.parameters[p],
                 result.uncertainties[p], UNITS_OF[p]) for p in PARAMETERS), strict=True)),
                 dict(zip(result.sources, result.set_residuals, strict=True)), 3)]  # fmt: skip
    for combo in combos:
        parts = [f for f in combo if f is not None]
        params, per_set = {}, {}
        for f in parts:
            for p, u in zip(f.model.parameters, f.model.units, strict=True):
                params[p] = (f.parameters[p], f.uncertainties[p], u)
            per_set.update(f.residuals)
        name = " + ".join(f.model.name for f in parts)
        rows.append(_row(name, params, per_set, sum(len(f.model.parameters) for f in parts)))
    per = [row.pop("_r") for row in rows]
    ordered = [np.concatenate([r[s] for s in result.sources]) for r in per]
    n = int(ordered[0].size)
    for row, r in zip(rows, ordered, strict=True):
        row.update(
            information(float(r @ r), n, row["k"]), points=n, rms=float(np.sqrt(np.mean(r * r)))
        )
    rows.sort(key=lambda row: row["aic"])
    best = rows[0]["aic"]
    weights = [math.exp(-0.5 * (row["aic"] - best)) for row in rows]
    for rank, (row, w) in enumerate(zip(rows, weights, strict=True), start=1):
        row.update(rank=rank, delta_aic=row["aic"] - best, weight=w / sum(weights))
    return [finite_json(row) for row in rows]


def ranking(rows: list[dict]) -> str:
    """The comparison in words: whether the data call for natmetric's model (tied within
    an AIC difference of 2, the usual threshold)."""
    ours = next(r for r in rows if r["model"].startswith("natmetric"))
    others = [r for r in rows if r is not ours]
    if not others:
        return "natmetric's model is the only one compared"
    best = min(others, key=lambda r: r["aic"])
    gap = best["aic"] - ours["aic"]
    if gap > 2:
        return (
            f"natmetric's model ranks first by AIC; the next, {best['model']}, is {gap:.1f} behind"
        )
    if gap >= -2:
        return f"natmetric's model and {best['model']} are tied by AIC (within {abs(gap):.1f})"
    return (
        f"the data call for {best['model']} rather than natmetric's model (AIC lower by {-gap:.1f})"
    )


def _row(name: str, params: dict, per_set: dict, k: int) -> dict:
    return {"model": name, "k": k,
            "parameters": {p: v for p, (v, _, _) in params.items()},
            "uncertainties": {p: u for p, (_, u, _) in params.items()},
            "units": {p: unit for p, (_, _, unit) in params.items()},
            "rms_per_set": {s: float(np.sqrt(np.mean(r * r))) for s, r in per_set.items()},
            "_r": per_set}  # fmt: skip


def read_fit(path: str | Path) -> FitResult:
    """A fit file (``natmetric fit --json > fit.json``), checked: the same
    :class:`FitResult` the fit returned, without its data."""
    return FitResult.from_summary(fit_object(path), str(path))
