"""The shallow-layer (lubrication) theory of the 2-D model's flows over a wall: the
reference its slumps and inclines are compared with.

A layer of thickness h(x, t), long against its depth and slow, carries at each x the
steady simple shear of a uniform layer under the local driving G = rho (G_x - G_z h_x):
the shear stress falls linearly from the wall, tau = |G| (h - z); the paste shears at
the model's own steady rate r(tau) (natmetric.studies.plane.steady_shear_rate) where
tau > tau_Y and rides as a plug above; and it slips at the wall by the Navier condition
U = lambda dU/dz.  Its flux

    q = sgn(G) [h lambda r(tau_w) + G^-2 int_{tau_Y}^{tau_w} s r(s) ds],  tau_w = |G| h,

moves h by h_t + q_x = 0: the long-wave theory of yield-stress layers (Liu & Mei 1989,
J. Fluid Mech. 207, 505; Balmforth, Craster, Rust & Sassi 2006, J. Non-Newtonian Fluid
Mech. 139, 103, for Bingham and Herschel-Bulkley pastes without slip).  It has no
longitudinal stress and no memory: paste is at rest wherever tau_w <= tau_Y, so that a
layer on an incline stops at H_f = tau_Y / (rho G_x) far from its ends, and a block on a
horizontal wall at h^2 = 2 (tau_Y / rho g)(x_f - |x|).

:func:`spread` integrates it by finite volumes (the flux at each cell face from the
faces' mean thickness and slope; explicit steps within the diffusive and advective
bounds), and carries material points of the surface, which ride at the plug's speed
U_s = sgn(G) [lambda r(tau_w) + |G|^-1 int_{tau_Y}^{tau_w} r(s) ds].
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import NON_FINITE, OK, STATUS, UNRESOLVED
from natmetric.params import check_number
from natmetric.studies.plane import shear_yield_stress, steady_shear_rate

#: the largest wall stress (S) the theory is carried to: the steady rate grows without
#: bound as the stress nears S, where the model's flow runs away
STRESS_LIMIT = 0.95
#: the flow curve's table: points between tau_Y and STRESS_LIMIT
TABLE_POINTS = 20001
#: the explicit step's fraction of its diffusive and advective bounds
STEP_FRACTION = 0.2


@dataclass(frozen=True)
class ShallowLayer:
    """The shallow-layer flux of the 2-D model (see the module docstring): ``g_x`` and
    ``g_z`` the body force rho G along and normal to the wall (S/l0, g_z >= 0 pressing
    the paste onto it), ``yield_`` = sigma_Y/S, ``slip`` the Navier slip length (l0)."""

    g_x: float
    g_z: float
    yield_: float
    slip: float = 0.0

    def __post_init__(self) -> None:
        check_number("g_x", self.g_x, "[-10, 10]", "S/l0")
        check_number("g_z", self.g_z, "[0, 10]", "S/l0")
        check_number("yield", self.yield_, "(0, 1)", "sigma_Y/S")
        check_number("slip", self.slip, "[0, 10]", "l0")

    @cached_property
    def yield_stress(self) -> float:
        """tau_Y / S, the shear stress of steady shear's arrest."""
        return shear_yield_stress(self.yield_)

    @cached_property
    def _table(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(tau, r(tau), int_{tau_Y}^tau s r(s) ds, int_{tau_Y}^tau r(s) ds) on
        [tau_Y, STRESS_LIMIT] (the trapezoid rule on TABLE_POINTS points, crowded
        quadratically toward tau_Y, where a layer near arrest samples them)."""
        u = np.linspace(0.0, 1.0, TABLE_POINTS)
        s = self.yield_stress + (STRESS_LIMIT - self.yield_stress) * u * u
        r = steady_shear_rate(s, self.yield_)
        ds = np.diff(s)

        def integral(f: np.ndarray) -> np.ndarray:
            return np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * ds)])

        return s, r, integral(s * r), integral(r)

    def flux(self, h: np.ndarray | float,
             drive: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
        """(the flux q (l0^2/tau0), the surface's speed U_s (l0/tau0)) of a layer of
        thickness ``h`` under the driving ``drive`` = G_x - G_z h_x (S/l0), elementwise;
        wall stresses |G| h beyond STRESS_LIMIT are the caller's to refuse
        (:func:`spread` does)."""
        s, r, first, zeroth = self._table
        h, drive = np.asarray(h, dtype=float), np.asarray(drive, dtype=float)
        a = np.maximum(np.abs(drive), 1e-150)  # a * a > 0
        tau = np.minimum(a * h, STRESS_LIMIT)
        rate = np.interp(tau, s, r, left=0.0)
        q = h * self.slip * rate + np.interp(tau, s, first, left=0.0) / (a * a)
        surface = self.slip * rate + np.interp(tau, s, zeroth, left=0.0) / a
        sign = np.sign(drive)
        return sign * q, sign * surface


    def profile(self, h: float, z: np.ndarray) -> np.ndarray:
        """The velocity u(z) (l0/tau0) of the steady uniform layer of thickness ``h``
        under G_x at the heights ``z`` (clipped to [0, h]): the slip's lambda r(tau_w),
        then the shear of r(G_x (h - z')) integrated up from the wall,
        (I(tau_w) - I(tau(z))) / G_x with I(tau) = int_{tau_Y}^{tau} r(s) ds, and a plug
        above the yield height; at z = h it is U_s of :meth:`flux`."""
        s, r, _, zeroth = self._table
        a = max(abs(self.g_x), 1e-150)
        tau_w = min(a * h, STRESS_LIMIT)
        tau = a * (h - np.clip(np.asarray(z, dtype=float), 0.0, h))
        shear = np.interp(tau_w, s, zeroth, left=0.0) - np.interp(tau, s, zeroth, left=0.0)
        return np.sign(self.g_x) * (self.slip * np.interp(tau_w, s, r, left=0.0) + shear / a)


@dataclass
class ShallowRun:
    """A shallow layer's history: ``x`` [m] the cell centres, ``h`` [k, m] the thickness
    and ``tracers`` [k, n] the surface points' positions at ``times`` [k], of which the
    first ``reached`` were reached; how it ended (``ok``, ``non-finite``, or
    ``unresolved`` with when, where and why), its largest wall stress, and the
    relative change of its area over the samples reached."""

    x: np.ndarray
    times: np.ndarray
    h: np.ndarray
    tracers: np.ndarray
    status: str = STATUS[OK]
    unresolved: dict | None = None
    max_wall_stress: float = 0.0
    area_drift: float = 0.0
    reached: int = 0

    def mean_between(self, k: int, a: float, b: float, points: int = 400) -> float:
        """The mean thickness over a <= x <= b at sample ``k`` (linear between cells)."""
        if not self.x[0] <= a <= b <= self.x[-1]:
            raise NatmetricInputError(f"mean_between: need x[0] <= a <= b <= x[-1], got a = "
                                      f"{a:g}, b = {b:g}", ("a", "b"))  # fmt: skip
        xs = np.linspace(a, b, points)
        return float(np.mean(np.interp(xs, self.x, self.h[k])))


def _checked(x, h0, times, tracers) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`spread`'s arguments as arrays, or a clear error naming the one at fault."""
    x, h = np.asarray(x, dtype=float), np.array(h0, dtype=float)
    times, points = np.asarray(times, dtype=float), np.array(tracers, dtype=float).ravel()
    if x.ndim != 1 or x.size < 3 or h.shape != x.shape:
        raise NatmetricInputError("x and h0 must be one-dimensional, of the same length "
                                  "(3 or more cells)", ("x", "h0"))  # fmt: skip
    dx = x[1] - x[0]
    if not dx > 0 or not np.allclose(np.diff(x), dx, rtol=1e-9, atol=0):
        raise NatmetricInputError("x must be evenly spaced and increasing", ("x",))
    if not np.all(np.isfinite(h)) or h.min() < 0 or not h.max() > 0:
        raise NatmetricInputError("h0 must be finite and >= 0, and > 0 somewhere", ("h0",))
    if h[0] > 0 or h[-1] > 0:
        raise NatmetricInputError("h0 must leave the end cells dry (room to spread)", ("h0",))
    if times.ndim != 1 or times.size == 0 or not np.all(np.diff(times) > 0) \
            or not times[0] > 0 or not np.isfinite(times[-1]):  # fmt: skip
        raise NatmetricInputError("times must be finite, increasing and > 0", ("times",))
    if points.size and not np.all((points >= x[0]) & (points <= x[-1])):
        raise NatmetricInputError("tracers must lie on the grid, x[0] <= x <= x[-1]",
                                  ("tracers",))  # fmt: skip
    return x, h, times, points


def _linearised(layer: ShallowLayer, hf: np.ndarray, drive: np.ndarray, eps: float
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """(q, the surface's speed, dq/dh, the diffusivity rho G_z |dq/dG|) at the faces, the
    derivatives by forward differences."""
    q, surface = layer.flux(hf, drive)
    dq_dh = np.abs(layer.flux(hf * (1 + eps) + eps, drive)[0] - q) / (hf * eps + eps)
    nudge = np.where(drive >= 0, eps, -eps)
    return q, surface, dq_dh, layer.g_z * np.abs(layer.flux(hf, drive + nudge)[0] - q) / eps


def spread(layer: ShallowLayer, x: np.ndarray, h0: np.ndarray, times: np.ndarray,
           tracers: tuple[float, ...] = ()) -> ShallowRun:  # fmt: skip
    """Integrate h_t + q_x = 0 from ``h0`` on the uniform cell centres ``x`` (no flux
    through the ends), sampled at ``times`` (increasing, > 0), carrying the surface
    points that start at ``tracers``.

    The flux at a face takes the face's slope and the mean thickness of its cells, or
    the upwind cell's where the cell Peclet number (dq/dh) dx / (rho G_z |dq/dG|) of
    the upwind cell passes 2 (the hybrid scheme: centred where diffusion holds it,
    upwind where advection along the wall dominates, as without normal gravity); it
    is stepped explicitly within the diffusive bound dx^2 / (rho G_z |dq/dG|) and the
    advective dx / (dq/dh).
    The run stops as ``unresolved`` (saying when, where and why) where a wall stress
    passes STRESS_LIMIT (the shallow, slow flow no longer holds), where the thickness
    falls below zero, or where paste reaches an end cell (give it more room); as
    ``non-finite`` on a NaN."""
    x, h, times, points = _checked(x, h0, times, tracers)
    dx = float(x[1] - x[0])
    centres = 0.5 * (x[1:] + x[:-1])
    area, floor = float(h.sum() * dx), -1e-12 * float(h.max())
    run = ShallowRun(x=x, times=times, h=np.full((times.size, x.size), np.nan),
                     tracers=np.full((times.size, points.size), np.nan))  # fmt: skip
    t, k, eps = 0.0, 0, 1e-6

    def stop(status: int, j: int, why: str) -> None:
        run.status = STATUS[status]
        run.unresolved = {"time": t, "x": float(x[j]), "why": why}

    while k < times.size:
        drive = layer.g_x - layer.g_z * np.diff(h) / dx
        up = np.where(drive >= 0, h[:-1], h[1:])
        q, surface, dq_dh, diffusion = _linearised(layer, up, drive, eps)
        centred = dq_dh * dx <= 2 * diffusion  # the cell Peclet number at most 2
        if centred.any():  # the hybrid scheme: upwind only where advection dominates
            hf = np.where(centred, 0.5 * (h[1:] + h[:-1]), up)
            q, surface, dq_dh, diffusion = _linearised(layer, hf, drive, eps)
        else:
            hf = up
        stress = np.abs(drive) * hf
        run.max_wall_stress = max(run.max_wall_stress, float(stress.max()))
        if stress.max() > STRESS_LIMIT:
            stop(UNRESOLVED, int(np.argmax(stress)), f"the wall stress |G| h passed "
                 f"{STRESS_LIMIT} S (the shallow, slow flow no longer holds)")  # fmt: skip
            break
        dt = STEP_FRACTION * min(dx * dx / max(float(diffusion.max()), 1e-300),
                                 dx / max(float(dq_dh.max()), 1e-300))  # fmt: skip
        dt = min(dt, times[k] - t)
        if points.size:
            points = points + dt * np.interp(points, centres, surface)
        h[1:-1] -= dt * np.diff(q) / dx
        h[0] -= dt * q[0] / dx
        h[-1] += dt * q[-1] / dx
        t += dt
        if not (np.all(np.isfinite(h)) and np.all(np.isfinite(points))):
            stop(NON_FINITE, int(np.argmin(np.isfinite(h))), "a thickness or a surface "
                 "point became non-finite")  # fmt: skip
            break
        if h.min() < floor:
            stop(UNRESOLVED, int(np.argmin(h)), "the thickness fell below zero")
            break
        if h[0] > 0 or h[-1] > 0:
            stop(UNRESOLVED, 0 if h[0] > 0 else x.size - 1, "the paste reached an end "
                 "of the grid (give it more room)")  # fmt: skip
            break
        if t >= times[k] * (1 - 1e-12):
            t = float(times[k])
            run.h[k], run.tracers[k] = h, points
            k += 1
    run.reached = k
    if k:  # over the samples reached: a failed step's thickness is not the run's
        run.area_drift = abs(float(run.h[k - 1].sum() * dx) / area - 1)
    return run


def rectangle(length: float, h: float, cell: float, ahead: float,
              behind: float | None = None) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """(cell centres, thickness) of a layer 0 <= x <= ``length`` of thickness ``h`` on
    cells of width ``cell``, extending ``ahead`` beyond its downslope end and ``behind``
    (default 4 ``h``) behind it: each end ramped over one thickness, centred on the end,
    so that it keeps the rectangle's area (the theory cannot hold a vertical end)."""
    behind = 4 * h if behind is None else behind
    x = np.arange(-behind, length + ahead, cell) + 0.5 * cell
    ramp = np.minimum((x + 0.5 * h) / h, (length + 0.5 * h - x) / h)
    return x, h * np.clip(ramp, 0.0, 1.0)

