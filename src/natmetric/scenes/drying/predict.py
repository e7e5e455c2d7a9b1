"""From a fitted paste to the memory of an experiment: regime, residual tension, cracks.

A fit (S, sigma_Y, eta_p with their uncertainties: a fit file, as ``natmetric fit``
writes it, read by :func:`natmetric.studies.units.read_fit`) and an experiment in SI
units (a layer of thickness H and density rho, on a slope of angle theta or shaken
horizontally at amplitude A and frequency f for a time T*, or fed down the slope for a
time T* and its supply cut, then dried at a rate R with a tensile strength sigma_c)
become the model's case in the units of section IV D:

    tau0 = eta_p/S,  l0 = eta_p/sqrt(rho S),  h = H/l0,  T*/tau0,
    slope: rho G_x H/S with G_x = g sin(theta);  shaking: rho A omega^2 H/S, omega tau0,
    drying: R tau0 and sigma_c/S.

:func:`predict` runs the history and the drying (:func:`natmetric.scenes.drying.history.crack`;
for the supply cut, the 2-D deposit of :func:`natmetric.scenes.drying.deposit.supply_cut`
dried x by x) at the fitted values, and again for parameters drawn from the fit's uncertainties
(log-normal, with the fit's correlations), so that the regime, the residual
tension and the crack orientation come with how sure they are.  A fit with a parameter
the data do not determine (unidentified, held by a bound or at the model's ceiling) is
refused unless accepted; accepted, those parameters are drawn over their ranges too,
and the prediction names the conclusions that depend on them.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.params import check_number
from natmetric.scenes.drying.flow import DryingCase
from natmetric.scenes.drying.history import crack, residual_memory
from natmetric.studies.layer import SlopeCase
from natmetric.studies.units import CEILING, HELD, PARAMETERS, Material, MaterialFit

G = 9.80665  # m/s^2


@dataclass(frozen=True)
class Experiment:
    """A layer's history and drying in SI units (see the module docstring).

    ``history`` is "slope" (``angle`` in degrees, required), "shake" (``amplitude`` in
    m and ``frequency`` in Hz, both required) or "supply-cut" (``angle``, required);
    ``duration`` is T* in s (the flow or the shaking, after which the layer rests as long
    again; the supply, after which the layer drains and freezes); ``dry_rate`` in 1/s and
    ``strength`` in Pa (both optional: without them no drying is predicted).  A value
    the history does not use (an angle for a shaken layer) is refused by name."""

    history: str
    thickness: float
    density: float
    duration: float
    angle: float | None = None
    amplitude: float | None = None
    frequency: float | None = None
    dry_rate: float | None = None
    strength: float | None = None

    def __post_init__(self) -> None:
        if self.history not in HISTORIES:
            raise NatmetricInputError(
                f"history must be one of {', '.join(HISTORIES)}, got {self.history!r}",
                ("history",),
            )
        for name in ("thickness", "density", "duration"):
            _positive(name, getattr(self, name), "(SI units)")
        uses = {"slope": {"angle": "degrees, in (0, 90)"},
                "shake": {"amplitude": "m, > 0", "frequency": "Hz, > 0"},
                "supply-cut": {"angle": "degrees, in (0, 90)"}}  # fmt: skip
        for name in ("angle", "amplitude", "frequency"):
            v = getattr(self, name)
            if name not in uses[self.history]:
                if v is not None:
                    other = " or ".join(h for h in HISTORIES if name in uses[h])
                    raise NatmetricInputError(f"{name} applies to the {other} history, not to "
                                              f"the {self.history} one", (name,))  # fmt: skip
            elif v is None:
                raise NatmetricInputError(f"{name} is required for the {self.history} history "
                                          f"({uses[self.history][name]})", (name,))  # fmt: skip
        if self.history != "shake":
            _positive("angle", self.angle, "degrees")
            if not self.angle < 90:
                raise NatmetricInputError(f"angle must be in (0, 90) degrees, got {self.angle}",
                                          ("angle",))  # fmt: skip
        else:
            _positive("amplitude", self.amplitude, "(m)")
            _positive("frequency", self.frequency, "(Hz)")
        if (self.dry_rate is None) != (self.strength is None):
            raise NatmetricInputError("give dry_rate and strength together (or neither)",
                                      ("dry_rate", "strength"))  # fmt: skip
        if self.dry_rate is not None:
            _positive("dry_rate", self.dry_rate, "(1/s)")
            _positive("strength", self.strength, "(Pa)")


#: the experiments predict knows
HISTORIES = ("slope", "shake", "supply-cut")
#: grid cells across a fed layer: a prediction in minutes per material, the deposit's
#: memory within some 10 % of the 16 cells' (its far field then says the wall is not
#: resolved: 25 % low at kappa = 800 S); and the layer past the gate, at least the
#: 14 H the far field needs
FED_CELLS, FED_LENGTH = 8, 70.0


def _positive(name: str, v, unit: str) -> None:
    check_number(name, v, "> 0", unit.strip("()"))


def case_of(material: Material, exp: Experiment):
    """The experiment in the units of section IV D: (SlopeCase, DryingCase or None)."""
    S, rho, tau0 = material.S, exp.density, material.tau0
    l0 = material.eta_p / math.sqrt(rho * S)
    if exp.history == "slope":
        forcing = rho * G * math.sin(math.radians(exp.angle)) * exp.thickness / S
        omega = 0.0
    else:
        w = 2 * math.pi * exp.frequency
        forcing = rho * exp.amplitude * w * w * exp.thickness / S
        omega = w * tau0
    t_star = exp.duration / tau0
    case = SlopeCase(h=exp.thickness / l0, forcing=forcing, yield_=material.yield_,
                     t_star=t_star, t_end=2 * t_star, omega=omega)  # fmt: skip
    drying = None
    if exp.dry_rate is not None:
        drying = DryingCase(dry_rate=exp.dry_rate * tau0, strength=exp.strength / S,
                            yield_=material.yield_)  # fmt: skip
    return case, drying


def _fed(material: Material, exp: Experiment) -> dict:
    """The supply cut in the model's units: the layer h = H/l0 fed down the slope (rho g
    l0/S at theta) for T*/tau0, or for the time the model's layer takes to become steady
    where that is shorter (natmetric.scenes.drying.deposit.supply_times: a longer supply
    makes a longer deposit with the same far field, at a cost that grows as its square);
    its deposit's residual tension and, with a drying, its cracks along x."""
    from natmetric.scenes.drying.deposit import FAR, dry_deposit, supply_cut, supply_times
    from natmetric.studies.lubrication import STRESS_LIMIT
    from natmetric.studies.plane import shear_yield_stress

    S, rho, tau0 = material.S, exp.density, material.tau0
    l0 = material.eta_p / math.sqrt(rho * S)
    theta = math.radians(exp.angle)
    gravity = rho * G * l0 / S
    h = exp.thickness / l0
    forcing = gravity * math.sin(theta) * h
    flows = shear_yield_stress(material.yield_) < forcing < STRESS_LIMIT
    steady = supply_times(forcing, material.yield_)[0] if flows else math.inf
    t_cut = min(exp.duration / tau0, steady)  # supply_cut refuses a layer that cannot flow
    dep = supply_cut(h, gravity, theta, material.yield_, t_cut=t_cut, cells=FED_CELLS,
                     length=max(FED_LENGTH, (FAR[1] + 4) * h))  # fmt: skip
    s = dep.summary()
    out = {"h": h, "forcing": forcing, "yield": material.yield_, "t_cut": t_cut,
           "t_cut_s": t_cut * tau0, "status": s["status"], "regime": s["regime"]}  # fmt: skip
    mem = s["memory"]
    tension = mem["tension"] or {}
    out.update({"residual_tension_Pa": tension["max"] * S if tension else None,
                "residual_tension_mean_Pa": tension["mean"] * S if tension else None,
                "alpha_max_mean": (mem["alpha_max"] or {}).get("mean"),
                "far_field_resolved": s["far_field"].get("grid_resolves_wall"),
                "deposit_m": [v * l0 for v in dep.extent]})  # fmt: skip
    if exp.dry_rate is None or dep.regime != "frozen":
        return out
    drying = DryingCase(dry_rate=exp.dry_rate * tau0, strength=exp.strength / S,
                        yield_=material.yield_)  # fmt: skip
    c = dry_deposit(dep, drying).summary()
    normals = c["crack_normals"]
    return {**out, "crack_normal": max(normals, key=normals.get) if normals else None,
            "crack_normals": normals,
            "first_crack_m": c["first_crack_x"] * l0 if c["first_crack_x"] is not None
            else None, "first_crack_normal": c["first_crack_normal"],
            "onset_time_s": c["first_t_onset"] * tau0 if c["first_t_onset"] is not None
            else None}  # fmt: skip


def _one(material: Material, exp: Experiment) -> dict:
    if exp.history == "supply-cut":
        return _fed(material, exp)
    case, drying = case_of(material, exp)
    out = {"h": case.h, "forcing": case.forcing, "yield": case.yield_, "t_star": case.t_star,
           "omega": case.omega, "regime": "shaken" if case.omega else case.regime}  # fmt: skip
    if drying is None:
        memory = residual_memory(exp.history, case)
        if memory["status"] != "ok":
            return {**out, "status": memory["status"], "residual_tension_Pa": None}
        return {**out, "status": "ok",
                "residual_tension_Pa": memory["residual_tension"] * material.S,
                "anisotropy_Pa": memory["anisotropy"] * material.S}  # fmt: skip
    s = crack(exp.history, case, drying).summary()
    S = material.S
    scale = {k: (s[k] * S if s.get(k) is not None else None)
             for k in ("tension_before_drying", "anisotropy_before_drying", "sigma_xx_onset",
                       "sigma_yy_onset")}  # fmt: skip
    return {**out, "status": s["status"], "crack_regime": s["regime"],
            "crack_normal": s["crack_normal"], "tension_ratio": s["tension_ratio"],
            "residual_tension_Pa": scale["tension_before_drying"],
            "anisotropy_Pa": scale["anisotropy_before_drying"],
            "sigma_xx_onset_Pa": scale["sigma_xx_onset"],
            "sigma_yy_onset_Pa": scale["sigma_yy_onset"],
            "onset_time_s": (s["t_onset"] * material.tau0 if s.get("t_onset") is not None
                             else None),
            "shrinkage_onset": s["shrinkage_onset"]}  # fmt: skip


def as_fit(fit) -> MaterialFit:
    """The material of a fit: a :class:`~natmetric.studies.units.MaterialFit`, a fit with a
    ``summary()`` (natmetric.fit, natmetric.read_fit) or a fit file's JSON object."""
    if isinstance(fit, MaterialFit):
        return fit
    if isinstance(fit, dict):
        return MaterialFit.from_json(fit)
    if callable(getattr(fit, "summary", None)):
        return MaterialFit.from_json(fit.summary())
    raise NatmetricInputError(f"fit: give a fit (natmetric.fit, natmetric.read_fit) or "
                              f"its JSON object, got {type(fit).__name__}", ("fit",))  # fmt: skip


#: the most materials a prediction draws, and the draws allowed per material
MAX_SAMPLES = 10_000
DRAWS_PER_SAMPLE = 100


def ranges(fit: MaterialFit) -> dict[str, tuple[float, float]]:
    """The range each parameter the data do not determine is sampled over: its bounds,
    and for sigma_Y at most CEILING S (the model needs sigma_Y < S)."""
    out = {}
    for p in fit.held:
        lo, hi = fit.bounds[p]
        if p == "sigma_Y":
            hi = min(hi, CEILING * fit.parameters["S"])
        out[p] = (min(lo, hi), hi)
    return out


def samples(fit, n: int, seed: int = 2024, vary_held: bool = False) -> list[Material]:
    """``n`` materials drawn from the fit: log-normal about the fitted values with the fit's
    relative uncertainties and correlations; the parameters the data do not determine held
    at their values, or with ``vary_held`` drawn log-uniform over :func:`ranges`.  Draws
    outside the model (sigma_Y >= S) are drawn again, at most DRAWS_PER_SAMPLE times per
    material: a fit whose draws mostly fall outside is refused by name, never looped on."""
    fit = as_fit(fit)
    p = np.array([fit.parameters[k] for k in PARAMETERS])
    rel = np.array([(fit.uncertainties[k] or 0.0) / p[i] for i, k in enumerate(PARAMETERS)])
    corr = np.eye(3)
    if fit.correlation:
        c = np.array([[v if v is not None else 0.0 for v in row] for row in fit.correlation])
        corr = np.where(np.outer(rel > 0, rel > 0), c, np.eye(3))
    cov = corr * np.outer(rel, rel)
    spans = ranges(fit) if vary_held else {}
    rng = np.random.default_rng(seed)
    out: list[Material] = []
    for _ in range(DRAWS_PER_SAMPLE * max(n, 1)):
        if len(out) == n:
            break
        x = np.exp(rng.multivariate_normal(np.log(p), cov, method="eigh"))
        for k, (lo, hi) in spans.items():
            x[PARAMETERS.index(k)] = math.exp(rng.uniform(math.log(lo), math.log(hi)))
        if np.isfinite(x).all() and x[1] < x[0]:
            out.append(Material(float(x[0]), float(x[1]), float(x[2])))
    if len(out) < n:
        raise NatmetricInputError(
            f"fit: {len(out)} of {n} materials drawn from its uncertainties have sigma_Y < S "
            f"after {DRAWS_PER_SAMPLE * n} draws: its values and uncertainties leave the "
            "model (sigma_Y < S); nothing to predict from", ("fit",))  # fmt: skip
    return out


CATEGORIES = ("regime", "status", "crack_regime", "crack_normal")
VALUES = ("residual_tension_Pa", "anisotropy_Pa", "tension_ratio", "onset_time_s",
          "residual_tension_mean_Pa", "alpha_max_mean")


def _safe(material: Material, exp: Experiment) -> dict:
    """One run, or what refused it (a sampled material can leave the model's range)."""
    try:
        return _one(material, exp)
    except NatmetricInputError as exc:
        return {"status": "refused", "reason": str(exc)}


def _spread(central: dict, runs: list[dict]) -> dict:
    spread: dict = {"samples": len(runs)}
    for key in CATEGORIES:
        if key in central:
            spread[key] = dict(Counter(str(r.get(key)) for r in runs))
    for key in VALUES:
        vals = [r[key] for r in runs if r.get(key) is not None]
        if key in central and vals:
            spread[key] = {"mean": float(np.mean(vals)), "std": float(np.std(vals, ddof=1))
                           if len(vals) > 1 else 0.0, "min": float(min(vals)),
                           "max": float(max(vals))}  # fmt: skip
    return spread


def _depends(central: dict, fixed: dict, varied: dict) -> list[str]:
    """The conclusions that change when the undetermined parameters vary: a category that
    takes another value than at the fit, a value whose spread more than doubles."""
    out = []
    for key in CATEGORIES:
        if key in varied and set(varied[key]) != {str(central.get(key))}:
            out.append(key)
    for key in VALUES:
        if key not in varied:
            continue
        a, b = fixed.get(key, {"min": 0.0, "max": 0.0}), varied[key]
        width, wide = a["max"] - a["min"], b["max"] - b["min"]
        if wide > 2 * width + 1e-9 * max(abs(b["mean"]), 1e-300):
            out.append(key)
    return out


def predict(fit, exp: Experiment, n_samples: int = 16, *, accept_unidentified: bool = False,
            seed: int = 2024) -> dict:  # fmt: skip
    """The prediction at the fitted values and its spread over materials drawn from the fit.

    Parameters
    ----------
    fit : FitResult or dict
        From :func:`natmetric.fit` or :func:`natmetric.read_fit` (or its JSON object).
    exp : Experiment
        The layer's history and drying, SI units.
    n_samples : int
        Materials drawn from the fit's uncertainties (16).
    accept_unidentified : bool
        A fit with a parameter the data do not determine (unidentified, held by a bound or
        at the model's ceiling) is refused unless this is True; then those parameters are
        also drawn log-uniform over their ranges (:func:`ranges`), and the prediction says
        which conclusions depend on them (``depends_on_held``).

    Returns
    -------
    dict
        ``material``, ``experiment``, ``prediction`` (at the fitted values),
        ``uncertainty`` (over the samples), and with held parameters ``held`` (each one's
        status and range), ``uncertainty_with_held`` and ``depends_on_held``.
    """
    fit = as_fit(fit)
    if (not isinstance(n_samples, int) or isinstance(n_samples, bool)
            or not 0 <= n_samples <= MAX_SAMPLES):  # fmt: skip
        raise NatmetricInputError(f"n_samples must be an integer in [0, {MAX_SAMPLES}], got "
                                  f"{n_samples!r}", ("n_samples",))  # fmt: skip
    held = fit.held
    if held and not accept_unidentified:
        said = "; ".join(f"{p} is {HELD[s]}" for p, s in held.items())
        raise NatmetricInputError(
            f"the fit does not determine every parameter ({said}): a prediction would rest on "
            f"values the data do not give; refit with bounds the data can hold, or give "
            f"accept_unidentified to sample them over their ranges",
            ("accept_unidentified",),
        )
    best = Material(**fit.parameters)
    central = _one(best, exp)
    runs = [_safe(m, exp) for m in samples(fit, n_samples, seed)] if n_samples else []
    out = {"material": fit.parameters, "experiment": exp.__dict__, "prediction": central,
           "uncertainty": _spread(central, runs)}  # fmt: skip
    if held:
        wide = [_safe(m, exp) for m in samples(fit, n_samples, seed + 1, vary_held=True)]
        varied = _spread(central, wide)
        out["held"] = {p: {"status": s, "range": list(ranges(fit)[p])} for p, s in held.items()}
        out["uncertainty_with_held"] = varied
        out["depends_on_held"] = _depends(central, out["uncertainty"], varied)
    return out
