"""Integrating a declared scene: the generic case, run and result.

:func:`run` builds (or loads) the scene's generated module and integrates it
from its initial state: RK4 for a homogeneous scene, Richtmyer's scheme on a
column of ``cells`` cells for a column scene, with the forcing switched by the
scene's schedule.  The result says how the run ended (``status``) and what
regime it found:

* ``blow-up``: a field passed RUNAWAY_LIMIT or stopped being finite (the time
  is ``blow_up_at``), or the state grew without bound: over the second half
  of the run its largest magnitude rose at every sample and by more than
  GROWTH_FACTOR (``blow_up_at`` is then when that growth was detected);
* ``steady``: over the last STEADY_FRACTION of the run every declared
  observable (every field, for a scene without observables) changed by at most
  the run's tolerance of its magnitude (at least 1): STEADY_TOLERANCE for a
  homogeneous run (RK4's error is far below it), (dz/H)^2 for a column, the
  scale of the second-order scheme's error, so that an elastic ringing the run
  does not resolve does not make a resolved steady state ``unsteady``; and none
  drifts: its least-squares trend over the window moves it by at most
  STEADY_TOLERANCE (a slow loading is not steady, however small);
  ``oscillation`` reports the relative spread that remains;
* ``unsteady``: neither;
* ``invalid``: the state stopped being a natural metric (status
  ``not-positive-definite``: the natural left tensor b lost positive
  definiteness at a sample, said with the time and place), as a family of
  natural metrics can for some parameter values.

Observables are evaluated by the generated ``observables_numpy``.  A
homogeneous run reports each at t_end; a column run reports, for each
observable o, ``o_wall_end`` and ``o_max_end`` (at zeta = 0 and the maximum
over zeta, at t_end) and, for a scene switched off at a time t*, the paper's
windows: ``o_wall_forced``, ``o_max_forced`` (means over t*/2 .. 3t*/4) and
``o_wall_residual``, ``o_max_residual`` (at t_end).  No value is ever NaN: a
failed run reports None.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from natmetric.declaration.scene import Scene
from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import (
    CFL_EXCEEDED,
    DEFAULT_CELLS,
    DEFAULT_CFL,
    MAX_CELLS,
    MAX_NODE_STEPS,
    MAX_PHASE_STEP,
    MAX_SAMPLE_VALUES,
    MIN_CELLS,
    ODE_DT,
    OK,
    SAMPLE_INTERVAL,
    STATUS,
    check_steps,
    time_grid,
)
from natmetric.numerics.windows import finite_or_none
from natmetric.params import check_number
from natmetric.studies.driver import (
    Setup,
    check_resolved,
    forcing_of,
    integrate,
    resolving_step,
    warm,
)

GROWTH_FACTOR = 10.0
STEADY_FRACTION = 0.1
STEADY_TOLERANCE = 1e-6


@dataclass
class SceneRun:
    """One run of a declared scene; ``summary()`` is its JSON object."""

    scene: str
    params: dict[str, float]
    status: str
    regime: str
    t_end: float
    dt: float
    steps: int
    blow_up_at: float | None
    observables: dict[str, float | None]
    wall_seconds: float
    cells: int | None = None
    times: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)
    #: [sample, field] (homogeneous) or [sample, field, node] (column)
    samples: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)
    fields: tuple[str, ...] = ()
    #: the column's nodes (column scenes)
    zeta: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)
    #: sha256 of the declaration the kernel was generated from
    declaration_sha256: str = ""
    #: the state where the run stopped: [field] or [field, node]
    final: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)
    #: the relative spread of the observables over the last STEADY_FRACTION of the run,
    #: and the tolerance the regime was judged at
    oscillation: float | None = None
    steady_tolerance: float | None = None
    #: what went wrong, when something did
    message: str = ""
    #: the declared observables at every sample: [sample] or [sample, node]
    series: dict = field(default_factory=dict, repr=False)
    #: the model unit of the scene's own names that are not pure numbers
    #: (natmetric.Scene.model_units), for a saved run's metadata and its SI form
    units: dict[str, str] = field(default_factory=dict, repr=False)

    def to_dataset(self, material=None, density: float | None = None):
        """The run as an :class:`xarray.Dataset` (CF-1.10 metadata).

        Parameters
        ----------
        material : Material, optional
            The paste (natmetric.studies.units.Material, or a fit's): adds the SI form
            of every quantity whose model unit is known beside it (``time_s``, ...).
        density : float, optional
            The paste's density (kg/m^3), for lengths and velocities in SI units.

        Returns
        -------
        xarray.Dataset
            One variable per field, sampled every SAMPLE_INTERVAL tau0: on the
            dims ``time`` and ``zeta`` for a column scene, on ``time`` for a
            homogeneous one; the declared observables at every sample; the
            summary's numbers as 0-d variables; the parameters, the status, the
            scene, the natmetric version and the declaration's sha256 as attributes.
        """
        from natmetric.studies.dataset import (
            FIELD_INFO,
            column_dataset,
            finish,
            info,
            provenance,
            series_dataset,
        )

        attrs = provenance(self.scene, self.params)
        attrs["declaration_sha256"] = self.declaration_sha256
        summary = self.summary()
        taken = {*self.fields, *self.series}  # a homogeneous run's observables at t_end
        values = {(f"{k}_final" if k in taken else k): v for k, v in summary.items()
                  if k not in ("scene", "params", "wall_seconds")}  # fmt: skip
        known = {}  # the scene's own names in the units it declares
        for base, unit in self.units.items():
            if base not in FIELD_INFO:
                known[base] = (base.replace("_", " "), unit)
                known[f"{base}_final"] = (f"{base.replace('_', ' ')}, at the end of the run",
                                          unit)  # fmt: skip
        if self.cells is None:
            ds = series_dataset(self.fields, self.times, self.samples, attrs, values=values,
                                known=known)  # fmt: skip
        else:
            ds = column_dataset(self.fields, self.samples, {"time": self.times,
                                "zeta": self.zeta}, attrs=attrs, values=values,
                                known=known)  # fmt: skip
        for name, series in self.series.items():  # the observables as time series
            if name in ds:
                continue
            dims = ("time",) if self.cells is None else ("time", "zeta")
            ds[name] = (dims, np.asarray(series, dtype=float), info(name, known))
        return finish(ds, material, density)

    def summary(self) -> dict:
        out = {
            "scene": self.scene,
            "params": self.params,
            "status": self.status,
            "regime": self.regime,
            "blow_up_at": self.blow_up_at,
            "t_end": self.t_end,
            "dt": self.dt,
            "steps": self.steps,
            "cells": self.cells,
            "oscillation": finite_or_none(self.oscillation),
            "steady_tolerance": self.steady_tolerance,
        }
        if self.message:
            out["message"] = self.message
        out.update(
            {
                k: finite_or_none(None if v is None else float(v))
                for k, v in self.observables.items()
            }
        )
        out["wall_seconds"] = self.wall_seconds
        return out


@dataclass(frozen=True)
class Regime:
    """What a run found (see the module docstring): the regime, when a blow-up was seen,
    the relative oscillation left over the last STEADY_FRACTION and the tolerance."""

    regime: str
    at: float | None = None
    oscillation: float | None = None
    tolerance: float | None = None


def _regime(status: int, stopped_at: float, times: np.ndarray, mags: np.ndarray, rows,
            tolerance: float = STEADY_TOLERANCE) -> Regime:  # fmt: skip
    """A stopped run is a blow-up at ``stopped_at`` (``unresolved`` when the Courant check
    stopped it); else from the sampled largest magnitude ``mags`` and ``rows`` [sample,
    value] (the observables, or the fields), steady within ``tolerance``."""
    if status != OK:
        return Regime("unresolved" if status == CFL_EXCEEDED else "blow-up", stopped_at)
    half = mags[mags.size // 2 :]
    if half.size >= 3 and np.all(np.diff(half) > 0) and half[-1] > GROWTH_FACTOR * half[0]:
        t_half = times[mags.size // 2 :]
        k = int(np.argmax(half > GROWTH_FACTOR * half[0]))
        return Regime("blow-up", float(t_half[k]))
    n = max(2, int(STEADY_FRACTION * rows.shape[0]))
    last = rows[-n:]
    scale = np.maximum(1.0, np.abs(last).max(axis=0))
    spread = float(((last.max(axis=0) - last.min(axis=0)) / scale).max()) if last.size else 0.0
    # a ringing the scheme does not resolve may stay within the tolerance; a drift may not:
    # the least-squares trend over the window, at the strict STEADY_TOLERANCE
    k = np.arange(last.shape[0]) - 0.5 * (last.shape[0] - 1)
    trend = (k @ (last - last.mean(axis=0))) / max(float(k @ k), 1e-300)
    drift = float((np.abs(trend) * (last.shape[0] - 1) / scale).max()) if last.size else 0.0
    steady = spread <= tolerance and drift <= STEADY_TOLERANCE
    return Regime("steady" if steady else "unsteady", None, spread, tolerance)


def _observed(k, samples: np.ndarray, p_on: np.ndarray) -> dict[str, np.ndarray]:
    """The declared observables at every sample ([sample, field] or [sample, field, node])."""
    names = tuple(getattr(k, "OBSERVABLES", ()))
    if not names or not samples.size:
        return {}
    with np.errstate(all="ignore"):
        values = k.observables_numpy(*np.moveaxis(samples, 1, 0), *p_on)
    shape = (samples.shape[0], *samples.shape[2:])
    return {n: np.broadcast_to(np.asarray(values[n], dtype=float), shape).copy() for n in names}


def _rows(series: dict[str, np.ndarray], samples: np.ndarray) -> np.ndarray:
    """[sample, value]: the observables' values (every node's), else the fields'."""
    if series:
        return np.concatenate([v.reshape(v.shape[0], -1) for v in series.values()], axis=1)
    return samples.reshape(samples.shape[0], -1)


def not_positive_definite(k, samples: np.ndarray, times: np.ndarray, p_on, where=None) -> str:
    """Where the natural left tensor b stops being positive definite at a sample (the
    first time and place), or "" (a module without ``left_tensor_numpy`` is not checked)."""
    if not hasattr(k, "left_tensor_numpy") or not samples.size:
        return ""
    with np.errstate(all="ignore"):
        comps = [np.asarray(c, dtype=float) for c in
                 k.left_tensor_numpy(*np.moveaxis(samples, 1, 0), *p_on)]  # fmt: skip
    n = {1: 1, 3: 2, 6: 3}[len(comps)]
    b = np.zeros((*comps[0].shape, n, n))
    pairs = [(i, i) for i in range(n)] + [(i, j) for i in range(n) for j in range(i + 1, n)]
    for c, (i, j) in zip(comps, pairs, strict=True):
        b[..., i, j] = b[..., j, i] = c
    bad = np.zeros(comps[0].shape, dtype=bool)
    for m in range(1, n + 1):
        bad |= ~(np.linalg.det(b[..., :m, :m]) > 0)
    if not bad.any():
        return ""
    first = np.argwhere(bad)[0]
    place = "" if where is None or len(first) < 2 else f", zeta = {where[first[1]]:.4g}"
    return (f"the natural left tensor b is not positive definite at t = "
            f"{times[first[0]]:.4g}{place}: the state left the family's range of natural "
            "metrics")  # fmt: skip


def run(
    scene: Scene,
    params: dict[str, float] | None = None,
    t_end: float | None = None,
    cells: int | None = None,
    cfl: float = DEFAULT_CFL,
    spec_text: str = "",
    *,
    committed: bool = False,
) -> SceneRun:
    """Integrate a declared scene from its initial state.

    Parameters
    ----------
    scene : Scene
        The declaration; its kernel is generated (or loaded from the per-user
        cache) on first use.
    params : dict, optional
        Parameter values by name (defaults from the declaration), each checked
        against its declared range.
    t_end : float, optional
        End time in tau0 (default: the scene's parameter ``t_end``).
    cells : int, optional
        Cells across a column (column scenes; default 45), or across the height of a
        2-D scene (default 16; natmetric.studies.plane.run_plane).
    cfl : float
        Courant number of a column, in (0, 1].
    spec_text : str
        How the scene was named, recorded with the generated code.
    committed : bool
        Integrate a built-in scene with its committed kernel (natmetric.generated, the
        paper's floating-point forms) instead of one generated from the declaration.

    Returns
    -------
    SceneRun or PlaneRun
        (a 2-D scene's: natmetric.studies.plane) ``status``, ``regime`` (steady,
        unsteady, blow-up), ``observables`` and
        the samples; ``to_dataset()`` gives them as an xarray Dataset.
    """
    vals = scene.values(params)
    if t_end is None:
        if "t_end" not in vals:
            raise NatmetricInputError(f"scene {scene.name}: give t_end; the scene declares "
                                     "no end time of its own", ("t_end",))
        t_end = vals["t_end"]
    t_end = check_number("t_end", t_end, "(0, 1e6]", "tau0")
    if len(scene.depends_on) == 2:  # a 2-D label space: the material point method
        from natmetric.studies.plane import run_plane

        return run_plane(scene, vals, t_end, cells=cells, spec_text=spec_text,
                         committed=committed)  # fmt: skip
    kernel = _kernel(scene, vals, spec_text, committed)
    if hasattr(kernel.module, "integrate_column"):
        return _run_column(scene, kernel, vals, t_end, Grid(cells=cells, cfl=cfl))
    if cells is not None:
        raise NatmetricInputError(f"scene {scene.name} is homogeneous: it has no cells")
    return _run_ode(scene, kernel, vals, t_end)


@dataclass(frozen=True)
class Kernel:
    """The module a run integrates and its parameters with the forcing on and off."""

    module: object
    p_on: np.ndarray
    p_off: np.ndarray


@dataclass(frozen=True)
class Grid:
    """A column run's grid: cells across the column (None: DEFAULT_CELLS), Courant number."""

    cells: int | None
    cfl: float


def _kernel(scene: Scene, vals: dict, spec_text: str, committed: bool) -> Kernel:
    """The scene's committed kernel (its registry entry's, for the same declaration) or one
    generated from it, with its parameters."""
    if committed:
        from natmetric.declaration.registry import committed_kernel

        found = committed_kernel(scene)
        return Kernel(module=found.module, p_on=np.array(found.parameters(vals, 1.0)),
                      p_off=np.array(found.parameters(vals, 0.0)))  # fmt: skip
    from natmetric.codegen.build import build

    k = build(scene, spec_text)
    p_vals = [vals[n] for n in scene.params]  # the kernel's order after drive_factor
    return Kernel(module=k, p_on=np.array([1.0, *p_vals]), p_off=np.array([0.0, *p_vals]))


def _omega(scene: Scene, vals: dict) -> float:
    """The angular frequency of the scene's scheduled forcing (0: none declared)."""
    return vals[scene.schedule.omega] if scene.schedule.omega else 0.0


def _run_ode(scene: Scene, kernel: Kernel, vals: dict, t_end: float) -> SceneRun:
    k, p = kernel.module, (kernel.p_on, kernel.p_off)
    # the step is the scene's own choice: ODE_DT, shorter where it must resolve omega
    dt, n_steps = time_grid(t_end, resolving_step(_omega(scene, vals), ODE_DT))
    check_steps(t_end, dt, f"scene {scene.name}: t_end = {t_end:g} tau0")
    every = max(1, round(SAMPLE_INTERVAL / dt))
    forcing, _ = forcing_of(scene, vals, dt)
    setup = Setup(kernel=k, q0=np.array(k.INITIAL, dtype=float), p_on=p[0], p_off=p[1], dt=dt,
                  steps=n_steps, forcing=forcing, sample_every=every)  # fmt: skip
    warm(setup)
    traj = integrate(setup)
    q, status, done = traj.final, traj.status, traj.steps
    ok = traj.history[:, np.isfinite(traj.history).all(axis=0)]
    times = np.arange(ok.shape[1]) * every * dt
    mags = np.abs(ok).max(axis=0) if ok.size else np.zeros(0)
    series = _observed(k, ok.T, p[0])
    found = _regime(status, done * dt, times, mags, _rows(series, ok.T))
    names = tuple(getattr(k, "OBSERVABLES", ()))  # a committed paper kernel may have none
    obs: dict[str, float | None] = dict.fromkeys(names)
    if status == OK and names:
        out = k.observables_numpy(*q, *p[0])
        obs = {n: float(np.asarray(v)) for n, v in out.items()}
    invalid = not_positive_definite(k, ok.T, times, p[0])
    return SceneRun(scene=scene.name, params=vals, units=scene.model_units(),
                    status="not-positive-definite" if invalid else STATUS[status],
                    regime="invalid" if invalid else found.regime, t_end=t_end, dt=dt,
                    steps=int(done), blow_up_at=found.at,
                    observables=dict.fromkeys(obs) if invalid else obs,
                    wall_seconds=traj.wall_seconds, cells=None, times=times, samples=ok.T,
                    fields=tuple(k.FIELDS), declaration_sha256=_sha(k), final=q,
                    oscillation=found.oscillation, steady_tolerance=found.tolerance,
                    message=invalid, series=series)  # fmt: skip


class Sampler:
    """The controller of a generic column run: pauses every ``every`` steps and keeps the
    state then in ``samples[n // every]``."""

    def __init__(self, every: int, samples: np.ndarray) -> None:
        self.every, self.samples = every, samples

    def pause(self, n: int) -> int:
        return n + self.every

    def look(self, n: int, q: np.ndarray, record) -> int:
        if n % self.every == 0:
            self.samples[n // self.every] = q
        return n


def _run_column(scene: Scene, kernel: Kernel, vals: dict, t_end: float, grid: Grid) -> SceneRun:
    k, p = kernel.module, (kernel.p_on, kernel.p_off)
    cells, cfl = grid.cells, grid.cfl
    cfl = check_number("cfl", cfl, "(0, 1]")
    h = check_number(scene.depth, vals[scene.depth], "> 0", "the column height")
    c0 = max(k.wave_speed(np.array(k.INITIAL, dtype=float), p[0]), 1e-300)
    # dt = cfl h / (cells c0): cells not given are chosen fine enough for omega too
    need = math.ceil(_omega(scene, vals) * cfl * h / (c0 * MAX_PHASE_STEP) - 1e-9)
    cells = max(DEFAULT_CELLS, need) if cells is None else cells
    if isinstance(cells, bool | float):
        raise NatmetricInputError(f"cells must be an integer, got {cells!r}", ("cells",))
    cells = check_number("cells", cells, f"[{MIN_CELLS}, {MAX_CELLS}]", integer=True)
    nf = len(k.FIELDS)
    q = np.tile(np.array(k.INITIAL, dtype=float)[:, None], (1, cells + 1))
    dz = h / cells
    dt, n_steps = time_grid(t_end, cfl * dz / c0)
    check_resolved(_omega(scene, vals), dt, f": give at least {need} cells (or none)",
                   ("cells",))  # fmt: skip
    if n_steps * (cells + 1) > MAX_NODE_STEPS:
        raise NatmetricInputError(
            f"{n_steps} steps of {cells + 1} nodes is beyond what natmetric runs; "
            "lower t_end or cells"
        )
    forcing, t_off = forcing_of(scene, vals, dt)
    every = max(1, round(SAMPLE_INTERVAL / dt))
    if (n_steps // every + 1) * nf * (cells + 1) > MAX_SAMPLE_VALUES:
        raise NatmetricInputError(
            f"t_end = {t_end:g} tau0 on {cells} cells keeps {n_steps // every + 1} samples of "
            f"{nf} fields on {cells + 1} nodes, more than {MAX_SAMPLE_VALUES:.0e} values: "
            "lower t_end or cells", ("t_end", "cells"))
    samples = np.full((n_steps // every + 1, nf, cells + 1), np.nan)
    samples[0] = q
    setup = Setup(kernel=k, q0=q, p_on=p[0], p_off=p[1], dt=dt, steps=n_steps,
                  forcing=forcing, dz=dz, sample_every=every)  # fmt: skip
    warm(setup)
    traj = integrate(setup, Sampler(every, samples))
    status, done = traj.status, traj.steps
    valid = np.isfinite(samples).all(axis=(1, 2))
    samples = samples[valid]
    times = np.nonzero(valid)[0] * every * dt
    mags = np.abs(samples).max(axis=(1, 2)) if samples.size else np.zeros(0)
    series = _observed(k, samples, p[0])
    # the second-order scheme's error scale: a ringing below it is not resolved
    found = _regime(status, done * dt, times, mags, _rows(series, samples),
                    max(STEADY_TOLERANCE, (1.0 / cells) ** 2))  # fmt: skip
    final = traj.final
    zeta = np.linspace(0.0, h, cells + 1)
    invalid = not_positive_definite(k, samples, times, p[0], zeta)
    obs = _column_observables(k, final if status == OK and not invalid else None, samples,
                              times, p[0], t_off)  # fmt: skip
    return SceneRun(scene=scene.name, params=vals, units=scene.model_units(),
                    status="not-positive-definite" if invalid else STATUS[status],
                    regime="invalid" if invalid else found.regime, t_end=t_end, dt=dt,
                    steps=int(done), blow_up_at=found.at, observables=obs,
                    wall_seconds=traj.wall_seconds, cells=cells, times=times, samples=samples,
                    fields=tuple(k.FIELDS), zeta=zeta, declaration_sha256=_sha(k), final=final,
                    oscillation=found.oscillation, steady_tolerance=found.tolerance,
                    message=invalid, series=series)  # fmt: skip


def _sha(k) -> str:
    """The declaration's sha256 a module was generated from (a committed one may have none)."""
    return getattr(k, "DECLARATION_SHA256", "")


def _column_observables(k, final, samples, times, p_on, t_off) -> dict[str, float | None]:
    names = tuple(getattr(k, "OBSERVABLES", ()))  # a committed paper kernel may have none
    keys = [f"{n}_{w}" for n in names for w in ("wall_end", "max_end")]
    forced = math.isfinite(t_off)
    if forced:
        keys += [f"{n}_{w}" for n in names for w in
                 ("wall_forced", "max_forced", "wall_residual", "max_residual")]  # fmt: skip
    out: dict[str, float | None] = dict.fromkeys(keys)
    if final is None or not names:
        return out
    end = k.observables_numpy(*final, *p_on)
    for n in names:
        v = np.broadcast_to(np.asarray(end[n], dtype=float), final.shape[1:])
        out[f"{n}_wall_end"], out[f"{n}_max_end"] = float(v[0]), float(v.max())
        if forced:
            out[f"{n}_wall_residual"], out[f"{n}_max_residual"] = float(v[0]), float(v.max())
    if forced:
        sel = (times >= 0.5 * t_off - 1e-12) & (times <= 0.75 * t_off + 1e-12)
        if sel.any():
            win = samples[sel]
            vals = k.observables_numpy(*np.moveaxis(win, 1, 0), *p_on)
            for n in names:
                v = np.broadcast_to(np.asarray(vals[n], dtype=float), (win.shape[0], win.shape[2]))
                out[f"{n}_wall_forced"] = float(v[:, 0].mean())
                out[f"{n}_max_forced"] = float(v.max(axis=1).mean())
    return out
