"""The one driver: every scene's integration goes through :func:`integrate`.

A run is a :class:`Setup` (the generated module, its parameters with the forcing
on and off, the schedule, the initial state, the time grid and what to record)
and one call of :func:`integrate`, which has one loop per integrator kind:

* a column (the module has ``integrate_column``, Richtmyer's scheme,
  natmetric.numerics.richtmyer): the steps in chunks of CHUNK_NODE_STEPS node
  updates, so that Ctrl-C acts at once, or at the pauses a :class:`Controller`
  asks for (a scene that stops early once its observables have settled, a run
  that samples its fields); the history (the largest value of the watched field,
  its value at the wall, every field at the top), snapshots at chosen steps and
  the energy budget are recorded by the compiled integrator;
* a homogeneous scene (``integrate_ode``, RK4, natmetric.numerics.rk4): one
  call per initial state; an initial state with a second axis is a batch of
  independent states (the drying's depths), each with its own history;
* a 2-D label scene (``advance_plane``, the material point method,
  natmetric.numerics.mpm): :func:`integrate_plane` advances its particles to
  each of the run's output times, where the caller looks at them.

Every run stops cleanly (natmetric.numerics.problem: ok, non-finite, runaway,
cfl-exceeded), never with NaN in what it returns.  A scheduled forcing (a sine or
a scene's formula, angular frequency omega) is integrated only when the step
resolves it, omega dt <= MAX_PHASE_STEP = pi/8 (:func:`check_resolved`): a coarser
step would alias it, and is refused for every scene here, once.  Scenes choose their own grid
(:func:`natmetric.numerics.problem.time_grid`) and observables; the loop, the
records and the limits are here, once.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from types import ModuleType
from typing import Protocol

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import (
    CFL_EXCEEDED,
    CHUNK_NODE_STEPS,
    MAX_PHASE_STEP,
    MAX_STEPS,
    OK,
    RUNAWAY_LIMIT,
    ColumnProblem,
    ColumnRecord,
    OdeProblem,
    PlaneGrid,
    PlaneParticles,
    PlaneRecord,
)


@dataclass(frozen=True)
class Forcing:
    """The schedule f(t) of the forcing: ``kind`` names one of the module's SCHEDULES
    ("step", "sine", "formula"), ``params`` its parameters s (s[0] the switch-off
    time, s[1] the angular frequency, s[2:] a formula's parameters)."""

    kind: str = "step"
    params: tuple[float, ...] = (math.inf, 0.0)


def forcing_of(scene, vals: dict, dt: float | None = None) -> tuple[Forcing, float]:
    """A declared scene's schedule with its parameter values ``vals``, and its switch-off as
    declared: the switch-off put on the time grid of step ``dt`` (None: exact, for an
    integrator whose steps end on it); a formula reads the parameters from s[2] on, in
    the declaration's order."""
    sch = scene.schedule
    kind = {"always": "step", "step": "step", "sine": "sine", "formula": "formula"}[sch.kind]
    off = vals[sch.off] if sch.off and sch.kind != "always" else math.inf
    t_off = round(off / dt) * dt if dt is not None and math.isfinite(off) else off
    omega = vals[sch.omega] if sch.omega else 0.0
    return Forcing(kind, (t_off, omega, *(vals[n] for n in scene.params))), off


#: the schedules whose s[1] is an angular frequency the step must resolve
SCHEDULED = ("sine", "formula")


def check_resolved(omega: float, dt: float, fix: str = "", parameters: tuple[str, ...] = ()):
    """An error naming omega unless the step ``dt`` resolves the angular frequency
    ``omega``: omega dt <= MAX_PHASE_STEP (16 steps per period); ``fix`` says what to
    change (the parameters it names join ``omega`` in the error's)."""
    if omega * dt > MAX_PHASE_STEP:
        raise NatmetricInputError(
            f"omega = {omega:g} (1/tau0) is not resolved by the step dt = {dt:.3g} tau0 "
            f"({omega * dt:.3g} rad a step, more than pi/8: 16 steps per period){fix}",
            ("omega", *parameters),
        )


def resolving_step(omega: float, dt: float) -> float:
    """``dt``, or the longest step that resolves ``omega`` when ``dt`` does not (a scene
    that chooses its own step refines it instead of refusing)."""
    return min(dt, MAX_PHASE_STEP / omega) if omega > 0 else dt


class Controller(Protocol):
    """Decides where a column run pauses and what happens there (early stopping, sampling)."""

    def pause(self, n: int) -> int:
        """The next step after ``n`` at which to pause."""

    def look(self, n: int, q: np.ndarray, record: ColumnRecord) -> int:
        """At a pause after ``n`` steps: the step to go on from (``n``, a later step to
        jump to, or the last step to stop)."""


@dataclass(frozen=True)
class Setup:
    """One run (see the module docstring); build it by keyword.

    ``q0``: the initial state, [field] or [field, node] for a column, [field, batch]
    for a batch of homogeneous states; ``p_on``, ``p_off``: the kernel's parameters
    with the forcing on and off (each step uses p_off + f(t) (p_on - p_off));
    ``dt`` and ``steps``: the time grid; ``dz``: a column's node spacing;
    ``sample_every``: steps between samples of the history; ``snapshot_steps``: a
    column's steps at which its state is kept; ``budget``: integrate a column's
    energy budget (the module's BUDGET); ``limit``: the runaway limit.
    """

    kernel: ModuleType
    q0: np.ndarray
    p_on: np.ndarray
    p_off: np.ndarray
    dt: float
    steps: int
    forcing: Forcing = field(default_factory=Forcing)
    dz: float = 0.0
    sample_every: int = 1
    snapshot_steps: tuple[int, ...] = ()
    budget: bool = False
    limit: float = RUNAWAY_LIMIT

    @property
    def column(self) -> bool:
        return hasattr(self.kernel, "integrate_column")

    def schedule(self) -> tuple[int, np.ndarray]:
        """The schedule's index in the module's SCHEDULES and its parameters."""
        return self.kernel.SCHEDULES.index(self.forcing.kind), np.array(self.forcing.params,
                                                                         dtype=float)


@dataclass
class Trajectory:
    """What :func:`integrate` returns: how the run ended and what it recorded.

    ``history``: a column's [row, sample] (the watched field's largest value over
    the nodes, its value at the wall, then each field at the top) or a homogeneous
    run's [field, sample] ([state, field, sample] for a batch), NaN where the run
    did not reach; ``snapshots``: a column's [k, field, node] at ``snapshot_steps``
    (NaN where not reached); ``final``: the state where the run stopped.
    """

    status: int
    steps: int
    dt: float
    history: np.ndarray
    snapshots: np.ndarray
    final: np.ndarray
    budget: np.ndarray
    wall_seconds: float

    @property
    def ok(self) -> bool:
        return self.status == OK


def _column_record(setup: Setup) -> ColumnRecord:
    k, nf, nodes = setup.kernel, setup.q0.shape[0], setup.q0.shape[1]
    kinds = np.array([1 if kind == "rate" else 0 for kind in k.BUDGET_KINDS], dtype=np.int64)
    budget = np.zeros(len(kinds) if setup.budget else 0)
    return ColumnRecord(
        sample_every=setup.sample_every,
        watch=0,
        history=np.full((2 + nf, setup.steps // setup.sample_every + 1), np.nan),
        snap_steps=np.array(setup.snapshot_steps, dtype=np.int64),
        snaps=np.full((len(setup.snapshot_steps), nf, nodes), np.nan),
        kinds=kinds[: len(budget)],
        budget=budget,
    )


def _integrate_column(setup: Setup, controller: Controller | None) -> Trajectory:
    k = setup.kernel
    kind, sched = setup.schedule()
    problem = ColumnProblem(dz=setup.dz, dt=setup.dt, p_on=setup.p_on, p_off=setup.p_off,
                            schedule=kind, sched=sched, limit=setup.limit)  # fmt: skip
    rec = _column_record(setup)
    q = np.array(setup.q0, dtype=float)
    chunk = max(1, CHUNK_NODE_STEPS // q.shape[1])
    n, done, status = 0, 0, OK
    t0 = time.perf_counter()
    while n < setup.steps and status == OK:
        end = min(setup.steps, controller.pause(n) if controller else n + chunk)
        status, did = k.integrate_column(q, problem, n, end - n, rec)
        done += did
        n = end
        if status == OK and controller is not None:
            n = controller.look(n, q, rec)
    wall = time.perf_counter() - t0
    return Trajectory(status=status, steps=int(done), dt=setup.dt, history=rec.history,
                      snapshots=rec.snaps, final=q, budget=rec.budget,
                      wall_seconds=wall)  # fmt: skip


def _integrate_ode(setup: Setup) -> Trajectory:
    k = setup.kernel
    kind, sched = setup.schedule()
    problem = OdeProblem(dt=setup.dt, p_on=setup.p_on, p_off=setup.p_off, schedule=kind,
                         sched=sched, sample_every=setup.sample_every,
                         limit=setup.limit)  # fmt: skip
    q0 = np.array(setup.q0, dtype=float)
    batch = q0.ndim == 2
    states = q0.T if batch else q0[None, :]
    n_samples = setup.steps // setup.sample_every + 1
    history = np.full((states.shape[0], states.shape[1], n_samples), np.nan)
    final = np.empty_like(states)
    done, status = 0, OK
    t0 = time.perf_counter()
    for j, start in enumerate(states):
        q = start.copy()
        st, did = k.integrate_ode(q, problem, setup.steps, history[j])
        final[j] = q
        done = max(done, int(did))
        if st != OK:
            status = st
    wall = time.perf_counter() - t0
    return Trajectory(status=status, steps=done, dt=setup.dt,
                      history=history if batch else history[0], snapshots=np.zeros(0),
                      final=final.T if batch else final[0], budget=np.zeros(0),
                      wall_seconds=wall)  # fmt: skip


def integrate(setup: Setup, controller: Controller | None = None) -> Trajectory:
    """Run ``setup`` with its module's integrator (see the module docstring); a scheduled
    forcing the step does not resolve is refused (:func:`check_resolved`); a batch's status
    is its last failure's."""
    if setup.forcing.kind in SCHEDULED and len(setup.forcing.params) > 1:
        check_resolved(float(setup.forcing.params[1]), setup.dt)
    if setup.column:
        return _integrate_column(setup, controller)
    if controller is not None:
        raise TypeError("a homogeneous run takes no controller")
    return _integrate_ode(setup)


def warm(setup: Setup) -> None:
    """Compile (or load from numba's cache) the integrator ``setup`` uses, with a tiny run
    of the same argument types, so that a run's wall_seconds measure integration only."""
    if setup.column:
        q = np.tile(np.array(setup.kernel.INITIAL, dtype=float)[:, None], (1, 9))
        tiny = Setup(kernel=setup.kernel, q0=q, p_on=setup.p_on, p_off=setup.p_off,
                     dt=min(0.05, setup.dt), steps=2, forcing=setup.forcing, dz=0.1,
                     budget=setup.budget)  # fmt: skip
    else:
        q = np.array(setup.kernel.INITIAL, dtype=float)
        tiny = Setup(kernel=setup.kernel, q0=q, p_on=setup.p_on, p_off=setup.p_off,
                     dt=min(0.005, setup.dt), steps=1, forcing=setup.forcing)  # fmt: skip
    integrate(tiny)


@dataclass(frozen=True)
class PlaneSetup:
    """One 2-D run: the module, its material points and grid (natmetric.numerics.problem's
    PlaneParticles and PlaneGrid), the scene's parameters, the schedule of its body
    force and the times at which ``look`` sees the state."""

    kernel: ModuleType
    particles: PlaneParticles
    grid: PlaneGrid
    p: np.ndarray
    times: np.ndarray
    forcing: Forcing = field(default_factory=Forcing)
    #: changes of the run at output times: {index of the time: f(particles, grid) -> the
    #: particles from then on}, applied after ``look`` sees that time (a supply's cut)
    events: dict = field(default_factory=dict)


@dataclass
class PlaneTrajectory:
    """How a 2-D run ended: the status, the time reached, the steps, the last step, the
    budget (work, plastic, bulk viscosity, wall; then the largest speed reached) and, when
    unresolved, the particle and its reason (natmetric.numerics.mpm's J_OUT or OFF_GRID)."""

    status: int
    t: float
    steps: int
    dt: float
    budget: np.ndarray
    report: tuple[int, int]
    wall_seconds: float


def integrate_plane(setup: PlaneSetup, look) -> PlaneTrajectory:
    """Advance ``setup`` to each of its ``times`` and call ``look(k, particles)`` there
    (k the time's index; k = 0 before the first step), then its ``events`` of that time;
    stops at the first failure."""
    k, P, G = setup.kernel, setup.particles, setup.grid
    n = P.x.shape[0]
    R = PlaneRecord(p=np.asarray(setup.p, dtype=float),
                    kind=k.SCHEDULES.index(setup.forcing.kind),
                    sched=np.array(setup.forcing.params, dtype=float), clock=np.zeros(2),
                    budget=np.zeros(5), report=np.full(2, -1, dtype=np.int64),
                    released=np.zeros(n), flags=np.zeros(n, dtype=np.int64))  # fmt: skip
    steps, status = 0, OK
    t0 = time.perf_counter()
    look(0, P)
    for j, t_stop in enumerate(setup.times[1:], start=1):
        status, did = k.advance_plane(P, G, R, float(t_stop), MAX_STEPS)
        steps += int(did)
        if status != OK:
            break
        if R.clock[0] < t_stop:  # the step budget ran out
            status = CFL_EXCEEDED
            break
        look(j, P)
        if j in setup.events:
            P = setup.events[j](P, G)
            R = R._replace(released=np.zeros(P.x.shape[0]),
                           flags=np.zeros(P.x.shape[0], dtype=np.int64))  # fmt: skip
    return PlaneTrajectory(status=int(status), t=float(R.clock[0]), steps=steps,
                           dt=float(R.clock[1]), budget=R.budget,
                           report=(int(R.report[0]), int(R.report[1])),
                           wall_seconds=time.perf_counter() - t0)  # fmt: skip
