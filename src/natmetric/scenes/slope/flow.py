"""The slope flow of section IV: its integration and the paper's observables.

A case is a :class:`~natmetric.studies.layer.SlopeCase`, the paper's
nondimensional triple (h = H/l0, forcing = rho G_x H / S, yield_ = sigma_Y / S)
with the forcing time T* and the end time (in tau0 = eta_p/S), plus the grid.
:func:`run_slope` integrates the committed kernel (natmetric.generated.slope_kernel)
through the driver (natmetric.studies.driver, Richtmyer's scheme) from
(alpha, sigma~, U) = (0, 0, 0), the forcing on for 0 < t < T* and off after, and
returns the observables the paper reports (section IV E): the windows, the yield
height and the regimes are the slope's own; the early stopping of a sweep is its
:class:`Settling` controller.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from functools import cache

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import STATUS
from natmetric.numerics.windows import PAPER_STEADY, settled, window_stats
from natmetric.params import check_number
from natmetric.studies.driver import Setup, warm
from natmetric.studies.layer import (
    SlopeCase,
    check_times,
    kernel_parameters,
    regime_of,
    run_layer,
    summarize,
)

#: The observables of `natmetric slope --json` (besides "case" and "energy").
SUMMARY_FIELDS = (
    "status",
    "regime",
    "alpha_max_forced",
    "forced_steady",
    "alpha_wall_forced",
    "wall_steady",
    "flow_steady",
    "alpha_max_residual",
    "residual_steady",
    "yield_height",
    "yield_height_steady",
    "alpha_max_steady",
    "cells",
    "dt",
    "steps",
    "settled_at",
    "frozen_at",
    "wall_seconds",
)


#: The most snapshots a run keeps (``history_every``), and the most values in them.
MAX_SNAPSHOTS = 20_000
MAX_SNAPSHOT_VALUES = 50_000_000


def snapshot_grid(case: SlopeCase, times, every: float | None) -> list[float]:
    """The snapshot times of a run: ``times`` and every ``every`` tau0 from 0 to t_end
    (t_end alone when neither is given), sorted, each checked."""
    wanted = set(check_times(times, case.t_end))
    if every is not None:
        every = check_number("history_every", every)
        count = math.floor(case.t_end / every + 1e-9) + 1 if every > 0 else math.inf
        if not (every > 0 and count <= MAX_SNAPSHOTS
                and count * 3 * (case.cells + 1) <= MAX_SNAPSHOT_VALUES):  # fmt: skip
            raise NatmetricInputError(
                f"history_every must be > 0 and give at most {MAX_SNAPSHOTS} snapshots of "
                f"{case.cells + 1} nodes over t_end = {case.t_end:g}, got {every:g}",
                ("history_every",),
            )
        wanted.update(min(case.t_end, i * every) for i in range(count))
        wanted.add(case.t_end)
    return sorted(wanted) or [case.t_end]


@cache
def kernel():
    """The committed slope kernel (natmetric.generated.slope_kernel), its integrator
    compiled (or loaded from numba's cache) here once."""
    from natmetric.generated import slope_kernel as k

    case = SlopeCase(h=1.0, forcing=0.0, yield_=0.0, t_star=1.0, t_end=1.0, cells=8)
    warm(Setup(kernel=k, q0=np.zeros(0), p_on=kernel_parameters(case),
               p_off=kernel_parameters(case), dt=0.05, steps=1, budget=True))  # fmt: skip
    return k


@dataclass
class SlopeResult:
    """Observables of one run (section IV E); every number is finite or None."""

    case: SlopeCase
    status: str
    regime: str
    alpha_max_forced: float | None
    forced_spread: float | None
    forced_steady: bool
    #: alpha at the wall over the same window: the maximum of the *flowing* solution
    #: (z3) is at the wall, while the spatial maximum can sit in a band above zeta_Y
    #: that yielded during the start-up transient and froze (section IV A)
    alpha_wall_forced: float | None
    #: the paper's steadiness criterion applied to the wall series: near yield the
    #: relaxation time at the wall diverges and the spatial maximum (a frozen band)
    #: looks steady while the wall still approaches (z3)
    wall_steady: bool
    #: the same criterion on the surface velocity U(H): the flow itself is steady
    flow_steady: bool
    alpha_max_residual: float | None
    residual_steady: bool
    yield_height: float | None
    yield_height_steady: float | None
    alpha_max_steady: float | None
    cells: int
    dt: float
    steps: int
    wall_seconds: float
    #: early stopping (``settle=True``): when the forced flow was found steady (the run
    #: jumped to the switch-off) and when the untouched layer was found never to yield
    #: (the run stopped); None: not cut short
    settled_at: float | None
    frozen_at: float | None
    times: np.ndarray = field(repr=False)
    alpha_max: np.ndarray = field(repr=False)
    zeta: np.ndarray = field(repr=False)
    #: the step times of the snapshots (the step nearest each time asked for), ascending
    snapshot_times: np.ndarray = field(repr=False)
    snapshots: np.ndarray = field(repr=False)  # [k, field, node], fields as FIELDS
    #: per unit streamwise length, units S l0^2: work by gravity, dissipated by the
    #: relaxation (both integrated to t_end), kinetic and elastic at t_end, and
    #: work - dissipation - kinetic - elastic (zero for an exact integration)
    energy: dict = field(default_factory=dict)
    #: the times asked for, one per snapshot (snapshot_times holds the step times)
    requested_times: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)
    #: histories sampled with ``times``: alpha at the wall and the surface velocity U(H)
    alpha_wall: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)
    u_surface: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)

    #: the fields of ``snapshots``, in order
    FIELDS = ("alpha", "sigma", "U")

    def summary(self) -> dict:
        """The JSON fields of `natmetric slope --json`."""
        return summarize(self, SUMMARY_FIELDS)

    def to_dataset(self, material=None, density: float | None = None):
        """The run as an :class:`xarray.Dataset` (CF-1.10 metadata).

        Parameters
        ----------
        material : Material, optional
            The paste (natmetric.studies.units.Material, or a fit's): adds the SI form
            of every quantity beside it (``sigma_Pa``, ``time_s``, ...); its
            sigma_Y/S should be the case's ``yield_``.
        density : float, optional
            The paste's density (kg/m^3), for lengths and velocities in SI units.

        Returns
        -------
        xarray.Dataset
            ``alpha``, ``sigma`` (sigma~) and ``U`` on the dims ``time`` (the
            snapshot step times) and ``zeta``; ``alpha_max``, ``alpha_wall`` and
            ``U_surface`` on ``history_time`` (every 0.05 tau0); the summary's
            results as 0-d variables (flags as int8); the case, the status, the
            scene, the natmetric version and the declaration's sha256 as attributes.
        """
        from natmetric.studies.dataset import column_dataset, finish, provenance

        shaken = self.case.omega > 0
        params = {k.rstrip("_"): v for k, v in asdict(self.case).items()}
        attrs = provenance("shaken_layer" if shaken else "slope", params, kernel())
        summary = self.summary()
        values = {k: summary[k] for k in SUMMARY_FIELDS if k != "wall_seconds"}
        values["energy"] = summary["energy"]
        ds = column_dataset(
            self.FIELDS,
            self.snapshots,
            {
                "time": self.snapshot_times,
                "requested_time": self.requested_times,
                "zeta": self.zeta,
                "history_time": self.times,
            },
            {
                "alpha_max": self.alpha_max,
                "alpha_wall": self.alpha_wall,
                "U_surface": self.u_surface,
            },
            attrs,
            values=values,
        )
        return finish(ds, material, density)


def steady_prediction(case: SlopeCase) -> tuple[float | None, float | None]:
    """(zeta_Y, max alpha) of the analytic steady solution (z2)-(z4); None below yield."""
    if not case.yield_ < case.forcing < 1:
        return None, None
    from natmetric.generated import slope_kernel as k

    zeta_Y = k.zeta_yield(case.h, case.forcing, case.yield_)
    return max(0.0, zeta_Y), k.alpha_max_steady(case.forcing)


#: Early stopping (``settle=True``, the sweep's default), checked every SETTLE_CHUNK
#: tau0 over the last settle window (SETTLE_WINDOW tau0 or SETTLE_PERIODS periods 4H of
#: the layer's elastic waves, whichever is longer):
#:
#: * steady flow: during the forcing, once the max of alpha, alpha at the wall and
#:   U(H) each vary by at most SETTLE_TOLERANCE of their mean, the run jumps to the
#:   switch-off (over the paper sweep, against full runs: steady alpha within 1.3e-4,
#:   residual alpha within 7e-4);
#: * an untouched layer: alpha = 0 everywhere keeps the layer homogeneous, and its
#:   linear waves are periodic with period 4H.  Under the step forcing, alpha still 0
#:   after the window (past the start-up overshoot at t = 2H, the largest stress the
#:   waves reach) stays 0 for good; after the switch-off, free waves that did not
#:   yield over the window never will.  The run stops.
#:
#: A layer with a frozen alpha != 0 is not homogeneous: its waves are not periodic and
#: yield again after quiet spells of 27 to over 40 tau0 (measured), so such runs go on
#: to t_end.
SETTLE_TOLERANCE = 1e-4
SETTLE_WINDOW = 20.0
SETTLE_PERIODS = 2.0
SETTLE_CHUNK = 5.0


def settle_window(case: SlopeCase) -> float:
    """The window (tau0) over which a run must be settled before it is cut short."""
    return max(SETTLE_WINDOW, SETTLE_PERIODS * 4.0 * case.h)


class Settling:
    """The controller of a run that stops early (``settle=True``, see SETTLE_TOLERANCE):
    it pauses every SETTLE_CHUNK tau0 (and at the switch-off) and looks at the last
    settle window; snapshots in a part it skips are the settled state."""

    def __init__(self, plan) -> None:
        self.plan = plan
        self.window = settle_window(plan.case)
        every = plan.sample_every
        self.chunk = every * max(1, round(SETTLE_CHUNK / (every * plan.dt)))
        self.u_row = 2 + kernel().FIELDS.index("U")
        self.settled_at: float | None = None
        self.frozen_at: float | None = None
        self.yielded = False

    def pause(self, n: int) -> int:
        p = self.plan
        return min(p.steps, n + self.chunk, p.n_off if n < p.n_off else p.steps)

    def look(self, n: int, q: np.ndarray, rec) -> int:
        p, window = self.plan, self.window
        t_now = n * p.dt
        first = max(0, math.floor((t_now - window) / (p.sample_every * p.dt)) - 1)
        sel = slice(first, n // p.sample_every + 1)  # the samples of the last window
        t, hist = p.times[sel], rec.history[:, sel]
        keep = np.isfinite(hist[0])
        t, hist = t[keep], hist[:, keep]
        untouched = not (q[0].any() or hist[0].any() or hist[1].any())
        self.yielded = self.yielded or not untouched
        covered = t.size > 0 and t[0] <= t_now - window + 1e-9
        shaken = p.case.omega != 0
        if (
            covered
            and untouched
            and ((n < p.n_off and not self.yielded and not shaken)
                 or n - p.n_off >= window / p.dt - 1e-9)
        ):  # fmt: skip
            self.frozen_at = t_now
            rec.snaps[p.snapshot_steps > n] = q
            return p.steps
        if (
            n < p.n_off
            and self.settled_at is None
            and settled(t, (hist[0], hist[1], hist[self.u_row]), t_now, window, SETTLE_TOLERANCE)
        ):
            self.settled_at = t_now
            skipped = (p.snapshot_steps > n) & (p.snapshot_steps <= p.n_off)
            rec.snaps[skipped] = q
            return p.n_off
        return n


def run_slope(
    case: SlopeCase,
    snapshot_times: tuple[float, ...] = (),
    settle: bool = False,
    energy: bool = True,
    history_every: float | None = None,
) -> SlopeResult:
    """Integrate one case and compute its observables (section IV E).

    Parameters
    ----------
    case : SlopeCase
        The case, in the units of section IV D.
    snapshot_times : sequence of float
        Times (tau0) at which to keep the fields; each is recorded at the nearest
        step, whose time is reported in ``SlopeResult.snapshot_times``.
    settle : bool
        Stop early once the observables have settled (see :class:`Settling`;
        the sweep's default).  The forced observables are then taken over the
        settle window before the jump (instead of T*/2 .. 3T*/4) and the residual
        ones over the window before the stop.  Default: run to ``t_end``.
    energy : bool
        Integrate the energy budget.
    history_every : float, optional
        Also keep the fields every ``history_every`` tau0 from t = 0 to t_end
        (space-time data).  With neither this nor ``snapshot_times``, the state
        at t_end is kept.

    Returns
    -------
    SlopeResult
        The observables; ``to_dataset()`` gives the fields and histories as an
        xarray Dataset.
    """
    shaken = case.omega > 0
    k = kernel()
    user = snapshot_grid(case, snapshot_times, history_every)
    run = run_layer(case, k, user, energy=energy, controller=Settling if settle else None)
    n, dt, t_window = case.cells, run.dt, 0.75 * case.t_star
    snaps, p_on = run.snapshots, run.p_on
    wanted = list(run.snapshot_times)
    ok = run.ok
    # rows: max of alpha over zeta, alpha at the wall, then (alpha, sigma~, U) at the surface
    times, amax, awall = run.times, run.history[0], run.history[1]
    u_top = run.history[2 + k.FIELDS.index("U")]
    f0, f1 = 0.5 * case.t_star, t_window
    cut = run.settled_at if run.settled_at is not None else run.frozen_at
    if cut is not None and cut < t_window:  # stopped early: the window before the cut
        f0, f1 = cut - settle_window(case), cut
    forced = window_stats(times, amax, f0, f1, PAPER_STEADY)
    forced_wall = window_stats(times, awall, f0, f1, PAPER_STEADY)
    forced_u = window_stats(times, u_top, f0, f1, PAPER_STEADY)
    r0, r1 = case.t_end - 0.25 * (case.t_end - case.t_star), case.t_end
    if run.frozen_at is not None:
        r0, r1 = run.frozen_at - settle_window(case), run.frozen_at
    resid = window_stats(times, amax, r0, r1, PAPER_STEADY)
    zeta = np.linspace(0.0, case.h, n + 1)
    y_height = None
    k_w = wanted.index(t_window)
    if ok and np.isfinite(snaps[k_w]).all():
        a, s, u = snaps[k_w]
        with np.errstate(divide="ignore", invalid="ignore"):
            nu = k.aux_numpy(a, s, u, p_on[0], p_on[1])["nu"]
        frozen = np.nonzero(nu == 0)[0]
        if (nu > 0).any() and frozen.size:
            y_height = float(zeta[frozen[0]])
    energy = run.energy(k.BUDGET)
    # the snapshots asked for, one per step (two times may fall on the same step)
    keep = np.array([wanted.index(t) for t in user], dtype=np.int64)
    steps, first = np.unique(run.snapshot_steps[keep], return_index=True)
    keep = keep[first]
    zY, amax_steady = steady_prediction(case) if not shaken else (None, None)
    if not ok:
        regime = "runaway"
    elif shaken:  # no steady state to classify by: say whether the layer ever yielded
        regime = "elastic" if not (amax > 0).any() else "yielded"
    else:
        regime = regime_of(case.forcing, case.yield_)
    return SlopeResult(
        case=case,
        status=STATUS[run.status],
        regime=regime,
        alpha_max_forced=forced[0] if ok else None,
        forced_spread=forced[1] if ok else None,
        forced_steady=forced[2] and ok,
        alpha_wall_forced=forced_wall[0] if ok else None,
        wall_steady=forced_wall[2] and ok,
        flow_steady=forced_u[2] and ok,
        alpha_max_residual=float(amax[-1]) if ok and amax.size else None,
        residual_steady=resid[2] and ok,
        yield_height=y_height,
        yield_height_steady=zY,
        alpha_max_steady=amax_steady,
        cells=n,
        dt=dt,
        steps=run.steps,
        wall_seconds=run.wall_seconds,
        settled_at=run.settled_at,
        frozen_at=run.frozen_at,
        times=times,
        alpha_max=amax,
        zeta=zeta,
        snapshot_times=steps * dt,
        snapshots=snaps[keep],
        energy=energy,
        requested_times=np.array(user)[first],
        alpha_wall=awall,
        u_surface=u_top,
    )
