"""The standard rheometric protocols on homogeneous 3-D simple shear, each as a Dataset.

Every protocol integrates a committed kernel generated from the declarations of
:mod:`natmetric.scenes.rheo.declaration` (RK4) in the units of section IV D:
stress in S, time in tau0 = eta_p/S, the shear rate in 1/tau0.  Each returns an
:class:`xarray.Dataset` whose variables carry long_name and units, and whose
attributes hold the protocol, its parameters and the summary numbers (the
overshoot, the residual stress, the crossover, ...).  ``material=`` (a
:class:`Material`) adds the same curves in SI units.

* :func:`flow_curve`: steady stress against rate, beside the closed form of
  steady 3-D shear from (*3) (:func:`steady_stress`);
* :func:`startup`: the stress growth at a constant rate, its overshoot;
* :func:`creep`: the strain under a constant stress (an elastic step, then flow
  above yield);
* :func:`relaxation`: the stress after cessation of steady shear, and the
  residual stress it relaxes to, beside its closed form at Eps = (sigma_Y/S)^2;
* :func:`step_strain`: the stress after a strain step;
* :func:`oscillation`, :func:`saos` and :func:`laos`: G', G'' of the first
  harmonic, I3/I1 and the Lissajous-Bowditch curves.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import MAX_ODE_STEPS, ODE_DT, SAMPLE_INTERVAL, STATUS, time_grid
from natmetric.params import check_number
from natmetric.scenes.rheo.params import RATE
from natmetric.studies.driver import Forcing, Setup, integrate
from natmetric.studies.units import Material

DT = ODE_DT  # tau0, RK4
#: the largest strain a step at a shear rate may take: from rate 10/tau0 on the step is
#: MAX_STRAIN_STEP/rate, so that a fast startup is integrated (not blown up by the step)
MAX_STRAIN_STEP = 0.05
#: a protocol's numbers that a run measures: None (null) when the run did not end "ok"
MEASURED = frozenset({"overshoot_stress", "overshoot_strain", "steady_stress", "final_strain",
                      "final_rate", "stress_at_cessation", "residual_stress", "residual_n1",
                      "initial_stress", "final_stress", "G_storage", "G_loss", "I3_I1",
                      "stress_amplitude"})  # fmt: skip


def rate_step(rate: float, t_end: float) -> float:
    """The RK4 step at a shear rate: DT, or shorter so that rate dt <= MAX_STRAIN_STEP; an
    error naming the rate when that takes more than MAX_ODE_STEPS steps to ``t_end``."""
    dt = DT if rate * DT <= MAX_STRAIN_STEP else MAX_STRAIN_STEP / rate
    if t_end / dt > MAX_ODE_STEPS:
        raise NatmetricInputError(
            f"rate = {rate:g} (1/tau0) to t_end = {t_end:g} tau0 needs {t_end / dt:.3g} steps "
            f"(a strain of at most {MAX_STRAIN_STEP:g} a step); at most {MAX_ODE_STEPS:.0e}",
            ("rate", "t_end"),
        )
    return dt


COMPONENTS = ("bxx", "byy", "bzz", "bxy", "bxz", "byz")


def _check(name: str, v, valid: str, units: str = "") -> float:
    return check_number(name, v, valid, units)


def _yield(v) -> float:
    return _check("yield_", v, "[0, 1)", "sigma_Y/S")


@cache
def kernel(name: str):
    """A committed rheometer kernel: ``rate``, ``oscillation`` or ``stress``."""
    from natmetric.generated import rheo_oscillation_kernel, rheo_rate_kernel, rheo_stress_kernel

    return {"rate": rheo_rate_kernel, "oscillation": rheo_oscillation_kernel,
            "stress": rheo_stress_kernel}[name]  # fmt: skip


def _run(name: str, q0, p, sched, t_end: float, *, dt: float = DT, every: int | None = None):
    """RK4 from q0 to t_end -> (status, times, samples[time, field]); ``p`` the kernel's
    parameters after the schedule's factor, ``sched`` the schedule's parameters."""
    k = kernel(name)
    dt, n_steps = time_grid(t_end, dt)
    if n_steps > MAX_ODE_STEPS:
        raise NatmetricInputError(
            f"{n_steps:.3g} steps of {dt:g} tau0 to t_end = {t_end:g}; at most {MAX_ODE_STEPS:.0e}",
            ("t_end",),
        )
    every = every or max(1, round(SAMPLE_INTERVAL / dt))
    p_on = np.array([1.0, *p])
    p_off = np.array([0.0, *p])
    run = integrate(Setup(kernel=k, q0=np.array(q0, dtype=float), p_on=p_on, p_off=p_off,
                          dt=dt, steps=n_steps, forcing=Forcing(sched[0], tuple(sched[1:])),
                          sample_every=every))  # fmt: skip
    history = run.history
    ok = np.isfinite(history).all(axis=0)
    return run.status, np.nonzero(ok)[0] * every * dt, history[:, ok].T


def _rest() -> np.ndarray:
    return np.array([1.0, 1.0, 1.0, 0.0, 0.0, 0.0])


#: a protocol's inputs, kept as the Dataset's attributes (its results are variables)
INPUTS = ("protocol", "rate", "yield", "stress", "t_flow", "strain", "amplitude", "omega",
          "status")  # fmt: skip
#: long_name and scale (natmetric.studies.cf) of the protocols' variables and results
NAMES: dict[str, tuple[str, str]] = {
    "sigma": ("shear stress sigma_xz", "S"),
    "strain": ("shear strain gamma", "1"),
    "rate": ("shear rate", "1/tau0"),
    "strain_rate": ("shear rate", "1/tau0"),
    "shear_rate": ("shear rate", "1/tau0"),
    "omega": ("angular frequency", "1/tau0"),
    "strain_amplitude": ("strain amplitude gamma_0", "1"),
    "sigma_closed_form": ("steady shear stress in closed form", "S"),
    "G_storage": ("storage modulus G' of the first harmonic", "S"),
    "G_loss": ("loss modulus G'' of the first harmonic", "S"),
    "I3_I1": ("third over first harmonic of the stress", "1"),
    "overshoot_stress": ("largest stress of the startup (the overshoot)", "S"),
    "overshoot_strain": ("strain at the overshoot", "1"),
    "steady_stress": ("stress at the end of the startup", "S"),
    "closed_form_stress": ("steady shear stress at the rate, in closed form", "S"),
    "shear_yield_stress": ("shear stress below which steady shear does not flow", "S"),
    "final_strain": ("strain at the end", "1"),
    "final_rate": ("shear rate at the end", "1/tau0"),
    "closed_form_rate": ("steady shear rate at the stress, in closed form", "1/tau0"),
    "stress_at_cessation": ("shear stress when the shear stops", "S"),
    "residual_stress": ("residual shear stress at the end", "S"),
    "closed_form_residual": ("residual shear stress in closed form", "S"),
    "residual_n1": ("residual first normal stress difference N1", "S"),
    "initial_stress": ("shear stress after the strain step", "S"),
    "final_stress": ("shear stress at the end", "S"),
    "stress_amplitude": ("largest shear stress over the last two cycles", "S"),
    "crossover_amplitude": ("strain amplitude where G' = G''", "1"),
    "crossover_stress": ("stress amplitude at the crossover", "S"),
    "yield_amplitude": ("strain amplitude at which the elastic stress reaches yield", "1"),
}


def _var(dims: tuple[str, ...], values, name: str, long_name: str | None = None):
    """A protocol's variable: its values with the CF attributes of NAMES (or ``long_name``)."""
    from natmetric.studies.dataset import info

    attrs = info(name, NAMES)
    if long_name:
        attrs["long_name"] = long_name
    return (dims, np.asarray(values, dtype=float), attrs)


def _dataset(protocol: str, data: dict, coords: dict, attrs: dict):
    """A protocol's Dataset: ``data`` and ``coords`` as xarray takes them, the inputs of
    ``attrs`` as attributes and its results as 0-d variables (CF-1.10)."""
    import xarray as xr

    from natmetric.studies.dataset import finish, provenance, results

    if attrs.get("status", "ok") != "ok":  # a run that blew up measured nothing
        attrs = {k: (None if k in MEASURED else v) for k, v in attrs.items()}
    inputs = {k: v for k, v in attrs.items() if k in INPUTS}
    more, scalars = results({k: v for k, v in attrs.items() if k not in INPUTS}, NAMES)
    meta = provenance(f"rheo {protocol}", {}) | inputs | more
    return finish(xr.Dataset({**data, **scalars}, coords=coords, attrs=meta))


def _series(protocol: str, times, samples, attrs: dict, extra: dict | None = None):
    """A protocol's Dataset on ``time``: sigma, N1, N2 (and ``extra`` variables)."""
    b = {c: samples[:, i] for i, c in enumerate(COMPONENTS) if i < samples.shape[1]}
    data = {"sigma": _var(("time",), b["bxz"], "sigma"),
            "n1": _var(("time",), b["bxx"] - b["bzz"], "n1"),
            "n2": _var(("time",), b["byy"] - b["bzz"], "n2")}  # fmt: skip
    for name, values in (extra or {}).items():
        data[name] = _var(("time",), values, name)
    coords = {"time": _var(("time",), times, "time")}
    return _dataset(protocol, data, coords, attrs)


def _si(ds, material: Material | None):
    """``ds`` with the SI form of every quantity beside it (``material`` given)."""
    from natmetric.studies.dataset import finish

    return finish(ds, material)


# --- steady shear: the closed form ---------------------------------------------------


def steady_state(s: float, yield_: float) -> tuple[float, float, float]:
    """Steady 3-D simple shear at shear stress s = sigma_xz/S, from the kernel's rates at
    d_t b = 0: b_yy = b_zz = K, b_xz = s, b_xx = K + 2 s^2/K with K^3 + K s^2 = 1 (det b
    = 1), Eps = 3 K + 2 s^2/K - 3, and the rate nu(Eps) s / K, nu of (*3).  Returns
    (rate in 1/tau0, N1/S, K)."""
    roots = np.roots([1.0, 0.0, s * s, -1.0])
    K = float(max(r.real for r in roots if abs(r.imag) < 1e-9))
    eps = 3 * K + 2 * s * s / K - 3
    nu = max(0.0, 1.0 - yield_ / math.sqrt(eps)) if eps > 0 else 0.0
    return nu * s / K, 2 * s * s / K, K


@cache
def shear_yield_stress(yield_: float) -> float:
    """The shear stress sigma_xz/S below which steady shear does not flow: Eps(s) =
    (sigma_Y/S)^2 (slightly above sigma_Y/S: Eps ~ s^2 (1 + ...))."""
    from scipy.optimize import brentq

    if yield_ == 0:
        return 0.0

    def eps_minus(s: float) -> float:
        K = _steady_K(s)
        return 3 * K + 2 * s * s / K - 3 - yield_**2

    hi = 1.0
    while eps_minus(hi) < 0:
        hi *= 2
    return float(brentq(eps_minus, 0.0, hi, xtol=1e-15))


def _steady_K(s: float) -> float:
    """K of steady shear at the shear stress s: the real root of K^3 + K s^2 = 1 (det b
    = 1), 2 (s/sqrt 3) sinh(asinh((3 sqrt 3/2)/s^3)/3), refined by one Newton step (math,
    not numpy: root finders call it often)."""
    if s < 1e-100:
        return 1.0
    K = 2 * s / math.sqrt(3) * math.sinh(math.asinh(1.5 * math.sqrt(3) / s**3) / 3)
    return K - (K**3 + K * s * s - 1) / (3 * K * K + s * s)


def _steady_rate(s: float, yield_: float) -> float:
    """The rate of steady shear at the stress s, nu(Eps) s / K (:func:`steady_state`)."""
    K = _steady_K(s)
    eps = 3 * K + 2 * s * s / K - 3
    nu = max(0.0, 1.0 - yield_ / math.sqrt(eps)) if eps > 0 else 0.0
    return nu * s / K


def steady_stress(rate: float, yield_: float) -> float:
    """The closed-form steady shear stress sigma_xz/S at ``rate`` (1/tau0), (*3)."""
    from scipy.optimize import brentq

    if rate <= 0:
        return shear_yield_stress(yield_)
    lo = shear_yield_stress(yield_)
    hi = max(2 * lo, 1.0)
    if _steady_rate(lo, yield_) >= rate:  # a rate within rounding of yield's own
        return lo
    while _steady_rate(hi, yield_) < rate:  # at large rates s ~ rate^(1/3)
        hi *= 2
    return float(brentq(lambda s: _steady_rate(s, yield_) - rate, lo, hi, xtol=1e-15))


def steady_stresses(rates, yield_: float) -> np.ndarray:
    """:func:`steady_stress` at each of ``rates``: what a fit to a flow curve evaluates."""
    return np.array([steady_stress(float(r), yield_) for r in np.ravel(rates)])


def settle_time(rate: float, yield_: float) -> float:
    """Long enough for the stress at ``rate`` to settle (tau0): 400 + 30 (sigma_Y/S)/rate,
    the elastic loading up to yield and the slow relaxation just above it."""
    return 400.0 + 30.0 * yield_ / rate


# --- the protocols ----------------------------------------------------------------------


def startup(rate: float, yield_: float, t_end: float | None = None, material=None):
    """Stress growth from rest at a constant shear rate: the stress overshoot."""
    rate = RATE.check("rate", rate)
    yield_ = _yield(yield_)
    t_end = settle_time(rate, yield_) if t_end is None else t_end
    t_end = _check("t_end", t_end, "> 0", "tau0")
    status, t, q = _run("rate", _rest(), (rate, math.inf, yield_, t_end),
                        ("step", math.inf, 0.0, rate, math.inf, yield_, t_end), t_end,
                        dt=rate_step(rate, t_end))  # fmt: skip
    sigma = q[:, 4]
    k = int(np.argmax(sigma)) if sigma.size else 0
    attrs = {"protocol": "startup", "rate": rate, "yield": yield_, "status": STATUS[status],
             "overshoot_stress": float(sigma[k]) if sigma.size else None,
             "overshoot_strain": float(rate * t[k]) if sigma.size else None,
             "steady_stress": float(sigma[-1]) if sigma.size else None,
             "closed_form_stress": steady_stress(rate, yield_)}  # fmt: skip
    ds = _series("startup", t, q, attrs, {"strain": rate * t})
    return _si(ds, material)


def flow_curve(rates, yield_: float, material=None):
    """Steady shear stress and N1 against the rate (integrated to steady), beside the
    closed form of (*3) (:func:`steady_stress`)."""
    yield_ = _yield(yield_)
    rates = [RATE.check("rate", r) for r in rates]
    if not rates:
        raise NatmetricInputError("rates: give one or more shear rates", ("rates",))
    sig, n1, closed, steady = [], [], [], []
    for rate in rates:
        ds = startup(rate, yield_)
        tail = ds["sigma"].values[-int(10 / SAMPLE_INTERVAL) :]
        sig.append(float(tail[-1]))
        n1.append(float(ds["n1"].values[-1]))
        closed.append(steady_stress(rate, yield_))
        steady.append(bool(np.ptp(tail) <= 1e-6 * max(abs(tail[-1]), 1e-12)))
    from natmetric.studies.dataset import info

    axis = ("shear_rate",)
    coords = {"shear_rate": _var(axis, rates, "shear_rate")}
    data = {
        "sigma": _var(axis, sig, "sigma", "steady shear stress sigma_xz"),
        "sigma_closed_form": _var(axis, closed, "sigma_closed_form"),
        "n1": _var(axis, n1, "n1", "steady first normal stress difference N1"),
        "steady": (axis, np.array(steady, dtype=np.int8), info("steady")),
    }
    meta = {"protocol": "flow-curve", "yield": yield_,
            "shear_yield_stress": shear_yield_stress(yield_)}
    ds = _dataset("flow-curve", data, coords, meta)
    return _si(ds, material)


def creep(stress: float, yield_: float, t_end: float = 200.0, material=None):
    """The strain under a shear stress imposed at t = 0 (the elastic step gamma = s, then
    flow where the stress is above yield)."""
    stress = _check("stress", stress, "[0, 1)", "sigma_xz/S")
    yield_ = _yield(yield_)
    t_end = _check("t_end", t_end, "> 0", "tau0")
    k = kernel("stress")
    q0 = np.array([1.0 + stress**2, 1.0, 1.0, 0.0, 0.0])  # b = F F^T after the step
    status, t, q = _run("stress", q0, (stress, yield_, t_end),
                        ("step", math.inf, 0.0, stress, yield_, t_end), t_end)  # fmt: skip
    obs = k.observables_numpy(*q.T, 1.0, stress, yield_, t_end)
    rate = np.broadcast_to(np.asarray(obs["rate"], dtype=float), t.shape)
    strain = stress + np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t))])
    full = np.column_stack([q[:, :4], np.full(t.shape, stress), q[:, 4]])
    attrs = {"protocol": "creep", "stress": stress, "yield": yield_, "status": STATUS[status],
             "final_strain": float(strain[-1]), "final_rate": float(rate[-1]),
             "closed_form_rate": steady_state(stress, yield_)[0]}  # fmt: skip
    ds = _series("creep", t, full, attrs, {"strain": strain, "rate": rate})
    return _si(ds, material)


def relaxation(rate: float, yield_: float, t_flow: float | None = None, t_after: float = 300.0,
               material=None):  # fmt: skip
    """Steady shear at ``rate`` until t_flow, then the rate set to 0: the stress relaxes to
    a residual one, the memory of the flow (the slope's residual alpha in shear).

    The closed form: with no rate, d_t b = nu (K 1 - b), so the deviator of b keeps its
    shape and shrinks by one factor lam while tr b = 3 m; the relaxation ends at
    Eps = 3 m - 3 = (sigma_Y/S)^2, and det(m 1 + lam D) = 1 gives lam (D the deviator at
    cessation): the residual stress is lam D_xz (``closed_form_residual``)."""
    rate = RATE.check("rate", rate)
    yield_ = _yield(yield_)
    t_flow = settle_time(rate, yield_) if t_flow is None else t_flow
    t_flow = _check("t_flow", t_flow, "> 0", "tau0")
    t_after = _check("t_after", t_after, "> 0", "tau0")
    t_end = t_flow + t_after
    status, t, q = _run("rate", _rest(), (rate, t_flow, yield_, t_end),
                        ("step", t_flow, 0.0, rate, t_flow, yield_, t_end), t_end,
                        dt=rate_step(rate, t_end))  # fmt: skip
    k_stop = int(np.argmin(np.abs(t - t_flow)))
    residual = residual_closed_form(q[k_stop], yield_)
    attrs = {"protocol": "relaxation", "rate": rate, "yield": yield_, "t_flow": t_flow,
             "status": STATUS[status], "stress_at_cessation": float(q[k_stop, 4]),
             "residual_stress": float(q[-1, 4]), "closed_form_residual": residual,
             "residual_n1": float(q[-1, 0] - q[-1, 2])}  # fmt: skip
    keep = t >= t_flow - 10.0
    ds = _series("relaxation", t[keep] - t_flow, q[keep], attrs)
    ds["time"].attrs["long_name"] = "time since the shear stopped"
    return _si(ds, material)


def residual_closed_form(b: np.ndarray, yield_: float) -> float | None:
    """The residual sigma_xz/S the relaxation from ``b`` (COMPONENTS order) ends at (see
    :func:`relaxation`); None when b is already at rest below yield."""
    B = np.array([[b[0], b[3], b[4]], [b[3], b[1], b[5]], [b[4], b[5], b[2]]])
    if np.trace(B) - 3 <= yield_**2:
        return None
    D = B - np.trace(B) / 3 * np.eye(3)
    m = 1 + yield_**2 / 3
    # det(m 1 + lam D) = m^3 + m lam^2 (-I2) + lam^3 det D with tr D = 0
    i2 = 0.5 * (np.trace(D) ** 2 - np.trace(D @ D))
    roots = np.roots([np.linalg.det(D), m * i2, 0.0, m**3 - 1.0])
    real = [r.real for r in roots if abs(r.imag) < 1e-9 and 0 < r.real <= 1 + 1e-12]
    return float(min(real) * D[0, 2]) if real else None


def step_strain(strain: float, yield_: float, t_end: float = 100.0, material=None):
    """A strain step of ``strain`` at t = 0 (b = F F^T of the shear), then no rate: below
    yield nothing relaxes (a solid); above, the stress relaxes to a residual."""
    strain = _check("strain", strain, "")
    yield_ = _yield(yield_)
    q0 = np.array([1.0 + strain**2, 1.0, 1.0, 0.0, strain, 0.0])
    status, t, q = _run("rate", q0, (0.0, math.inf, yield_, t_end),
                        ("step", math.inf, 0.0, 0.0, math.inf, yield_, t_end), t_end)  # fmt: skip
    attrs = {"protocol": "step-strain", "strain": strain, "yield": yield_,
             "status": STATUS[status], "initial_stress": float(q[0, 4]),
             "final_stress": float(q[-1, 4]),
             "closed_form_residual": residual_closed_form(q0, yield_)}  # fmt: skip
    return _si(_series("step-strain", t, q, attrs), material)


def _cycles(amplitude: float, omega: float, yield_: float, cycles: int, per_cycle: int):
    """The oscillation integrated: (numbers, times, samples, applied strain, steps per
    cycle); see :func:`oscillation`."""
    amplitude = _check("amplitude", amplitude, "> 0")
    omega = _check("omega", omega, "> 0", "1/tau0")
    yield_ = _yield(yield_)
    period = 2 * math.pi / omega
    per_cycle = max(per_cycle, math.ceil(period / 0.02))
    dt = period / per_cycle
    t_end = cycles * period
    status, t, q = _run("oscillation", _rest(), (amplitude, omega, yield_, t_end),
                        ("formula", math.inf, omega, amplitude, omega, yield_, t_end), t_end,
                        dt=dt, every=1)  # fmt: skip
    # the strain the kernel applies: its rate is taken at the middle of each step, so
    # gamma_n = sum of amplitude omega cos(omega (k + 1/2) dt) dt, amplitude sin(omega t)
    # times x/sin(x), x = omega dt / 2; the moduli are the stress's harmonics over the strain's
    rates = amplitude * omega * np.cos(omega * (np.arange(len(t) - 1) + 0.5) * dt)
    applied = np.concatenate([[0.0], np.cumsum(rates * dt)])
    last = slice(len(t) - 2 * per_cycle - 1, len(t) - 1)  # two whole cycles
    tt, sig, gam = t[last], q[last, 4], applied[last]
    phase = omega * tt
    c1 = 2 / len(tt) * np.sum(sig * np.exp(-1j * phase))
    c3 = 2 / len(tt) * np.sum(sig * np.exp(-3j * phase))
    s1 = 2 / len(tt) * np.sum(gam * np.exp(-1j * phase))  # = -i amplitude x/sin(x)
    modulus = c1 / s1
    g1, g2 = float(modulus.real), float(modulus.imag)
    numbers = {"amplitude": amplitude, "omega": omega, "yield": yield_, "status": STATUS[status],
               "G_storage": g1, "G_loss": g2, "I3_I1": float(abs(c3) / abs(c1)),
               "stress_amplitude": float(np.abs(sig).max())}  # fmt: skip
    return numbers, t, q, applied, per_cycle


def harmonics(amplitude: float, omega: float, yield_: float, cycles: int = 12,
              per_cycle: int = 400) -> dict:  # fmt: skip
    """The numbers of :func:`oscillation` (G', G'', I3/I1, the stress amplitude) without
    its Dataset: what a fit evaluates."""
    return _cycles(amplitude, omega, yield_, cycles, per_cycle)[0]


def oscillation(amplitude: float, omega: float, yield_: float, cycles: int = 12,
                per_cycle: int = 400):  # fmt: skip
    """gamma = amplitude sin(omega t) for ``cycles`` cycles; the last two cycles give the
    first harmonic G' and G'' (in S), the third over the first harmonic I3/I1, and the
    Lissajous-Bowditch curves.  Returns (numbers, Dataset of the last cycle)."""
    numbers, t, q, applied, per_cycle = _cycles(amplitude, omega, yield_, cycles, per_cycle)
    amplitude, omega = numbers["amplitude"], numbers["omega"]
    cyc = slice(len(t) - per_cycle - 1, len(t))
    extra = {"strain": applied[cyc], "strain_rate": amplitude * omega * np.cos(omega * t[cyc])}
    return numbers, _series("oscillation", t[cyc], q[cyc], numbers, extra)


def laos(amplitudes, omega: float, yield_: float, material=None):
    """An amplitude sweep at ``omega``: G', G'' of the first harmonic and I3/I1 against the
    strain amplitude, the crossover G' = G'' (log-interpolated) and the stress amplitude
    there (``crossover_stress``, in S), beside the amplitude at which the elastic stress
    reaches yield (:func:`shear_yield_stress`)."""
    yield_ = _yield(yield_)
    amps = [_check("amplitude", a, "> 0") for a in amplitudes]
    rows = [oscillation(a, omega, yield_)[0] for a in amps]
    g1 = np.array([r["G_storage"] for r in rows])
    g2 = np.array([r["G_loss"] for r in rows])
    i3 = np.array([r["I3_I1"] for r in rows])
    cross = None
    d = g1 - g2
    for k in range(len(amps) - 1):
        if d[k] > 0 >= d[k + 1]:
            la, lb = math.log(amps[k]), math.log(amps[k + 1])
            cross = math.exp(la + (lb - la) * d[k] / (d[k] - d[k + 1]))
            break
    # the stress amplitude at the crossover: where the flow point puts the yield stress
    cross_stress = oscillation(cross, omega, yield_)[0]["stress_amplitude"] if cross else None
    axis = ("strain_amplitude",)
    data = {"G_storage": _var(axis, g1, "G_storage"), "G_loss": _var(axis, g2, "G_loss"),
            "I3_I1": _var(axis, i3, "I3_I1")}  # fmt: skip
    coords = {"strain_amplitude": _var(axis, amps, "strain_amplitude")}
    ds = _dataset("laos", data, coords, {"protocol": "laos", "omega": omega, "yield": yield_,
                                         "crossover_amplitude": cross,
                                         "crossover_stress": cross_stress,
                                         "yield_amplitude":
                                             shear_yield_stress(yield_)})  # fmt: skip
    return _si(ds, material)


def saos(omegas, yield_: float, amplitude: float | None = None, material=None):
    """A frequency sweep at a small amplitude (a tenth of the yield amplitude; 1e-3 for a
    fluid): G' and G'' against omega."""
    yield_ = _yield(yield_)
    amplitude = amplitude or (0.1 * shear_yield_stress(yield_) if yield_ > 0 else 1e-3)
    rows = [oscillation(amplitude, w, yield_)[0] for w in omegas]
    axis = ("omega",)
    data = {"G_storage": _var(axis, [r["G_storage"] for r in rows], "G_storage"),
            "G_loss": _var(axis, [r["G_loss"] for r in rows], "G_loss")}  # fmt: skip
    coords = {"omega": _var(axis, omegas, "omega")}
    ds = _dataset("saos", data, coords, {"protocol": "saos", "amplitude": amplitude,
                                         "yield": yield_})  # fmt: skip
    return _si(ds, material)
