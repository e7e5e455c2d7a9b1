"""Integrating a 2-D label scene: its particles, its run and its result.

:func:`run_plane` fills the label rectangle 0 <= xi <= L, 0 <= zeta <= H of a
declared 2-D scene with material points (PPC x PPC per grid cell, each a label),
lays the background grid over the reach of the flow and integrates it through
the driver (natmetric.studies.driver.integrate_plane) with the scene's generated
kernel (natmetric.numerics.mpm).  At each output time it keeps every particle's
position and fields, and the free surface h(x, t): the top of the paste over
bins of one grid cell, from the label rectangle's top row (the free surface).
The result reports how the run ended (``ok``,
``non-finite``, ``unresolved`` with when, where and why, ``not-positive-definite``
where b left the natural metrics at a sample, or ``torn`` where the paste came apart
at a sample: a gap the grid does not bridge, :func:`torn_apart`), the largest strain
reached, the area's drift, the largest |J - 1| and the energy budget, and gives
the fields as an xarray Dataset on (time, xi, zeta).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import (
    DEFAULT_CELLS_2D,
    DEFAULT_SAMPLES,
    MAX_CELLS_2D,
    MAX_PARTICLES,
    MIN_CELLS_2D,
    MPM_CFL,
    OK,
    P2G_CHUNKS,
    PARALLEL_MIN_POINTS,
    PPC,
    STATUS,
    UNRESOLVED,
)
from natmetric.params import check_number

if TYPE_CHECKING:
    from natmetric.declaration.scene import Scene

#: |J - 1| beyond which the paste is no longer nearly incompressible: unresolved
J_TOLERANCE = 0.1
#: how the wall's traction is taken from the first grid cell's material points: ``sum``
#: their shear stresses each weighted by its share of the quadrature (the transfers'
#: own), ``mean`` their Shepard mean, the paste's stress however the points lie (where a
#: front lays its paste on the wall they crowd it, and the sum holds a deposit up to
#: that much thicker); natmetric.numerics.mpm
WALL_TRACTIONS = ("sum", "mean")
#: why a run was unresolved, by natmetric.numerics.mpm's reason codes
REASONS = {1: "|J - 1| passed the weak compressibility's tolerance (the pressure waves no "
              "longer hold the paste incompressible: raise kappa or refine)",
           2: "a particle left the grid (give the flow more reach)"}  # fmt: skip


@dataclass
class PlaneRun:
    """A 2-D run: how it ended, its samples and its diagnostics (see the module docstring).

    ``times`` [k]; ``x``, ``z`` [k, i, j] the positions of the particle of labels
    (xi_i, zeta_j); ``fields`` {name: [k, i, j]} (b's components); ``surface`` [k, m]
    the free surface h on the bins ``bins``; ``kinetic``, ``elastic``, ``volumetric``
    [k] and ``budget`` (work, plastic, bulk, wall) at the end; ``unresolved`` says when,
    where and why (empty when resolved).
    """

    scene: Scene
    params: dict
    status: str
    times: np.ndarray
    xi: np.ndarray
    zeta: np.ndarray
    x: np.ndarray
    z: np.ndarray
    fields: dict
    surface: np.ndarray
    bins: np.ndarray
    kinetic: np.ndarray
    elastic: np.ndarray
    volumetric: np.ndarray
    area: np.ndarray
    j_error: np.ndarray
    max_stretch: np.ndarray
    max_speed: np.ndarray
    budget: np.ndarray
    cells: int
    dx: float
    steps: int
    wall_seconds: float
    unresolved: str = ""
    wall_traction: str = "sum"
    extra: dict = field(default_factory=dict)

    @property
    def reached(self) -> int:
        """The number of samples the run reached."""
        return int(np.sum(np.isfinite(self.kinetic)))

    def largest_strain(self) -> float:
        """The largest principal stretch lambda of F reached, as the shear lambda - 1/lambda
        (for simple shear, its amount gamma)."""
        lam = float(np.nanmax(self.max_stretch))
        return lam - 1.0 / lam

    def energy_residual(self) -> float:
        """What is left of the energy balance at the end over the work of the body force:
        the transfers' numerical dissipation (0 for an exact scheme)."""
        k = self.reached - 1
        work, plastic, bulk, wall = self.budget[:4]
        stored = self.kinetic[k] + self.elastic[k] + self.volumetric[k] - (
            self.kinetic[0] + self.elastic[0] + self.volumetric[0])
        return float((work - plastic - bulk - wall - stored) / work) if work else 0.0

    def summary(self) -> dict:
        """Plain numbers (JSON): how the run ended and its diagnostics."""
        from natmetric.numerics.windows import finite_or_none

        k = self.reached - 1
        return {
            "scene": self.scene.name,
            "status": self.status,
            "unresolved": self.unresolved or None,
            "t_reached": finite_or_none(self.times[k]),
            "cells": self.cells,
            "particles": int(self.x[0].size),
            "steps": self.steps,
            "largest_strain": finite_or_none(self.largest_strain()),
            "peak_speed": finite_or_none(float(self.budget[4])),
            "area_drift": finite_or_none(abs(self.area[k] / self.area[0] - 1)),
            "max_j_error": finite_or_none(float(np.nanmax(self.j_error))),
            "energy_residual": finite_or_none(self.energy_residual()),
            "wall_seconds": round(self.wall_seconds, 3),
            "wall_traction": self.wall_traction,
            **self.extra,
        }

    def to_dataset(self, material=None, density: float | None = None, *,
                   values: dict | None = None, series: dict | None = None):  # fmt: skip
        """The samples as a CF-1.10 xarray Dataset: positions x, z and b's components on
        (time, xi, zeta), the free surface h on (time, x_bin), the energies, area and
        largest |J - 1| on time, the summary's numbers as results; SI forms beside the
        model quantities when ``material`` is given (natmetric.studies.dataset.finish);
        a scene adds its own results ``values`` and histories ``series`` {name: [time]}
        (named in PLANE_INFO)."""
        import xarray as xr

        from natmetric.studies.dataset import finish, info, provenance, results

        k = self.reached
        dims = ("time", "xi", "zeta")
        known = {**PLANE_INFO, **{n: (f"{n}: {desc}", "1") for n, desc in
                                  (("bxx", "natural left tensor b_xx"),
                                   ("bzz", "natural left tensor b_zz"),
                                   ("bxz", "natural left tensor b_xz"))}}  # fmt: skip
        data = {"x": (dims, self.x[:k], info("x", known)),
                "z": (dims, self.z[:k], info("z", known))}  # fmt: skip
        for name, field_values in self.fields.items():
            data[name] = (dims, field_values[:k], info(name, known))
        data["h"] = (("time", "x_bin"), self.surface[:k], info("h", known))
        for name in ("kinetic", "elastic", "volumetric"):
            data[f"{name}_energy"] = ("time", getattr(self, name)[:k],
                                      info(f"{name}_energy", known))  # fmt: skip
        data["area"] = ("time", self.area[:k], info("area", known))
        data["j_error"] = ("time", self.j_error[:k], info("j_error", known))
        for name, history in (series or {}).items():
            data[name] = ("time", np.asarray(history[:k], dtype=float), info(name, known))
        coords = {"time": ("time", self.times[:k], info("time")),
                  "xi": ("xi", self.xi, info("xi", known)),
                  "zeta": ("zeta", self.zeta, info("zeta")),
                  "x_bin": ("x_bin", self.bins + 0.5 * self.dx, info("x_bin", known))}  # fmt: skip
        values = {n: v for n, v in {**self.summary(), **(values or {})}.items()
                  if isinstance(v, int | float) and not isinstance(v, bool)
                  and n not in ("wall_seconds", "cells", "steps")}  # fmt: skip
        more, scalars = results(values, known)
        attrs = {**provenance(self.scene.name, self.params), "status": self.status,
                 "method": "material point method (MLS-MPM with APIC transfers, J-bar)",
                 **more}  # fmt: skip
        if self.unresolved:
            attrs["unresolved"] = self.unresolved
        ds = xr.Dataset({**data, **scalars}, coords=coords, attrs=attrs)
        return finish(ds, material, density)


#: long_name and model unit of a 2-D run's variables (natmetric.studies.dataset.info)
PLANE_INFO = {
    "x": ("position x of the material point", "l0"),
    "z": ("position z of the material point (height above the wall)", "l0"),
    "xi": ("label xi (the position x at t = 0)", "l0"),
    "x_bin": ("position x of the free-surface bin's centre", "l0"),
    "h": ("free surface h(x, t): the top of the paste", "l0"),
    "kinetic_energy": ("kinetic energy per unit width", "S l0^2"),
    "elastic_energy": ("elastic energy per unit width", "S l0^2"),
    "volumetric_energy": ("energy of the bulk modulus's compression per unit width",
                          "S l0^2"),
    "area": ("area of the paste (volume per unit width)", "l0^2"),
    "j_error": ("largest |J - 1|, J = det F the volume ratio", "1"),
    "t_reached": ("time the run reached", "tau0"),
    "largest_strain": ("largest strain reached, lambda - 1/lambda of the largest principal "
                       "stretch", "1"),
    "peak_speed": ("largest speed of the paste at any step", "l0/tau0"),
    "area_drift": ("relative change of the area over the run", "1"),
    "max_j_error": ("largest |J - 1| over the samples", "1"),
    "energy_residual": ("energy balance residual over the work of the body force", "1"),
    "particles": ("number of material points", "1"),
    "runout": ("runout x_f: the front of the deposit", "l0"),
    "runout_theory": ("runout of the arrested state, lubrication theory", "l0"),
    "runout_error": ("relative error of the runout against lubrication theory", "1"),
    "height": ("largest height h_max of the deposit", "l0"),
    "height_theory": ("largest height of the arrested state, lubrication theory", "l0"),
    "height_error": ("relative error of h_max against lubrication theory", "1"),
    "aspect": ("final aspect ratio h_max / x_f", "1"),
    "reynolds": ("Reynolds number rho U H0 / eta_p of the fastest motion", "1"),
    "bn": ("Bingham number tau_Y / (rho g H0)", "1"),
    "runout_extrapolated": ("runout extrapolated to arrest, x_inf of x_inf - c t^-p", "l0"),
    "runout_extrapolated_error": ("relative error of the extrapolated runout against "
                                  "lubrication theory", "1"),
    "approach_exponent": ("exponent p of the approach to arrest, x_inf - c t^-p", "1"),
    "yield": ("yield stress sigma_Y", "S"),
    "runout_history": ("runout x_f(t): the front of the deposit", "l0"),
    "height_history": ("largest height h_max(t) of the deposit", "l0"),
    "thickness": ("thickness of the middle third of the layer at the end", "l0"),
    "thickness_history": ("thickness of the middle third of the layer", "l0"),
    "lubrication_thickness_history": ("thickness of the middle third of the same layer by "
                                      "the shallow-layer (lubrication) theory", "l0"),
    "lubrication_thickness_error": ("relative error of the shallow-layer theory's middle "
                                    "third at the end against H_f", "1"),
    "yield_thickness": ("yield thickness H_f = tau_Y / (rho G_x)", "l0"),
    "thickness_error": ("relative error of the thickness against H_f", "1"),
    "tail": ("upslope end of the layer", "l0"),
    "front": ("downslope end of the layer", "l0"),
    "final_speed": ("largest speed of the paste at the end", "l0/tau0"),
    "thickness_spread": ("spread (max - min) of the thickness over the middle third at the "
                         "end, over H_f", "1"),
    "thickness_spread_history": ("spread (max - min) of the thickness over the middle third",
                                 "l0"),
    "middle_speed": ("largest speed of the middle third of the layer at the end", "l0/tau0"),
    "middle_speed_history": ("largest speed of the middle third of the layer", "l0/tau0"),
    "wall_tension": ("normal stress difference (sigma_xx - sigma_zz)/S at the wall (the first "
                     "cell's points), the middle third's mean at the end", "S"),
    "wall_yield": ("Eps/Y^2 at the wall (the first cell's points), the middle third's mean at "
                   "the end (1: at yield)", "1"),
    "tension_yield_thickness": ("yield thickness of a layer carrying the wall's tension, "
                                "s_Y(N)/(rho G_x)", "l0"),
    "layer_tension": ("depth-integrated normal stress difference int (sigma_xx - sigma_zz) "
                      "dz, the middle third's mean at the end", "S l0"),
    "tension_gradient": ("slope along x of the depth-integrated normal stress difference "
                         "over the middle third at the end", "S"),
    "balance_thickness": ("thickness at which the middle third's wall yields under its "
                          "tension, given the slopes of its surface and of its "
                          "depth-integrated tension", "l0"),
}  # fmt: skip


def shear_yield_stress(yield_: float) -> float:
    """The stress at which steady simple shear of the 2-D model stops, tau_Y / S, for
    Y = sigma_Y/S: the flowing state b_zz = K = sqrt(1 - s^2) reaches Eps = Y^2 at
    s = Y sqrt(4 + Y^2)/(2 + Y^2), slightly below Y (tested against the steady state of a
    generated point law)."""
    y2 = yield_ * yield_
    return yield_ * math.sqrt(4.0 + y2) / (2.0 + y2)


def steady_shear_rate(stress, yield_: float) -> np.ndarray:
    """The rate (1/tau0) of steady simple shear of the 2-D model at the shear stress
    sigma_xz/S = ``stress`` (0 <= stress < 1), for Y = sigma_Y/S: nu(Eps) s / K, with b_zz
    = K = sqrt(1 - s^2), b_xx = K + 2 s^2/K and nu = 1 - Y/sqrt(Eps) above yield (*3), 0
    below it (:func:`shear_yield_stress`); it grows without bound as s nears 1, where
    the flow runs away.  The model's flow curve, which a shallow-layer theory of its
    flows integrates (natmetric.studies.lubrication)."""
    s = np.asarray(stress, dtype=float)
    k = np.sqrt(1.0 - s * s)
    eps = 2.0 * k + 2.0 * s * s / k - 2.0
    nu = np.maximum(0.0, 1.0 - yield_ / np.sqrt(np.maximum(eps, 1e-300)))
    return nu * s / k


def shear_yield_under_tension(yield_: float, tension: float) -> float:
    """The shear stress sigma_xz/S at which paste carrying the normal stress difference
    ``tension`` = (sigma_xx - sigma_zz)/S = b_xx - b_zz yields, Eps = tr b - 2 = Y^2 with
    det b = 1: sqrt(Y^2 + Y^4/4 - N^2/4), which depends on |N| only.  Steady shear's own
    N = 2 s^2/sqrt(1 - s^2) gives tau_Y (:func:`shear_yield_stress`); N = 0 the most,
    (Y/2) sqrt(4 + Y^2); a stretched layer's larger |N| less, down to 0 at the extensional
    yield |N| = Y sqrt(4 + Y^2), and 0 beyond it (the paste yields in extension alone)."""
    y2 = yield_ * yield_
    return math.sqrt(max(y2 + 0.25 * y2 * y2 - 0.25 * tension * tension, 0.0))


#: the rows of material points whose quadratic gives the wall value: the third to the
#: eighth (grid cells 2 to 4).  The first cell's points sit between the wall's condition,
#: imposed midway between their row of nodes and the ghost row, and the rest of the
#: layer; their alpha carries the wall's first-order error (2-3 % low at 30-45 cells)
#: and is left out.
WALL_ROWS = slice(2, 8)


def wall_value(z: np.ndarray, field: np.ndarray, where: np.ndarray | None = None) -> float:
    """A field at z = 0 from one sample z, field [xi, zeta] of a layer: the least-squares
    quadratic through the means of its WALL_ROWS rows of material points (over the
    labels ``where`` [xi, zeta] holds, default all), at z = 0; NaN where a row has none."""
    if where is None:
        zz = z[:, WALL_ROWS].mean(axis=0)
        ff = field[:, WALL_ROWS].mean(axis=0)
    else:
        rows = range(z.shape[1])[WALL_ROWS]
        if not all(where[:, j].any() for j in rows):
            return math.nan
        zz = np.array([z[:, j][where[:, j]].mean() for j in rows])
        ff = np.array([field[:, j][where[:, j]].mean() for j in rows])
    if not (np.isfinite(zz).all() and np.isfinite(ff).all()):
        return math.nan
    return float(np.polyval(np.polyfit(zz, ff, 2), 0.0))


def wall_values(z: np.ndarray, field: np.ndarray) -> np.ndarray:
    """The field at z = 0 at each sample of z, field [time, xi, zeta]
    (:func:`wall_value` over all the labels)."""
    return np.array([wall_value(z[k], field[k]) for k in range(z.shape[0])])


def wall_arrays(scene: Scene, conditions) -> tuple[np.ndarray, list[int]]:
    """The wall's conditions (component, kind, a, c, e of a f + c f' + e = 0, f' the
    inward derivative; the generated ``wall_conditions``) as the grid's [2, 3] array and
    kinds; a slip length -c/a below zero is refused: such a wall would drive the paste."""
    walls = np.zeros((2, 3))
    kinds = [0, 0]
    names = list(scene.velocities.values())
    for comp, kind, a, c, e in conditions:
        if kind == 1 and c * a > 0:
            raise NatmetricInputError(
                f"scene {scene.name}: the wall condition on {names[comp]} has the slip length "
                f"{-c / a:g} < 0 (a f + c f' + e = 0, f' the inward derivative, needs "
                "c/a <= 0: U - slip*d_U with slip >= 0)", tuple(scene.params))  # fmt: skip
        kinds[comp] = kind
        walls[comp] = (a, c, e)
    return walls, kinds


@dataclass(frozen=True)
class Inflow:
    """A supply at the upstream end of a 2-D run: the grid's node columns upstream of x =
    ``gate`` (l0) move at the velocity (u(z), 0), ``profile`` giving u (l0/tau0) at the
    heights z (l0) of the rows of nodes, brought up from rest linearly over ``ramp``
    (tau0), until the output time ``t_cut``, when the paste still upstream of the gate
    (what is left of the reservoir) is taken away: the supply is cut and the layer's
    upstream end is a free end (natmetric.numerics.mpm).  The label rectangle's part
    upstream of the gate is the reservoir: long enough that its top, moving at u(H),
    has not passed the gate by t_cut.  The ramp lets a layer started from rest take the
    supply up as it starts to flow: held at u(z) from t = 0, the paste at the gate is
    sheared at once against the paste at rest past it, and carries that start along the
    wall downstream."""

    gate: float
    t_cut: float
    profile: Callable[[np.ndarray], np.ndarray]
    ramp: float = 0.0


def _particles(kernel, scene: Scene, vals: dict, cells: int, reach: tuple[float, float],
               inflow: Inflow | None = None, *, wall_traction: str = "sum"):  # fmt: skip
    """The material points filling the label rectangle and the grid over the reach."""
    from natmetric.numerics.mpm import GHOST
    from natmetric.numerics.problem import PlaneGrid, PlaneParticles

    H, L = vals[scene.depth], vals[scene.width]
    dx = H / cells
    nx, nz = max(1, round(PPC * L / dx)), PPC * cells
    if nx * nz > MAX_PARTICLES:
        raise NatmetricInputError(
            f"{nx * nz} material points (width/h = {L / H:g} at {cells} cells) exceed "
            f"{MAX_PARTICLES}: use fewer cells", ("cells",))
    sx, sz = L / nx, H / nz
    xi = (np.arange(nx) + 0.5) * sx
    zeta = (np.arange(nz) + 0.5) * sz
    X, Z = np.meshgrid(xi, zeta, indexing="ij")
    n = nx * nz
    periodic = bool(kernel.PERIODIC)
    if periodic:
        cells_x = L / dx
        if abs(cells_x - round(cells_x)) > 1e-9:
            raise NatmetricInputError(
                f"a periodic scene's width is a whole number of cells: width/h * cells = "
                f"{cells_x:g}", ("width", "cells"))
        x_lo, x_hi, nxper = 0.0, L, round(cells_x)
    else:
        x_lo = 0.0 if kernel.SYMMETRY else -reach[0]
        x_hi, nxper = L + reach[0], 0
    z_hi = H + reach[1]
    ngx = round((x_hi - x_lo) / dx) + 7
    ngz = round(z_hi / dx) + 7
    kappa = vals.get("kappa")
    if kappa is None:
        raise NatmetricInputError(f"scene {scene.name}: a 2-D scene declares the bulk modulus "
                                  "kappa (its pressure)", ("kappa",))  # fmt: skip
    p_scene = [vals[n] for n in scene.params]
    walls, kinds = wall_arrays(scene, kernel.wall_conditions(np.array(p_scene)))
    if wall_traction == "mean" and kinds[0] != 1:
        raise NatmetricInputError(f"wall_traction 'mean' needs a wall that holds U (no slip, "
                                  f"or Navier slip): {scene.name}'s does not",
                                  ("wall_traction",))  # fmt: skip
    zeta_b = 0.25 * math.sqrt(kappa + 1.0) * dx  # damps the pressure waves at the grid scale
    ramp = 0.0 if inflow is None else inflow.ramp
    geom = np.array([dx, x_lo, kappa, zeta_b, MPM_CFL, J_TOLERANCE, z_hi, x_hi, ramp])
    drive = np.zeros(ngz)
    gate = 0
    if inflow is not None:  # the node columns with x_i = x_lo + (i - GHOST) dx < gate
        gate = GHOST + math.ceil((inflow.gate - x_lo) / dx - 1e-9)
        drive = np.asarray(inflow.profile((np.arange(ngz) - GHOST + 0.5) * dx), dtype=float)
    conf = np.array([int(periodic), nxper, kinds[0], kinds[1], int(bool(kernel.SYMMETRY)),
                     P2G_CHUNKS, gate, WALL_TRACTIONS.index(wall_traction)],
                    dtype=np.int64)  # fmt: skip
    q = np.zeros((n, 3))
    q[:, 0] = q[:, 1] = 1.0
    F = np.zeros((n, 4))
    F[:, 0] = F[:, 3] = 1.0
    V = np.full(n, sx * sz)
    parts = PlaneParticles(x=np.stack([X.ravel(), Z.ravel()], axis=1), v=np.zeros((n, 2)),
                           C=np.zeros((n, 4)), q=q, J=np.ones(n), F=F, m=V.copy(), V=V)
    grid = PlaneGrid(nodes=np.zeros((P2G_CHUNKS, ngx, ngz, 3)), held=np.zeros((P2G_CHUNKS, ngx, 2)),
                     velocity=np.zeros((ngx, ngz, 2)),
                     cells=np.zeros((ngx, ngz, 2)), geom=geom, conf=conf, walls=walls,
                     wall=np.zeros((ngx, 2)), drive=drive)
    return parts, grid, xi, zeta, dx, (sx, sz), (x_lo, x_hi)


def _threads(points: int, asked: int | None) -> int:
    """The threads of a run: ``asked``, else numba's for PARALLEL_MIN_POINTS material
    points or more and 1 below (the parallel regions would cost more than they share)."""
    import numba

    most = int(numba.get_num_threads())
    if asked is not None:
        return int(check_number("threads", asked, f"[1, {most}]", "", integer=True))
    return most if points >= PARALLEL_MIN_POINTS else 1


def _stretch(F: np.ndarray) -> float:
    """The largest principal stretch over the particles' deformation gradients."""
    a, b, c, d = F[:, 0], F[:, 1], F[:, 2], F[:, 3]
    s = a * a + b * b + c * c + d * d
    det = a * d - b * c
    lam2 = 0.5 * (s + np.sqrt(np.maximum(s * s - 4 * det * det, 0.0)))
    return float(np.sqrt(lam2.max()))


def run_plane(scene: Scene, vals: dict, t_end: float, *, kernel=None, cells: int | None = None,
              reach: tuple[float, float] | None = None, samples: int = DEFAULT_SAMPLES,
              spec_text: str = "", committed: bool = False, threads: int | None = None,
              inflow: Inflow | None = None, wall_traction: str = "sum") -> PlaneRun:  # fmt: skip
    """Integrate a 2-D label scene from rest to ``t_end`` (see the module docstring).

    Parameters
    ----------
    scene, vals : Scene, dict
        The declaration and its checked parameter values.
    t_end : float
        End time (tau0).
    cells : int, optional
        Grid cells across the height H (default 16), PPC x PPC material points each.
    reach : (float, float), optional
        How far the grid extends beyond the label rectangle along x (on each free
        side) and above it (l0); default (2 L, H / 2).
    samples : int
        Output times, evenly spaced over [0, t_end].
    threads : int, optional
        Threads of the parallel loops (default: numba's from PARALLEL_MIN_POINTS
        material points on, else 1).
    inflow : Inflow, optional
        A supply at the upstream end, cut at one of the output times (or never, at
        t_cut >= t_end): the labels taken away then hold NaN from that sample on, the
        area's drift is counted from the cut, and the energy residual is not reported
        (the supply's work is not in the budget).
    wall_traction : str
        How the wall's traction (no slip, or Navier slip) is taken from the material
        points in the first grid cell: ``sum`` each point's shear stress weighted by its
        share of the quadrature (the transfers' own; where points crowd toward the wall
        it holds more than the paste's stress), ``mean`` their mean (the paste's stress
        however they lie); see WALL_TRACTIONS.
    """
    from natmetric.declaration.registry import committed_kernel
    from natmetric.studies.driver import PlaneSetup, forcing_of, integrate_plane

    cells = DEFAULT_CELLS_2D if cells is None else cells
    if not isinstance(cells, int) or not MIN_CELLS_2D <= cells <= MAX_CELLS_2D:
        raise NatmetricInputError(f"cells must be an integer in [{MIN_CELLS_2D}, "
                                  f"{MAX_CELLS_2D}], got {cells!r}", ("cells",))  # fmt: skip
    samples = int(check_number("samples", samples, "[2, 100000]", ""))
    if wall_traction not in WALL_TRACTIONS:
        raise NatmetricInputError(f"wall_traction must be one of {', '.join(WALL_TRACTIONS)}, "
                                  f"got {wall_traction!r}", ("wall_traction",))  # fmt: skip
    H, L = vals[scene.depth], vals[scene.width]
    reach = reach or (2.0 * L, 0.5 * H)
    for k, r in enumerate(reach):
        check_number(("reach_x", "reach_z")[k], r, "> 0", "l0")
    if kernel is None:
        if committed:
            kernel = committed_kernel(scene).module
        else:
            from natmetric.codegen.build import build

            kernel = build(scene, spec_text)
    points = max(1, round(PPC * L / (H / cells))) * PPC * cells
    use = _threads(points, threads)
    times = np.linspace(0.0, t_end, samples + 1)
    cut = _cut_time(kernel, inflow, times, L)
    parts, grid, xi, zeta, dx, _, (x_lo, x_hi) = _particles(
        kernel, scene, vals, cells, reach, inflow, wall_traction=wall_traction)
    p_scene = np.array([vals[n] for n in scene.params], dtype=float)
    forcing, _ = forcing_of(scene, vals)
    nx, nz = len(xi), len(zeta)
    bins = np.arange(x_lo, x_hi + dx, dx)
    keep = {name: np.full((samples + 1, nx, nz), np.nan)
            for name in ("x", "z", "bxx", "bzz", "bxz")}  # fmt: skip
    diag = {name: np.full(samples + 1, np.nan) for name in
            ("kinetic", "elastic", "volumetric", "area", "j_error", "max_stretch",
             "max_speed")}  # fmt: skip
    surface = np.full((samples + 1, len(bins)), np.nan)
    kappa = vals["kappa"]
    free_left = not (kernel.PERIODIC or kernel.SYMMETRY)  # the left side a free surface
    alive = np.arange(nx * nz)  # the label (xi, zeta) of each material point, zeta fastest
    area_cut, now = [math.nan], [parts]  # the area after the cut; the particles running

    def put(name: str, k: int, values: np.ndarray) -> None:
        keep[name][k].flat[alive] = values

    def look(k: int, P) -> None:
        put("x", k, P.x[:, 0])
        put("z", k, P.x[:, 1])
        for f, name in enumerate(("bxx", "bzz", "bxz")):
            put(name, k, P.q[:, f])
        diag["kinetic"][k] = 0.5 * float(np.sum(P.m * (P.v**2).sum(axis=1)))
        diag["elastic"][k] = float(np.sum(P.V * 0.5 * (P.q[:, 0] + P.q[:, 1] - 2.0)))
        diag["volumetric"][k] = float(np.sum(P.V * 0.5 * kappa * (P.J - 1.0) ** 2))
        diag["area"][k] = float(np.sum(P.V * P.J))
        diag["j_error"][k] = float(np.max(np.abs(P.J - 1.0)))
        diag["max_stretch"][k] = _stretch(P.F)
        diag["max_speed"][k] = float(np.sqrt((P.v**2).sum(axis=1).max()))
        surface[k] = free_surface(keep["x"][k], keep["z"][k], bins, dx, left=free_left)

    def cut_supply(P, G):
        """The supply cut: the reservoir's paste upstream of the gate taken away."""
        nonlocal alive
        G.conf[6] = 0
        stays = P.x[:, 0] >= inflow.gate
        alive = alive[stays]
        P = type(P)(*(np.ascontiguousarray(a[stays]) for a in P))
        area_cut[0] = float(np.sum(P.V * P.J))
        now[0] = P
        return P

    setup = PlaneSetup(kernel=kernel, particles=parts, grid=grid, p=p_scene, times=times,
                       forcing=forcing, events={} if cut is None else {cut: cut_supply})
    import numba

    most = numba.get_num_threads()
    numba.set_num_threads(use)
    try:
        traj = integrate_plane(setup, look)
    finally:
        numba.set_num_threads(most)
    unresolved = ""
    if traj.status == UNRESOLVED:
        p, why = traj.report
        at = now[0].x[p]
        unresolved = (f"at t = {traj.t:.6g} tau0, the particle of labels (xi, zeta) = "
                      f"({labels_of(xi, zeta, int(alive[p]))}) at (x, z) = ({at[0]:.4g}, "
                      f"{at[1]:.4g}): {REASONS.get(why, 'unknown')}")  # fmt: skip
    elif traj.status != OK:
        unresolved = f"stopped at t = {traj.t:.6g} tau0: {STATUS[traj.status]}"
    status = STATUS[traj.status]
    lost = not_definite(keep, times, xi, zeta)
    if lost:
        status, unresolved = "not-positive-definite", lost
    elif status == STATUS[OK]:
        tear = torn_apart(keep["x"], keep["z"], times, dx)
        if tear:
            status, unresolved = "torn", tear
    extra = {}
    if inflow is not None:  # the area from the cut on; the supply's work is not counted
        extra["energy_residual"] = None
        k = int(np.sum(np.isfinite(diag["area"]))) - 1
        before = diag["area"][: (k if cut is None else min(k, cut)) + 1]
        drift = float(np.max(np.abs(before / before[0] - 1)))
        if cut is not None and k > cut:
            drift = max(drift, float(np.max(np.abs(diag["area"][cut + 1:k + 1] / area_cut[0]
                                                   - 1))))  # fmt: skip
        extra["area_drift"] = drift
    return PlaneRun(scene=scene, params=dict(vals), status=status, times=times,
                    xi=xi, zeta=zeta, x=keep["x"], z=keep["z"],
                    fields={n: keep[n] for n in ("bxx", "bzz", "bxz")}, surface=surface,
                    bins=bins, kinetic=diag["kinetic"], elastic=diag["elastic"],
                    volumetric=diag["volumetric"], area=diag["area"], j_error=diag["j_error"],
                    max_stretch=diag["max_stretch"], max_speed=diag["max_speed"],
                    budget=traj.budget, cells=cells, dx=dx,
                    steps=traj.steps, wall_seconds=traj.wall_seconds,
                    unresolved=unresolved, wall_traction=wall_traction,
                    extra=extra)  # fmt: skip


def _cut_time(kernel, inflow: Inflow | None, times: np.ndarray, length: float) -> int | None:
    """The output time at which ``inflow`` is cut (None: no supply, or not cut before the
    end), or a clear error for a supply the scene or its times cannot hold."""
    if inflow is None:
        return None
    if kernel.PERIODIC or kernel.SYMMETRY:
        raise NatmetricInputError("a supply needs a free upstream end (not a periodic scene "
                                  "or a plane of symmetry)", ("inflow",))  # fmt: skip
    check_number("gate", inflow.gate, f"(0, {length:g})", "l0")
    check_number("t_cut", inflow.t_cut, "> 0", "tau0")
    check_number("ramp", inflow.ramp, f"[0, {inflow.t_cut:g}]", "tau0", why="by t_cut")
    if inflow.t_cut >= times[-1]:
        return None
    k = int(np.argmin(np.abs(times - inflow.t_cut)))
    if abs(times[k] - inflow.t_cut) > 1e-9 * times[-1]:
        step = times[1] - times[0]
        raise NatmetricInputError(f"t_cut = {inflow.t_cut:g} must be one of the output times "
                                  f"(multiples of t_end/samples = {step:g})", ("t_cut",))
    return k


def not_definite(fields: dict, times: np.ndarray, xi: np.ndarray, zeta: np.ndarray) -> str:
    """Where the natural left tensor b of the samples ``fields`` (bxx, bzz, bxz [time, xi,
    zeta]; NaN where not reached) first stops being positive definite, or "": the state
    has left the natural metrics (a declared family's range), as in 1-D."""
    bxx, bzz, bxz = fields["bxx"], fields["bzz"], fields["bxz"]
    with np.errstate(invalid="ignore"):
        bad = (bxx <= 0) | (bxx * bzz - bxz * bxz <= 0)
    if not bad.any():
        return ""
    k, i, j = np.argwhere(bad)[0]
    return (f"the natural left tensor b is not positive definite at t = {times[k]:.4g} "
            f"tau0, labels (xi, zeta) = ({xi[i]:.4g}, {zeta[j]:.4g}): the state left the "
            "natural metrics")  # fmt: skip


def pieces(x: np.ndarray, z: np.ndarray, cell: float) -> np.ndarray:
    """The piece of the paste each material point at (x, z) (any shape) belongs to, 0 for
    the largest: the grid cells of width ``cell`` that hold a point, joined where they lie
    within two cells of each other (the cells around each, dilated by one, touching at a
    side or a corner), so that paste stretched until some cells hold no point, whose
    points still share grid nodes through their quadratic B-splines, stays one piece;
    more than one once a gap of three cells or more has opened, across which the pieces
    share no node and move apart."""
    from scipy import ndimage

    px, pz = np.ravel(x), np.ravel(z)
    i = np.floor((px - px.min()) / cell).astype(int) + 1  # a margin for the dilation
    j = np.floor((pz - pz.min()) / cell).astype(int) + 1
    occupied = np.zeros((i.max() + 2, j.max() + 2), dtype=bool)
    occupied[i, j] = True
    near = ndimage.binary_dilation(occupied, structure=np.ones((3, 3), dtype=bool))
    labels, _ = ndimage.label(near, structure=np.ones((3, 3), dtype=int))
    piece = labels[i, j]
    order = np.argsort(np.bincount(piece))[::-1]  # largest first
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    return rank[piece].reshape(np.shape(x))


def torn_apart(x: np.ndarray, z: np.ndarray, times: np.ndarray, cell: float) -> str:
    """Where the paste of the samples x, z [time, xi, zeta] (NaN where not reached, or
    where a supply's cut took the label away) first came apart into pieces
    (:func:`pieces`), or "": a neck stretched thinner than the grid resolves, which the
    material point method no longer holds together (the pieces share no grid node and
    move apart), so that what follows is not the continuum's."""
    for k in range(len(times)):
        there = np.isfinite(x[k]) & np.isfinite(z[k])
        if not there.any():
            break
        piece = pieces(x[k][there], z[k][there], cell)
        off = piece > 0
        if off.any():
            xs = x[k][there][off]
            return (f"the paste came apart at t = {times[k]:.4g} tau0 into {piece.max() + 1} "
                    f"pieces, {off.mean():.2%} of its material points off the largest, "
                    f"between x = {xs.min():.4g} and {xs.max():.4g}: a gap of three grid cells "
                    "or more, across which the pieces share no grid node (refine, or the "
                    "flow stretches the paste apart)")  # fmt: skip
    return ""


def labels_of(xi: np.ndarray, zeta: np.ndarray, p: int) -> str:
    """The labels of particle ``p`` (particles are numbered with zeta fastest)."""
    i, j = divmod(p, len(zeta))
    return f"{xi[i]:.4g}, {zeta[j]:.4g}"


def top_edge(x: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The free surface as material points: the label rectangle's top row zeta = H, each
    point's x and its edge (its z plus half its distance to the point below it, so the
    layer's own vertical spacing, however it has thinned); ``x``, ``z`` [xi, zeta]."""
    top = z[:, -1] + 0.5 * (z[:, -1] - z[:, -2]) if z.shape[1] > 1 else z[:, -1]
    return x[:, -1], top


def _highest(px: np.ndarray, pz: np.ndarray, bins: np.ndarray, width: float) -> np.ndarray:
    """The highest of the points (px, pz) in each bin (-inf where there is none)."""
    ok = np.isfinite(px) & np.isfinite(pz)  # a label a supply's cut took away: NaN
    px, pz = px[ok], pz[ok]
    idx = np.floor((px - bins[0]) / width).astype(int)
    ok = (idx >= 0) & (idx < len(bins))
    h = np.full(len(bins), -np.inf)
    np.maximum.at(h, idx[ok], pz[ok])
    return h


def _bridged(h: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """``h`` with its empty bins (-inf) between filled ones interpolated, -inf beyond."""
    filled = np.isfinite(h)
    if not filled.any():
        return h
    first, last = np.flatnonzero(filled)[[0, -1]]
    out = h.copy()
    out[first:last + 1] = np.interp(centres[first:last + 1], centres[filled], h[filled])
    return out


def free_surface(x: np.ndarray, z: np.ndarray, bins: np.ndarray, width: float, *,
                 left: bool = False) -> np.ndarray:  # fmt: skip
    """h at the centres of the bins (their left edges, ``width`` wide: one grid cell): the
    highest of the free-surface points in each bin, the top row's edges (:func:`top_edge`)
    and the right side's (xi = L, each point plus half its distance to its neighbour
    inside; with ``left``, the left side's xi = 0 too, where it is a free surface and
    not a plane of symmetry or a periodic seam), a bin without one interpolated between
    its neighbours; 0 beyond the ends.  The top row (without its corners on the free
    sides) is bridged first and the sides raise it only: a face folded under the deposit
    (the foot of a slumped block, its corner) does not pull the surface down to itself,
    and the face of a tail sheared down the slope (the top running ahead of the paste at
    the wall) gives the surface over it; where a supply's cut took labels away (NaN),
    the left side is each row's first label still there.  No bin of the surface lies
    below its highest material point (a top-row label folded under the paste does not
    pull it down)."""
    centres = bins + 0.5 * width
    if x.shape[0] == 1:  # one label column: its top alone
        h = _bridged(_highest(*top_edge(x, z), bins, width), centres)
        return np.where(np.isfinite(h), h, 0.0)
    first = 1 if left else 0
    h = _bridged(_highest(*top_edge(x[first:-1], z[first:-1]), bins, width), centres)
    rows = np.arange(x.shape[1])
    last = np.full(x.shape[1], x.shape[0] - 1)
    # the left side: each row's first label still there (a supply's cut takes labels away)
    ends = [(last, last - 1)]
    if left:
        alive = np.argmax(np.isfinite(x), axis=0)
        ends.append((alive, np.minimum(alive + 1, x.shape[0] - 1)))
    for side, inner in ends:
        sx = x[side, rows] + 0.5 * (x[side, rows] - x[inner, rows])
        top = side[-1]  # the corner: its edge
        sz = np.append(z[side[:-1], rows[:-1]], top_edge(x[[top]], z[[top]])[1])
        h = np.maximum(h, _highest(sx, sz, bins, width))
    # no lower than the highest material point of a bin: a top-row label folded under the
    # paste (a front overturned and overrun) does not pull the surface down to itself
    h = np.where(np.isfinite(h), np.maximum(h, _highest(np.ravel(x), np.ravel(z), bins, width)),
                 h)  # fmt: skip
    h = _bridged(h, centres)
    return np.where(np.isfinite(h), h, 0.0)
