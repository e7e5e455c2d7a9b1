"""The uniform layer on a substrate: the case of every layer scene, checked by its Params.

The slope of section IV, the shaken layer, the 3-D slope and the histories a
drying layer remembers all run a layer of thickness H on a wall: the
nondimensional triple (h = H/l0, forcing = rho G_x H/S, yield = sigma_Y/S) with
the forcing time T* and the end time in tau0 (section IV D), and a column grid.
:data:`PARAMS` declares them (their defaults, units and ranges: each scene's
declaration takes them from here), :class:`SlopeCase` is one case, checked
against them by the one checker (natmetric.params), and :func:`regime_of` gives
the paper's regimes.  No sympy: ``natmetric slope`` loads none.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import (
    CFL_LIMIT,
    DEFAULT_CFL,
    MAX_CELLS,
    MAX_NODE_STEPS,
    MAX_PHASE_STEP,
    MAX_STEPS,
    MIN_CELLS,
    OK,
    SAMPLE_INTERVAL,
    time_grid,
)
from natmetric.numerics.windows import finite_or_none
from natmetric.params import Param, check_number
from natmetric.studies.accuracy import ACCURACY, DEFAULT_ACCURACY, cells_for, check_accuracy
from natmetric.studies.driver import Forcing, Setup, check_resolved, integrate

#: The layer's parameters as every layer scene declares them (section IV D units).
PARAMS = {
    "h": Param(5.0, "l0", "> 0", "layer thickness H/l0"),
    "forcing": Param(0.6, "rho G_x H/S", ">= 0", "streamwise gravity"),
    "yield": Param(0.3, "sigma_Y/S", "[0, 1)", "yield stress"),
    "t_star": Param(100.0, "tau0", "> 0", "the forcing stops at T*"),
    "t_end": Param(200.0, "tau0", "> 0", "end of the run"),
}
#: A shaken layer's angular frequency (the shaken scenes add it to PARAMS).
OMEGA = Param(0.3, "1/tau0", "> 0", "angular frequency")
#: The grid of a case: cells across the layer and the Courant number.
CELLS = Param(45, "-", f"[{MIN_CELLS}, {MAX_CELLS}]", "cells across the layer")
CFL = Param(DEFAULT_CFL, "-", f"(0, {CFL_LIMIT:g}]", "Courant number")
#: why a range holds, said with the error
WHY = {
    "yield": "the model assumes sigma_Y < S",
    "t_star": "the forcing is on for 0 <= t < T*",
    "cells": "the boundary closure needs three nodes per side",
    "cfl": "Richtmyer's stability limit",
}


def _check(name: str, param: Param, value, key: str = "", integer: bool = False):
    """``value`` checked against ``param`` under the Python ``name`` (``yield_``)."""
    return check_number(name, value, param.valid, param.units, integer=integer,
                        why=WHY.get(key or name, ""))  # fmt: skip


@dataclass(frozen=True)
class SlopeCase:
    """One case of the uniform layer in the units of section IV D (stress S, time tau0, length l0).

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
    #: None: chosen from ``accuracy`` (natmetric.studies.accuracy.cells_for)
    cells: int | None = None
    cfl: float = DEFAULT_CFL
    omega: float = 0.0
    #: target relative error of the observables when ``cells`` is not given (None:
    #: natmetric.studies.accuracy.DEFAULT_ACCURACY)
    accuracy: float | None = None

    def __post_init__(self) -> None:
        for name in ("h", "forcing", "yield_", "t_star", "t_end", "cfl", "omega"):
            object.__setattr__(self, name, check_number(name, getattr(self, name)))
        if self.accuracy is not None:
            if self.cells is not None:
                raise NatmetricInputError("give cells or accuracy, not both", ("cells", "accuracy"))
            object.__setattr__(self, "accuracy", check_accuracy(self.accuracy))
        for name in ("h", "yield_"):
            _check(name, PARAMS[name.rstrip("_")], getattr(self, name), name.rstrip("_"))
        check_number("omega", self.omega, ">= 0", "1/tau0", why="0: steady slope")
        if self.cells is None:
            tol = DEFAULT_ACCURACY if self.accuracy is None else self.accuracy
            x = self.forcing / self.yield_ if self.yield_ else None
            # the grid is the case's own choice: fine enough for the accuracy and, for a
            # shaken layer, for the shaking (omega dt <= pi/8, dt = cfl h / cells)
            shaking = math.ceil(self.omega * self.cfl * self.h / MAX_PHASE_STEP - 1e-9)
            object.__setattr__(self, "cells", max(cells_for(self.h, tol, x), shaking))
        if isinstance(self.cells, float):
            raise NatmetricInputError(f"cells must be an integer, got {self.cells!r}", ("cells",))
        object.__setattr__(self, "cells", _check("cells", CELLS, self.cells, integer=True))
        for name in ("forcing", "t_star"):
            _check(name, PARAMS[name], getattr(self, name))
        if self.t_star > self.t_end:
            raise NatmetricInputError(
                f"t_end must be >= t_star, got {self.t_end} < {self.t_star}", ("t_end", "t_star")
            )
        _check("cfl", CFL, self.cfl)
        dt = self.cfl * self.h / self.cells
        need = math.ceil(self.omega * self.cfl * self.h / MAX_PHASE_STEP - 1e-9)
        check_resolved(self.omega, dt, f": give at least {need} cells (or none: chosen so)",
                       ("cells",))  # fmt: skip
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
            check_number(name, v, "> 0", why="a finite positive number")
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

    @property
    def values(self) -> dict[str, float]:
        """The case as the declared parameters of a layer scene (PARAMS, and omega)."""
        out = {"h": self.h, "forcing": self.forcing, "yield": self.yield_,
               "t_star": self.t_star, "t_end": self.t_end}  # fmt: skip
        if self.omega > 0:
            out["omega"] = self.omega
        return out

    @property
    def regime(self) -> str:
        """The paper's regime of the case (:func:`regime_of`)."""
        return regime_of(self.forcing, self.yield_)


def regime_of(forcing: float, yield_: float) -> str:
    """The paper's regimes by rho G_x H against sigma_Y and S (section IV E)."""
    if forcing >= 1:
        return "runaway"
    if forcing < yield_ / 2 or forcing == 0:
        return "elastic"
    if forcing <= yield_:
        return "unsteady"
    return "steady-yield"


def summarize(result, fields: tuple[str, ...]) -> dict:
    """A layer run's JSON object: its case, ``fields`` and energy budget, non-finite as None."""
    out = {"case": {k.rstrip("_"): v for k, v in asdict(result.case).items()}}
    out.update({k: finite_or_none(getattr(result, k)) for k in fields})
    out["energy"] = {k: finite_or_none(v) for k, v in result.energy.items()}
    return out


def _range(valid: str) -> str:
    """A declared range as a help text says it: "in [0, 1)", "> 0"."""
    return f"in {valid}" if valid[:1] in "[(" else valid


def case_arguments(p, defaults=None, unless=None) -> None:
    """The flags of one layer case on an argparse parser (every layer scene's commands),
    each with its units, range and default in its help.  ``defaults`` gives h, forcing
    or yield_ a default (the others are required); ``unless`` names, for h, forcing or
    yield_, the flag that stands in for it (``{"yield_": "--fit"}``): not required then."""
    defaults, unless = defaults or {}, unless or {}
    for flag, dest, key in (("--h", "h", "h"), ("--forcing", "forcing", "forcing"),
                            ("--yield", "yield_", "yield")):  # fmt: skip
        param = PARAMS[key]
        text = f"{param.doc} ({param.units}), {_range(param.valid)}"
        if dest in defaults:
            text += f" (default {defaults[dest]:g})"
        elif dest in unless:
            text += f" (required unless {unless[dest]})"
        else:
            text += " (required)"
        p.add_argument(flag, dest=dest, type=float, default=defaults.get(dest),
                       required=dest not in defaults and dest not in unless,
                       help=text)  # fmt: skip
    for flag, key in (("--t-star", "t_star"), ("--t-end", "t_end")):
        param = PARAMS[key]
        p.add_argument(flag, type=float, default=param.default,
                       help=f"{param.doc} ({param.units}), {_range(param.valid)} (default "
                            f"{param.default:g}; t_end >= t_star)")  # fmt: skip
    p.add_argument(
        "--cells",
        type=int,
        default=None,
        help=f"cells across the layer, an integer in {CELLS.valid} (default: chosen by "
        "--accuracy; not with --accuracy)",
    )
    accuracy_argument(p)
    p.add_argument(
        "--cfl",
        type=float,
        default=DEFAULT_CFL,
        help=f"Courant number, in {CFL.valid} (default {DEFAULT_CFL})",
    )
    p.add_argument(
        "--omega",
        type=float,
        default=0.0,
        help="0: tilted slope; > 0: layer shaken at this angular frequency, 1/tau0, "
        "with --forcing the amplitude rho A omega^2 H/S (default 0)",
    )


def accuracy_argument(p) -> None:
    """The ``--accuracy`` flag (the grid from a target relative error)."""
    p.add_argument(
        "--accuracy",
        type=float,
        default=None,
        metavar="TOL",
        help=f"target relative error of steady and residual alpha, in {ACCURACY.valid}; "
        f"picks the cells from the measured convergence (default {DEFAULT_ACCURACY})",
    )


def case_from(args, **override) -> SlopeCase:
    """The case the flags of :func:`case_arguments` give (``override`` replaces some)."""
    for name in ("h", "forcing", "yield_"):
        if getattr(args, name) is None and name not in override:
            param = PARAMS[name.rstrip("_")]
            raise NatmetricInputError(f"{name} ({param.units}, {param.valid}) is required",
                                      (name,))  # fmt: skip
    kw = dict(h=args.h, forcing=args.forcing, yield_=args.yield_, t_star=args.t_star,
              t_end=args.t_end, cells=args.cells, cfl=args.cfl, omega=args.omega,
              accuracy=args.accuracy)  # fmt: skip
    kw.update(override)
    return SlopeCase(**kw)


def check_times(times, t_end: float) -> tuple[float, ...]:
    """Snapshot times as floats in [0, t_end], or an error saying which is not."""
    out = []
    for t in times:
        t = check_number("snapshot_times", t)
        if not 0 <= t <= t_end:
            raise NatmetricInputError(f"snapshot time {t} is outside the run [0, t_end = {t_end}]")
        out.append(t)
    return tuple(out)


def layer_parameters(values: dict[str, float], drive: float) -> tuple[float, float]:
    """The committed layer kernels' parameters (body_force, yield_) for declared
    values: the body force (rho G_x H/S)/(H/l0) times the schedule's factor ``drive``."""
    return (drive * values["forcing"] / values["h"], values["yield"])


def kernel_parameters(case: SlopeCase, forcing_on: bool = True) -> np.ndarray:
    """:func:`layer_parameters` of a case, with the forcing on or off."""
    return np.array(layer_parameters(case.values, 1.0 if forcing_on else 0.0))


@dataclass
class LayerRun:
    """The raw output of one layer integration (:func:`run_layer`)."""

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
    #: to the switch-off) and the time it was found frozen after it (the run stopped)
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


@dataclass(frozen=True)
class LayerPlan:
    """The grid of a layer run, what a controller of it needs: the steps, the step of the
    switch-off, the sampling and the sample times."""

    case: SlopeCase
    dt: float
    steps: int
    n_off: int
    sample_every: int
    times: np.ndarray
    snapshot_steps: np.ndarray


def layer_setup(case: SlopeCase, kernel, snapshot_times=(), energy: bool = True):
    """(Setup, LayerPlan, the snapshot times) of one case from rest on the case's grid:
    snapshots at ``snapshot_times``, 3T*/4 and t_end; the step is the Courant number
    times dz (the wave speed is 1 at rest); the forcing on until T* (on the time grid),
    a sine of ``omega`` for a shaken layer."""
    snapshot_times = check_times(snapshot_times, case.t_end)
    n = case.cells
    dz = case.h / n
    dt, n_steps = time_grid(case.t_end, case.cfl * dz)
    n_off = round(case.t_star / dt)  # the switch-off on the time grid
    sample_every = max(1, round(SAMPLE_INTERVAL / dt))
    wanted = sorted({*snapshot_times, 0.75 * case.t_star, case.t_end})
    snap_steps = tuple(min(n_steps, round(t / dt)) for t in wanted)
    setup = Setup(
        kernel=kernel,
        q0=np.tile(np.array(kernel.INITIAL, dtype=float)[:, None], (1, n + 1)),
        p_on=kernel_parameters(case),
        p_off=kernel_parameters(case, forcing_on=False),
        dt=dt,
        steps=n_steps,
        forcing=Forcing("sine" if case.omega > 0 else "step", (n_off * dt, case.omega)),
        dz=dz,
        sample_every=sample_every,
        snapshot_steps=snap_steps,
        budget=energy,
    )
    times = np.arange(n_steps // sample_every + 1) * sample_every * dt
    plan = LayerPlan(case=case, dt=dt, steps=n_steps, n_off=n_off, sample_every=sample_every,
                     times=times, snapshot_steps=np.array(snap_steps, dtype=np.int64))  # fmt: skip
    return setup, plan, wanted


def run_layer(
    case: SlopeCase, kernel, snapshot_times=(), energy: bool = True, controller=None
) -> LayerRun:
    """Integrate one case from rest with a committed layer kernel (natmetric.studies.driver).

    ``controller(plan)`` (optional) gives the run's :class:`~natmetric.studies.driver.
    Controller` (a scene that stops early once its observables have settled); it may
    say ``settled_at`` and ``frozen_at``.  ``energy``: integrate the energy budget (over
    the steps actually taken)."""
    setup, plan, wanted = layer_setup(case, kernel, snapshot_times, energy)
    ctl = controller(plan) if controller is not None else None
    run = integrate(setup, ctl)
    valid = np.isfinite(run.history[0])
    return LayerRun(
        status=run.status,
        steps=run.steps,
        dt=plan.dt,
        dz=setup.dz,
        p_on=setup.p_on,
        times=plan.times[valid],
        history=run.history[:, valid],
        snapshot_times=np.array(wanted),
        snapshots=run.snapshots,
        budget=run.budget,
        wall_seconds=run.wall_seconds,
        settled_at=getattr(ctl, "settled_at", None),
        frozen_at=getattr(ctl, "frozen_at", None),
        snapshot_steps=plan.snapshot_steps,
    )
