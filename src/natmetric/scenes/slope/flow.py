"""The slope flow of section IV: cases, the integration, and the paper's observables.

A :class:`SlopeCase` is the paper's nondimensional triple (h = H/l0,
forcing = rho G_x H / S, yield_ = sigma_Y / S) with the forcing time T* and
the end time (in tau0 = eta_p/S), plus the resolution.  :func:`run_slope`
integrates the generated kernel (natmetric.generated.slope_kernel) with the
Richtmyer scheme of natmetric.numerics.richtmyer from (alpha, sigma~, U) = (0, 0, 0), the
forcing on for 0 < t < T* and off after, and returns the observables the paper
reports (section IV E).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field
from functools import cache

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import (
    CFL_LIMIT,
    OK,
    STATUS,
    ColumnProblem,
    ColumnRecord,
    time_grid,
)
from natmetric.numerics.windows import finite_or_none, settled, window_stats
from natmetric.scenes.slope.accuracy import DEFAULT_ACCURACY, DEFAULT_CFL, cells_for, check_accuracy

MIN_CELLS = 8
#: Upper bounds checked before a case runs: beyond them a run would take hours
#: (about 5e7 node updates per second on one core) or exhaust memory.
MAX_CELLS = 100_000
MAX_STEPS = 10**8
MAX_NODE_STEPS = 10**11
#: The paper's steadiness criterion: spread / |mean| < 0.02 over the window.
STEADY_TOLERANCE = 0.02
#: A field beyond this magnitude is reported as runaway, not integrated further.
RUNAWAY_LIMIT = 1e6
SAMPLE_INTERVAL = 0.05  # tau0 between samples of max alpha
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


@dataclass(frozen=True)
class SlopeCase:
    """One slope-flow case in the units of section IV D (stress S, time tau0, length l0).

    Parameters
    ----------
    h : float
        The layer thickness H/l0, > 0.
    forcing : float
        rho G_x H/S, >= 0: the gravity's stress at the wall (>= 1: runaway).  For a
        shaken layer (``omega`` > 0), the amplitude rho A omega^2 H/S.
    yield_ : float
        sigma_Y/S, in [0, 1).
    t_star : float
        The forcing stops at T* (tau0), > 0.
    t_end : float
        The end of the run (tau0), >= t_star.
    cells : int, optional
        Cells across the layer, in [8, 1e5]; by default chosen from ``accuracy``.
    cfl : float
        The Courant number, in (0, 1].
    omega : float
        0: the tilted slope; > 0: the layer shaken at this angular frequency
        (1/tau0), body force rho A omega^2 sin(omega t) for t < T*.
    accuracy : float, optional
        The target relative error of the observables that picks ``cells``
        (default 0.03); give ``cells`` or ``accuracy``, not both.

    Raises
    ------
    NatmetricInputError
        A value out of its range, not a number, or beyond what the solver takes
        (more than 1e8 steps or 1e11 node updates), named as above.
    """

    h: float
    forcing: float
    yield_: float
    t_star: float = 100.0
    t_end: float = 200.0
    #: None: chosen from ``accuracy`` (natmetric.scenes.slope.accuracy.cells_for)
    cells: int | None = None
    cfl: float = DEFAULT_CFL
    #: 0: the tilted slope (steady gravity, section IV).  > 0: the layer shaken
    #: horizontally as in Nakahara and Matsuo, body force rho A omega^2 sin(omega t)
    #: for t < T*; then ``forcing`` is the amplitude rho A omega^2 H / S and omega
    #: is in 1/tau0.
    omega: float = 0.0
    #: target relative error of the observables when ``cells`` is not given (None:
    #: natmetric.scenes.slope.accuracy.DEFAULT_ACCURACY)
    accuracy: float | None = None

    def __post_init__(self) -> None:
        for name in ("h", "forcing", "yield_", "t_star", "t_end", "cfl", "omega"):
            object.__setattr__(self, name, _number(name, getattr(self, name)))
        if self.accuracy is not None:
            if self.cells is not None:
                raise NatmetricInputError("give cells or accuracy, not both", ("cells", "accuracy"))
            object.__setattr__(self, "accuracy", _number("accuracy", self.accuracy))
            check_accuracy(self.accuracy)
        if self.h <= 0:
            raise NatmetricInputError(f"h (H/l0) must be > 0, got {self.h}", ("h",))
        if not 0 <= self.yield_ < 1:
            raise NatmetricInputError(
                f"yield_ (sigma_Y/S) must be in [0, 1) (the model assumes sigma_Y < S), "
                f"got {self.yield_}",
                ("yield_",),
            )
        if self.cells is None:
            tol = DEFAULT_ACCURACY if self.accuracy is None else self.accuracy
            x = self.forcing / self.yield_ if self.yield_ else None
            object.__setattr__(self, "cells", cells_for(self.h, tol, x))
        if isinstance(self.cells, bool) or not isinstance(self.cells, int | np.integer):
            raise NatmetricInputError(f"cells must be an integer, got {self.cells!r}", ("cells",))
        object.__setattr__(self, "cells", int(self.cells))
        if not MIN_CELLS <= self.cells <= MAX_CELLS:
            raise NatmetricInputError(
                f"cells must be in [{MIN_CELLS}, {MAX_CELLS}] (the boundary closure needs "
                f"three nodes per side), got {self.cells}",
                ("cells",),
            )
        if self.forcing < 0:
            raise NatmetricInputError(
                f"forcing (rho G_x H/S) must be >= 0, got {self.forcing}", ("forcing",)
            )
        if self.t_star <= 0:
            raise NatmetricInputError(
                f"t_star must be > 0 (the forcing is on for 0 <= t < T*), got {self.t_star}",
                ("t_star",),
            )
        if self.t_star > self.t_end:
            raise NatmetricInputError(
                f"t_end must be >= t_star, got {self.t_end} < {self.t_star}", ("t_end", "t_star")
            )
        if self.omega < 0:
            raise NatmetricInputError(
                f"omega must be >= 0 (0: steady slope), got {self.omega}", ("omega",)
            )
        if not 0 < self.cfl <= CFL_LIMIT:
            raise NatmetricInputError(
                f"cfl must be in (0, {CFL_LIMIT}] (Richtmyer's stability limit), got {self.cfl}",
                ("cfl",),
            )
        dt = self.cfl * self.h / self.cells
        steps = self.t_end / dt
        if dt > self.t_star / 8:
            raise NatmetricInputError(
                f"the time step dt = {dt:.3g} does not resolve the forcing (at most "
                f"T*/8 = {self.t_star / 8:.3g}): lower h or raise cells",
                ("h", "cells"),
            )
        if steps > MAX_STEPS or steps * (self.cells + 1) > MAX_NODE_STEPS:
            raise NatmetricInputError(
                f"{steps:.3g} steps of {self.cells + 1} nodes is more than this solver takes "
                f"({MAX_STEPS:.0e} steps, {MAX_NODE_STEPS:.0e} node updates: hours): "
                "lower t_end or cells, or raise cfl or h",
                ("t_end", "cells", "cfl", "h"),
            )

    @classmethod
    def from_dimensional(
        cls,
        *,
        H: float,
        S: float,
        rho: float,
        eta_p: float,
        sigma_Y: float,
        G_x: float,
        T_star: float,
        T_end: float,
        **kw,
    ) -> SlopeCase:
        """Convert consistent dimensional units: tau0 = eta_p/S, l0 = eta_p/sqrt(rho S)."""
        for name, v in (("H", H), ("S", S), ("rho", rho), ("eta_p", eta_p)):
            if not (math.isfinite(v) and v > 0):
                raise NatmetricInputError(f"{name} must be a finite positive number, got {v}")
        tau0 = eta_p / S
        l0 = eta_p / math.sqrt(rho * S)
        return cls(
            h=H / l0,
            forcing=rho * G_x * H / S,
            yield_=sigma_Y / S,
            t_star=T_star / tau0,
            t_end=T_end / tau0,
            **kw,
        )


#: The most snapshots a run keeps (``history_every``), and the most values in them.
MAX_SNAPSHOTS = 20_000
MAX_SNAPSHOT_VALUES = 50_000_000


def snapshot_grid(case: SlopeCase, times, every: float | None) -> list[float]:
    """The snapshot times of a run: ``times`` and every ``every`` tau0 from 0 to t_end
    (t_end alone when neither is given), sorted, each checked."""
    wanted = set(check_times(times, case.t_end))
    if every is not None:
        every = _number("history_every", every)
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


#: node updates per call of a compiled integrator (about 0.05 s): between calls Python
#: sees signals, so Ctrl-C stops a run at once.  Chunks do not change the result.
CHUNK_NODE_STEPS = 2_000_000


def check_times(times, t_end: float) -> tuple[float, ...]:
    """Snapshot times as floats in [0, t_end], or an error saying which is not."""
    out = []
    for t in times:
        if isinstance(t, bool) or not isinstance(t, int | float | np.integer | np.floating):
            raise NatmetricInputError(
                f"snapshot_times must be numbers, got {t!r}", ("snapshot_times",)
            )
        if not 0 <= t <= t_end:
            raise NatmetricInputError(f"snapshot time {t} is outside the run [0, t_end = {t_end}]")
        out.append(float(t))
    return tuple(out)


def _number(name: str, v) -> float:
    """``v`` as a finite float, or an error naming the parameter: numpy numbers are
    accepted, strings and bools are not (they are not numbers, whatever they hold)."""
    if isinstance(v, bool) or not isinstance(v, int | float | np.integer | np.floating):
        raise NatmetricInputError(f"{name} must be a number, got {v!r}", (name,))
    v = float(v)
    if not math.isfinite(v):
        raise NatmetricInputError(f"{name} must be a finite number, got {v!r}", (name,))
    return v


@dataclass(frozen=True)
class Column:
    """A generated column kernel (the 2-D or the 3-D slope) with its forcing schedule; its
    boundary conditions are the kernel's own (U = 0 at the wall (BC1), the shear stress
    zero at the free surface (BC2)).  The module's ``integrate_column`` is compiled once
    and cached on disk by numba, so a new process only loads it."""

    kernel: object  # the generated module
    schedule: int  # index into the module's SCHEDULES
    kinds: np.ndarray
    wall_field: int  # U, whose value at the surface is sampled


@cache
def column(schedule: str = "step", module: str = "slope_kernel") -> Column:
    """The generated ``module`` for a forcing schedule ("step": on until T*; "sine":
    sin(omega t) until T*), its integrator compiled (or loaded from numba's cache)
    here once."""
    import importlib

    k = importlib.import_module(f"natmetric.generated.{module}")
    kinds = np.array([1 if kind == "rate" else 0 for kind in k.BUDGET_KINDS], dtype=np.int64)
    col = Column(k, k.SCHEDULES.index(schedule), kinds, k.FIELDS.index("U"))
    # a tiny run compiles everything, so that wall_seconds measures integration only
    nf = len(k.FIELDS)
    _call(
        col,
        np.tile(np.array(k.INITIAL)[:, None], (1, 9)),
        (0.1, 0.05, np.zeros(2), np.zeros(2), np.array([0.05, 1.0])),
        (0, 2),
        ColumnRecord(
            1,
            0,
            np.zeros((2, 3)),
            np.zeros(0, dtype=np.int64),
            np.zeros((0, nf, 9)),
            kinds,
            np.zeros(len(kinds)),
        ),
    )
    return col


def _call(col: Column, q, fixed: tuple, window: tuple[int, int], rec: ColumnRecord):
    """Steps n0 .. n0 + n_steps (``window``) with the slope's boundary conditions (see
    :class:`Column`); ``fixed`` = (dz, dt, p_on, p_off, sched).  Returns (status, done)."""
    dz, dt, p_on, p_off, sched = fixed
    problem = ColumnProblem(dz, dt, p_on, p_off, col.schedule, sched, RUNAWAY_LIMIT)
    return col.kernel.integrate_column(q, problem, window[0], window[1], rec)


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

    def to_dataset(self):
        """The run as an :class:`xarray.Dataset`.

        Returns
        -------
        xarray.Dataset
            ``alpha``, ``sigma`` (sigma~) and ``U`` on the dims ``time`` (the
            snapshot step times) and ``zeta``; ``alpha_max``, ``alpha_wall`` and
            ``U_surface`` on ``history_time`` (every 0.05 tau0); the case, the
            summary's observables, the scene, the natmetric version and the
            declaration's sha256 as attributes.
        """
        from natmetric.studies.dataset import column_dataset, provenance

        shaken = self.case.omega > 0
        col = column("sine" if shaken else "step")
        params = {k.rstrip("_"): v for k, v in asdict(self.case).items()}
        attrs = provenance("shaken_layer" if shaken else "slope", params, col.kernel)
        summary = self.summary()
        attrs.update({k: summary[k] for k in SUMMARY_FIELDS if k != "wall_seconds"})
        attrs.update({f"energy_{k}": v for k, v in summary["energy"].items()})
        return column_dataset(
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
        )


def summarize(result, fields: tuple[str, ...]) -> dict:
    """A run's JSON object: its case, ``fields`` and energy budget, non-finite as None."""
    out = {"case": {k.rstrip("_"): v for k, v in asdict(result.case).items()}}
    out.update({k: finite_or_none(getattr(result, k)) for k in fields})
    out["energy"] = {k: finite_or_none(v) for k, v in result.energy.items()}
    return out


def regime_of(forcing: float, yield_: float) -> str:
    """The paper's regimes by rho G_x H against sigma_Y and S (section IV E)."""
    if forcing >= 1:
        return "runaway"
    if forcing < yield_ / 2 or forcing == 0:
        return "elastic"
    if forcing <= yield_:
        return "unsteady"
    return "steady-yield"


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


@dataclass
class ColumnRun:
    """The raw output of one column integration (shared by the 2-D and 3-D slopes)."""

    status: int
    steps: int
    dt: float
    dz: float
    p_on: np.ndarray
    times: np.ndarray  # sample times (finite samples only)
    history: np.ndarray  # [row, sample]: max of field 0, field 0 at the wall, fields at the top
    snapshot_times: np.ndarray
    snapshots: np.ndarray  # [k, field, node]
    budget: np.ndarray
    wall_seconds: float
    #: early stopping: the time the forced flow was found steady (the run then jumped
    #: to the switch-off) and the time alpha was found frozen after it (the run stopped)
    settled_at: float | None = None
    frozen_at: float | None = None
    #: the step of each snapshot (snapshot_times holds the times asked for)
    snapshot_steps: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))

    @property
    def ok(self) -> bool:
        return self.status == OK

    def energy(self, names: tuple[str, ...]) -> dict:
        """The budget by name (the kernel's BUDGET) with work - dissipation - kinetic -
        elastic as "balance_residual"; empty for a failed run or one without budget."""
        if not self.ok or not self.budget.size:
            return {}
        energy = dict(zip(names, (float(b) for b in self.budget), strict=True))
        stored = energy["kinetic"] + energy["elastic"]
        energy["balance_residual"] = energy["work"] - energy["dissipation"] - stored
        return energy


def integrate_column(
    case: SlopeCase,
    col: Column,
    snapshot_times=(),
    settle: bool = False,
    energy: bool = True,
) -> ColumnRun:
    """Integrate one case from rest on the case's grid; snapshots at ``snapshot_times``,
    3T*/4 and t_end.  The step: CFL number times dz (the wave speed is 1 at rest).

    ``settle``: stop early once the observables have settled (see SETTLE_TOLERANCE);
    snapshots in the part skipped are the settled state.  ``energy``: integrate the
    energy budget (over the steps actually taken)."""
    snapshot_times = check_times(snapshot_times, case.t_end)
    n = case.cells
    dz = case.h / n
    dt, n_steps = time_grid(case.t_end, case.cfl * dz)
    n_off = round(case.t_star / dt)  # the switch-off on the time grid
    sched = np.array([n_off * dt, case.omega])
    sample_every = max(1, round(SAMPLE_INTERVAL / dt))
    wanted = sorted({*snapshot_times, 0.75 * case.t_star, case.t_end})
    snap_steps = np.array([min(n_steps, round(t / dt)) for t in wanted], dtype=np.int64)
    nf = len(col.kernel.FIELDS)
    snaps = np.full((len(wanted), nf, n + 1), np.nan)
    history = np.full((2 + nf, n_steps // sample_every + 1), np.nan)
    times = np.arange(history.shape[1]) * sample_every * dt
    q = np.tile(np.array(col.kernel.INITIAL, dtype=float)[:, None], (1, n + 1))
    p_on = np.array([case.forcing / case.h, case.yield_])  # body force = (rho G_x H/S)/h
    p_off = np.array([0.0, case.yield_])
    budget = np.zeros(len(col.kinds) if energy else 0)
    fixed = (dz, dt, p_on, p_off, sched)
    rec = ColumnRecord(sample_every, 0, history, snap_steps, snaps, col.kinds[: len(budget)],
                       budget)  # fmt: skip
    t0 = time.perf_counter()
    if not settle:  # in chunks of a fraction of a second, so that Ctrl-C acts at once
        chunk = max(1, CHUNK_NODE_STEPS // (n + 1))
        status, done = OK, 0
        while done < n_steps and status == OK:
            status, k = _call(col, q, fixed, (done, min(chunk, n_steps - done)), rec)
            done += k
        settled_at = frozen_at = None
    else:
        status, done, settled_at, frozen_at = _settling(
            case, col, q, fixed, (n_steps, n_off), record=(rec, times)
        )
    wall = time.perf_counter() - t0
    valid = np.isfinite(history[0])
    return ColumnRun(
        status,
        int(done),
        dt,
        dz,
        p_on,
        times[valid],
        history[:, valid],
        np.array(wanted),
        snaps,
        budget,
        wall,
        settled_at,
        frozen_at,
        snap_steps,
    )


def _settling(case, col, q, fixed, steps, *, record):
    """The chunked integration behind ``integrate_column(settle=True)``; ``steps`` =
    (n_steps, n_off), ``record`` = (the ColumnRecord, the sample times)."""
    rec, times = record
    dt = fixed[1]
    n_steps, n_off = steps
    sample_every, history, snap_steps, snaps = (
        rec.sample_every, rec.history, rec.snap_steps, rec.snaps
    )  # fmt: skip
    window = settle_window(case)
    chunk = sample_every * max(1, round(SETTLE_CHUNK / (sample_every * dt)))
    u_row = 2 + col.wall_field
    n, done, settled_at, frozen_at = 0, 0, None, None
    status, yielded = OK, False
    while n < n_steps:
        end = min(n_steps, n + chunk, n_off if n < n_off else n_steps)
        status, k = _call(col, q, fixed, (n, end - n), rec)
        done += k
        n = end
        if status != OK:
            break
        t_now = n * dt
        first = max(0, math.floor((t_now - window) / (sample_every * dt)) - 1)
        sel = slice(first, n // sample_every + 1)  # the samples of the last window
        t, hist = times[sel], history[:, sel]
        keep = np.isfinite(hist[0])
        t, hist = t[keep], hist[:, keep]
        untouched = not (q[0].any() or hist[0].any() or hist[1].any())
        yielded = yielded or not untouched
        covered = t.size > 0 and t[0] <= t_now - window + 1e-9
        if (
            covered
            and untouched
            and ((n < n_off and not yielded and case.omega == 0) or n - n_off >= window / dt - 1e-9)
        ):
            frozen_at = t_now
            snaps[snap_steps > n] = q
            break
        if (
            n < n_off
            and settled_at is None
            and settled(t, (hist[0], hist[1], hist[u_row]), t_now, window, SETTLE_TOLERANCE)
        ):
            settled_at = t_now
            skipped = (snap_steps > n) & (snap_steps <= n_off)
            snaps[skipped] = q
            n = n_off
    return status, done, settled_at, frozen_at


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
        Stop early once the observables have settled (see :func:`integrate_column`;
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
    col = column("sine" if shaken else "step")
    k = col.kernel
    user = snapshot_grid(case, snapshot_times, history_every)
    run = integrate_column(case, col, user, settle=settle, energy=energy)
    n, dt, t_window = case.cells, run.dt, 0.75 * case.t_star
    snaps, p_on = run.snapshots, run.p_on
    wanted = list(run.snapshot_times)
    ok = run.ok
    # rows: max of alpha over zeta, alpha at the wall, then (alpha, sigma~, U) at the surface
    times, amax, awall = run.times, run.history[0], run.history[1]
    u_top = run.history[2 + col.wall_field]
    f0, f1 = 0.5 * case.t_star, t_window
    cut = run.settled_at if run.settled_at is not None else run.frozen_at
    if cut is not None and cut < t_window:  # stopped early: the window before the cut
        f0, f1 = cut - settle_window(case), cut
    forced = window_stats(times, amax, f0, f1, STEADY_TOLERANCE)
    forced_wall = window_stats(times, awall, f0, f1, STEADY_TOLERANCE)
    forced_u = window_stats(times, u_top, f0, f1, STEADY_TOLERANCE)
    r0, r1 = case.t_end - 0.25 * (case.t_end - case.t_star), case.t_end
    if run.frozen_at is not None:
        r0, r1 = run.frozen_at - settle_window(case), run.frozen_at
    resid = window_stats(times, amax, r0, r1, STEADY_TOLERANCE)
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
