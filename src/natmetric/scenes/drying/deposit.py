"""A deposit on an incline, the memory it keeps along x, and where it cracks as it dries.

A release (the dambreak on a slope: Balmforth, Craster, Rust & Sassi 2006, J.
Non-Newtonian Fluid Mech. 139, 103; Hogg & Matson 2009, J. Non-Newtonian Fluid Mech.
158, 101): a block of paste H0 thick and L0 long, at rest on an incline, is released at
t = 0, flows, spreads and freezes.  :func:`release` integrates it as the registered
``incline`` scene (its declaration, on the 2-D label space, through
natmetric.studies.plane.run_plane) and reports the deposit as functions of x
(:class:`Deposit`), on bins of one grid cell along the wall:

* the frozen thickness h(x): the free surface (natmetric.studies.plane.free_surface, the
  top of the paste with both its ends' faces);
* the residual alpha = -log b_zz, at the wall (the first grid cell's points) and its
  largest over the depth (the mean of each cell's points; the paper's max_zeta alpha of
  Fig. A2);
* the residual normal stress difference N = (sigma_xx - sigma_zz)/S = b_xx - b_zz at the
  wall (N1 in 3-D terms), and the residual tension: the largest in-plane principal
  tension over the depth once the column is brought to rest
  (natmetric.scenes.drying.flow.rest_state, the paper's switch-off), in S.

Beside it, the same block by the shallow-layer theory of the model
(natmetric.studies.lubrication: Balmforth et al.'s theory with this model's flow curve
and Navier slip; well below S that flow curve is Bingham's, r = s - sigma_Y), and the
uniform layer of thickness H0 stopped by switching gravity off at the same forcing
rho G_x H0 (the registered ``slope`` column, the paper's history), with the paper's fit
(*r) of its residual alpha.

:func:`dry_deposit` dries the deposit x by x: the column of b at each x is dried as a
layer by natmetric.scenes.drying.flow.dry (the drying stage of ``natmetric crack``),
the 2-D state embedded in 3-D with b_yy = 1 (the plane flow leaves y untouched) and the
deposit taken as locally uniform (it is long against its depth); the crack's normal and
onset there, and which part cracks first.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from natmetric.errors import NatmetricInputError
from natmetric.params import check_number
from natmetric.scenes.drying.flow import DryingCase, dry, in_plane, principal, rest_state
from natmetric.studies.plane import shear_yield_stress

#: a deposit is frozen when its front moved by less than this fraction of its travel
#: over the last tenth of the run
FROZEN = 0.01
#: where h > EDGE H0 the deposit is there (its tail and front, both runs alike)
EDGE = 0.01
#: the shallow-layer theory's cells, a fraction of H0 (the incline's H0/8 moved its
#: layers by 2e-5 H_f when halved)
THEORY_CELL = 1 / 16
#: the wall's quadrature beyond which a deposit's thickness is the grid's (:meth:`Deposit.wall`)
CROWDED = 1.1
#: the bins (of one grid cell) over which each bin's fields are averaged
SPAN = 3
#: columns dried at most (every k-th bin beyond)
MAX_DRIED = 60


@dataclass
class Deposit:
    """A release run to its deposit: how it ended, its fields along x and the references.

    ``x`` [m] the bins' centres (l0); ``thickness``, ``alpha_wall``, ``alpha_max``,
    ``tension_wall`` (N at the wall) and ``tension`` (the largest in-plane tension at
    rest) [m], NaN where there is no paste; ``theory`` [m] the shallow-layer theory's
    thickness at the same time; ``switch_off`` the uniform layer's residual state
    (:func:`switch_off`); ``regime`` frozen, moving (its front still advancing: not a
    deposit yet) or the run's failure."""

    run: object
    h0: float
    length: float
    yield_: float
    g_x: float
    x: np.ndarray
    thickness: np.ndarray
    alpha_wall: np.ndarray
    alpha_max: np.ndarray
    tension_wall: np.ndarray
    tension: np.ndarray
    theory: np.ndarray
    theory_status: str
    fronts: np.ndarray
    switch_off: dict
    regime: str
    columns: dict = field(default_factory=dict, repr=False)
    #: how it was made: release, or supply-cut (then ``far_field``: the layer far from
    #: its ends against the uniform layer, before the cut and frozen; see :func:`supply_cut`)
    history: str = "release"
    far_field: dict = field(default_factory=dict)
    #: [m] how much of its stress the paste at the wall hands the solver's wall, 1 where
    #: its material points fill the first grid cell evenly (:func:`wall_share`); see
    #: :meth:`wall`
    wall_quadrature: np.ndarray | None = None

    @property
    def extent(self) -> tuple[float, float]:
        """(tail, front): where the deposit is thicker than EDGE H0."""
        return _extent(self.x, self.thickness, EDGE * self.h0)

    def comparison(self) -> dict:
        """The deposit against the shallow-layer theory at the same time: its ends, the
        runout x_f (the front, from the block's upslope end) and the distance the front
        travelled, h_max, the profile's L1 difference over the theory's area, and how far
        the area under the surface is from the paste's (the surface's own error)."""
        tail, front = self.extent
        t_tail, t_front = _extent(self.x, self.theory, EDGE * self.h0)
        dx = float(self.x[1] - self.x[0])
        h = np.nan_to_num(self.thickness)
        area = float(np.sum(self.theory) * dx)
        return {"tail": tail, "front": front, "tail_theory": t_tail, "front_theory": t_front,
                "runout_error": front / t_front - 1,
                "travel_error": float(np.float64(front - self.length)
                                      / np.float64(t_front - self.length) - 1)
                if t_front != self.length else math.nan,
                "height": float(h.max()), "height_theory": float(self.theory.max()),
                "height_error": float(h.max() / self.theory.max() - 1),
                "profile_error": float(np.sum(np.abs(h - self.theory)) * dx / area),
                "surface_area_error": float(np.sum(h) * dx / (self.h0 * self.length) - 1)}

    def memory(self) -> dict:
        """The deposit's memory in numbers: the residual alpha (wall, and largest over the
        depth) and the residual tensions, their means and ranges over the deposit
        (thicker than EDGE H0), against the uniform layer's after the switch-off."""
        inside = np.nan_to_num(self.thickness) > EDGE * self.h0
        out = {}
        for name in ("alpha_wall", "alpha_max", "tension_wall", "tension"):
            v = getattr(self, name)[inside]
            v = v[np.isfinite(v)]
            out[name] = {"mean": float(v.mean()), "min": float(v.min()),
                         "max": float(v.max())} if v.size else None  # fmt: skip
        out["extensional_alpha"] = extensional_alpha(self.yield_)
        off = self.switch_off.get("alpha_max")
        if out["alpha_max"]:
            out["alpha_max_over_extensional"] = out["alpha_max"]["mean"] / out["extensional_alpha"]
            if off:
                out["alpha_max_over_switch_off"] = out["alpha_max"]["mean"] / off
        return out

    def wall(self) -> dict:
        """Where the material points crowd the solver's wall.  Its default traction (the
        points' sum, natmetric.studies.plane.WALL_TRACTIONS) is the first grid cell's
        points' shear stress weighted by :func:`wall_share`; where the points crowd into
        that cell (a front that stops on the wall or rolls over it lays its paste there),
        the weights sum to ``wall_quadrature`` > 1, and paste at its yield stress holds a
        layer that much thicker than H_f = tau_Y/(rho G_x): the frozen thickness there is
        the grid's, not the model's.  The wall's mean traction divides by that sum, and
        the wall then takes the paste's own stress, crowded or not.  The mean and largest
        quadrature over the deposit (thicker than EDGE H0), and the fraction of it beyond
        CROWDED, in how many patches
        (runs of bins, gaps of fewer than SPAN bins joined), from where to where."""
        if self.wall_quadrature is None:
            return {}
        inside = np.nan_to_num(self.thickness) > EDGE * self.h0
        q = self.wall_quadrature[inside]
        x = self.x[inside]
        ok = np.isfinite(q)
        if not ok.any():
            return {}
        crowded = ok & (q > CROWDED)
        at = np.flatnonzero(crowded)  # patches: crowded bins less than SPAN apart joined
        starts = int(1 + np.count_nonzero(np.diff(at) > SPAN)) if at.size else 0
        return {"quadrature_mean": float(q[ok].mean()), "quadrature_max": float(q[ok].max()),
                "crowded": CROWDED, "crowded_fraction": float(crowded.sum() / ok.sum()),
                "crowded_patches": starts,
                "crowded_from": float(x[at[0]]) if at.size else None,
                "crowded_to": float(x[at[-1]]) if at.size else None}  # fmt: skip

    def to_dataset(self, cracks: DepositCracks | None = None):
        """The deposit as a CF-1.10 xarray Dataset on x: its fields, the theory's
        thickness and, with ``cracks``, the crack normal and onset of each dried x (on
        their own coordinate x_dried); the summary's numbers as results."""
        import xarray as xr

        from natmetric.studies.dataset import finish, info, provenance, results

        names = ("thickness", "theory", "alpha_wall", "alpha_max", "tension_wall", "tension",
                 "wall_quadrature")
        data = {name: ("x", np.asarray(getattr(self, name), dtype=float), info(name, INFO))
                for name in names if (name != "theory" or self.history == "release")
                and getattr(self, name) is not None}  # fmt: skip
        coords = {"x": ("x", self.x, info("x", INFO))}
        summary = self.summary()
        if cracks is not None:
            rows = cracks.rows()
            coords["x_dried"] = ("x_dried", cracks.x, info("x_dried", INFO))
            data["t_onset"] = ("x_dried", [np.nan if r["t_onset"] is None else r["t_onset"]
                                           for r in rows], info("t_onset", INFO))  # fmt: skip
            data["crack_normal"] = ("x_dried", [r["crack_normal"] or "none" for r in rows],
                                    {"long_name": "crack normal: x (across the flow), y, "
                                                  "isotropic or an angle from x"})  # fmt: skip
            summary["cracks"] = cracks.summary()
            summary["cracks"].pop("crack_normals")
        # "history" is CF's record of processing: the deposit's own is deposit_history
        attrs, scalars = results({k: v for k, v in summary.items()
                                  if k not in ("run", "unresolved", "history")}, INFO)  # fmt: skip
        ds = xr.Dataset({**data, **scalars}, coords=coords,
                        attrs={**provenance("deposit", dict(self.run.params)), **attrs,
                               "deposit_history": summary["history"],
                               "wall_traction": self.run.wall_traction})  # fmt: skip
        return finish(ds)

    def summary(self) -> dict:
        """The JSON object of ``natmetric deposit --json``."""
        from natmetric.numerics.windows import finite_or_none

        def clean(v):
            if isinstance(v, dict):
                return {k: clean(w) for k, w in v.items()}
            if isinstance(v, list):
                return [clean(w) for w in v]
            return finite_or_none(v) if isinstance(v, float) else v

        k = self.run.reached - 1
        run = self.run.summary()
        if self.history == "release":
            reference = {"lubrication": {"status": self.theory_status, **self.comparison()}}
        else:
            reference = {"far_field": self.far_field}
        return clean({"history": self.history, "status": run["status"], "regime": self.regime,
                      "unresolved": run["unresolved"], "t_reached": run["t_reached"],
                      "yield_thickness": shear_yield_stress(self.yield_) / self.g_x,
                      "forcing_ratio": self.g_x * self.h0 / self.yield_,
                      "final_speed": float(self.run.max_speed[k]),
                      "front_creep": _creep(self.fronts, self.run.times, self.length),
                      **reference,
                      "memory": self.memory(), "wall": self.wall(),
                      "switch_off": self.switch_off,
                      "run": {n: run[n] for n in ("cells", "particles", "steps", "area_drift",
                                                  "max_j_error", "energy_residual",
                                                  "wall_seconds", "wall_traction")}})  # fmt: skip


def extensional_alpha(yield_: float) -> float:
    """The alpha of paste stretched to its yield in extension: b = diag(e^alpha, e^-alpha)
    reaches Eps = 2 cosh(alpha) - 2 = Y^2 at alpha = 2 asinh(Y/2), about Y (its tension
    N = 2 sinh(alpha) = Y sqrt(4 + Y^2), natmetric.studies.plane.shear_yield_under_tension).
    A stretch that stops leaves at most this much: the memory of a deposit that spread,
    against the Y^2 of a sheared layer stopped by the switch-off (*r)."""
    return 2.0 * math.asinh(0.5 * yield_)


def _extent(x: np.ndarray, h: np.ndarray, edge: float) -> tuple[float, float]:
    """(first, last) x where h > edge (NaN, NaN where nowhere)."""
    where = np.flatnonzero(np.nan_to_num(h) > edge)
    if not where.size:
        return math.nan, math.nan
    return float(x[where[0]]), float(x[where[-1]])


def _creep(fronts: np.ndarray, times: np.ndarray, length: float) -> float:
    """How far the front moved over the last tenth of the run (from the first sample at
    or after 0.9 t_end), over its travel; NaN (not known: not frozen) with fewer than
    three samples or none in that tenth before the last."""
    n = len(fronts)
    j = int(np.searchsorted(times[:n], 0.9 * times[n - 1])) if n else 0
    if n < 3 or j >= n - 1:
        return math.nan
    travel = fronts[-1] - length
    return float((fronts[-1] - fronts[j]) / travel) if travel > 0 else 0.0


def along_x(x: np.ndarray, z: np.ndarray, b: tuple, edges: np.ndarray, cell: float,
            area: float) -> dict:  # fmt: skip
    """The deposit's fields on the bins ``edges`` of x (see the module docstring) from its
    material points at x, z with b = (b_xx, b_zz, b_xz) (any shape), each point holding
    ``area`` of paste; ``cell`` the grid cell, the height of the rows over which b is
    averaged, each bin's with its neighbours' (SPAN bins).  Also ``area``: the paste's
    area over each bin's width (a thickness that keeps the area), and ``rows`` [bin, row,
    3] the mean b in each (bin, row) cell and ``z`` [row] the rows' mid-heights, for the
    drying."""
    px, pz = np.ravel(x), np.ravel(z)
    bxx, bzz, bxz = (np.ravel(f) for f in b)
    m, rows = len(edges) - 1, max(1, math.ceil(float(pz.max()) / cell) + 1)
    i = np.clip(np.floor((px - edges[0]) / (edges[1] - edges[0])).astype(int), 0, m - 1)
    j = np.clip(np.floor(np.maximum(pz, 0.0) / cell).astype(int), 0, rows - 1)
    ones = np.ones(px.size)
    count = _binned((m, rows), (i, j), ones)
    mean = np.full((m, rows, 3), np.nan)
    for c, f in enumerate((bxx, bzz, bxz)):
        with np.errstate(invalid="ignore"):
            mean[:, :, c] = _binned((m, rows), (i, j), f) / count
    alpha = -np.log(mean[:, :, 1])
    per_bin = count.sum(axis=1) / SPAN
    some = per_bin > 0
    nan = np.full(m, np.nan)
    alpha_max, tension = nan.copy(), nan.copy()
    for k in np.flatnonzero(some):
        filled = count[k] > 0
        alpha_max[k] = float(np.max(alpha[k][filled]))
        tension[k] = float(np.max(principal(*in_plane(rest_state(embedded(mean[k][filled]))))[0]))
    wall = count[:, 0] > 0
    alpha_wall = np.where(wall, alpha[:, 0], np.nan)
    tension_wall = np.where(wall, mean[:, 0, 0] - mean[:, 0, 1], np.nan)
    share = wall_share(pz, cell)
    quadrature = (_binned((m, 1), (i, np.zeros_like(i)), share)[:, 0] * area
                  / (SPAN * (edges[1] - edges[0]) * cell))  # fmt: skip
    return {"area": per_bin * area / (edges[1] - edges[0]), "alpha_wall": alpha_wall,
            "alpha_max": alpha_max, "tension_wall": tension_wall, "tension": tension,
            "wall_quadrature": np.where(some, quadrature, np.nan),
            "rows": mean, "count": count, "z": (np.arange(rows) + 0.5) * cell}  # fmt: skip


def wall_share(z: np.ndarray, cell: float) -> np.ndarray:
    """The share of a material point's shear stress that the solver's wall takes as its
    traction, per unit of the point's area over the grid cell (natmetric.numerics.mpm: the
    ghost row at -cell/2, folded as the odd image onto the first row, holds the B-spline
    weight w = (1.5 - r)^2 / 2 at r = z/cell + 1/2 and the moment (z + cell/2) w):
    4 r (1.5 - r)^2 over the first cell, none above it.  Its integral over the first cell
    is the cell, so that paste that fills the cell evenly hands the wall its own stress.
    It is the whole traction for points above the wall under a value condition on U (no
    slip, or Navier slip) with the paste at rest, under the default wall traction (the
    points' sum; the mean divides each node column's by its sum of these weights); where
    the paste moves, the image flow's momentum folded onto the first row adds to it."""
    r = np.clip(np.asarray(z, dtype=float) / cell + 0.5, 0.5, 1.5)
    return 4.0 * r * (1.5 - r) ** 2


def _binned(shape: tuple[int, int], at: tuple, values: np.ndarray) -> np.ndarray:
    """The sums of ``values`` over the (bin, row) cells ``at``, each bin's joined with its
    two neighbours' (a window of SPAN bins): material points fall unevenly into bins of
    one cell once the paste has sheared, and a bin's own few points alias."""
    total = np.zeros(shape)
    np.add.at(total, at, values)
    padded = np.pad(total, ((SPAN // 2, SPAN // 2), (0, 0)))
    return sum(padded[k:k + shape[0]] for k in range(SPAN))


def embedded(rows: np.ndarray) -> np.ndarray:
    """b[6, node] in the drying's order (natmetric.scenes.drying.flow.COMPONENTS) of the
    2-D state rows [node, (b_xx, b_zz, b_xz)]: b_yy = 1 and b_xy = b_yz = 0, the plane
    flow having left y untouched (det b is the 2-D det)."""
    n = rows.shape[0]
    out = np.zeros((6, n))
    out[0], out[1], out[2], out[4] = rows[:, 0], 1.0, rows[:, 1], rows[:, 2]
    return out


def switch_off(h: float, forcing: float, yield_: float, cells: int = 40) -> dict:
    """The uniform layer of thickness ``h`` under ``forcing`` = rho G_x H (S) stopped by
    switching gravity off once steady (the registered ``slope`` column, T* = 100 + 20 H^2
    tau0, run on to 2 T*): its residual alpha, largest over the depth and at the wall,
    its N = b_xx - b_zz at the wall (2 sinh alpha at rest), and the paper's fit (*r),
    (sigma_Y/S)^2 (0.75 rho G_x H/sigma_Y - 0.2), fitted for 1 < rho G_x H/sigma_Y < 1.3."""
    from natmetric.declaration.registry import declared
    from natmetric.studies.run import run

    t_star = 100.0 + 20.0 * h * h
    r = run(declared("slope"), {"h": h, "forcing": forcing, "yield": yield_,
                                "t_star": t_star}, t_end=2 * t_star, cells=cells,
            committed=True)  # fmt: skip
    ratio = forcing / yield_
    fit = yield_**2 * (0.75 * ratio - 0.2)
    if r.status != "ok":
        return {"status": r.status, "alpha_max": None, "alpha_wall": None,
                "tension_wall": None, "fit": fit}  # fmt: skip
    alpha = r.samples[-1, r.fields.index("alpha")]
    return {"status": "ok", "alpha_max": float(alpha.max()), "alpha_wall": float(alpha[0]),
            "tension_wall": float(2 * math.sinh(alpha[0])), "fit": fit,
            "fit_in_range": bool(1.0 < ratio < 1.3)}  # fmt: skip


def release(h: float = 1.0, length: float = 8.0, gravity: float = 0.629, angle: float = 0.2,
            yield_: float = 0.05, *, kappa: float = 400.0, slip: float = 0.0625,
            t_end: float = 6000.0, cells: int = 8, samples: int = 60,
            reach: float = 30.0, wall_traction: str = "sum") -> Deposit:  # fmt: skip
    """Release the block on the incline and report its deposit (see the module docstring);
    the defaults are the command's (natmetric.scenes.drying.params.RELEASE): a slow,
    shallow release.

    Parameters
    ----------
    h, length : float
        The block's thickness H0 and length L0 (l0).
    gravity, angle : float
        rho g (S/l0) and the incline's angle theta (rad); rho G_x H0 below S.
    yield_, kappa, slip, t_end : float
        sigma_Y/S, the bulk modulus (S), the wall's slip length (l0), the end (tau0).
    cells, samples : int
        Grid cells across H0; output times.
    reach : float
        How far (l0) the grid extends down the slope beyond the block's front.
    wall_traction : str
        ``sum`` or ``mean``: how the wall's traction is taken from the first grid cell's
        material points (natmetric.studies.plane.WALL_TRACTIONS); ``mean`` keeps the
        points that crowd the wall under the front from holding the deposit.
    """
    from natmetric.declaration.registry import declared
    from natmetric.studies.lubrication import ShallowLayer, rectangle, spread
    from natmetric.studies.plane import run_plane

    sc = declared("incline")
    vals = sc.values({"h": h, "length": length, "gravity": gravity, "angle": angle,
                      "yield": yield_, "kappa": kappa, "slip": slip, "t_end": t_end})  # fmt: skip
    if not yield_ > 0:
        raise NatmetricInputError("a deposit needs a yield stress (sigma_Y/S > 0): without "
                                  "one the paste never stops", ("yield",))  # fmt: skip
    g_x, g_z = gravity * math.sin(angle), gravity * math.cos(angle)
    if not g_x * h < 1.0:
        raise NatmetricInputError(f"the block's wall stress rho G_x H0 = {g_x * h:g} S must "
                                  "lie below S (else it runs away)",
                                  ("gravity", "angle", "h"))  # fmt: skip
    reach = check_number("reach", reach, "(0, 1e4]", "l0")
    run = run_plane(sc, vals, t_end, cells=cells, reach=(reach, 0.1 * h + 2 * h / cells),
                    samples=samples, committed=True, wall_traction=wall_traction)  # fmt: skip
    k = run.reached - 1
    centres = run.bins + 0.5 * run.dx
    x, h0 = rectangle(length, h, THEORY_CELL * h, reach)
    theory_run = spread(ShallowLayer(g_x, g_z, yield_, slip), x, h0, run.times[1:])
    if 1 <= k <= theory_run.reached:  # the theory at the run's last time (times[1:])
        theory = np.interp(centres, x, theory_run.h[k - 1])
    else:  # the theory stopped before it (it says why), or the run never moved
        theory = np.full(len(centres), np.nan)
    return _deposit(run, h, length, yield_, g_x, theory=theory,
                    theory_status=theory_run.status)


def _deposit(run, h: float, length: float, yield_: float, g_x: float, **more) -> Deposit:
    """The deposit of a 2-D run on the incline whose paste started as the label rectangle
    ``length`` long and ``h`` thick: its fields along x at the last sample, its front's
    history and regime, and the switch-off at the same forcing."""
    k = run.reached - 1
    edges = np.concatenate([run.bins, [run.bins[-1] + run.dx]])
    there = np.isfinite(run.x[k])  # a supply's cut took labels away
    b = tuple(run.fields[n][k][there] for n in ("bxx", "bzz", "bxz"))
    area = h * length / run.x[0].size
    fields = along_x(run.x[k][there], run.z[k][there], b, edges, run.dx, area)
    fronts = np.array([float(np.nanmax(run.x[j])) for j in range(k + 1)])
    if run.status != "ok":
        regime = run.status
    else:
        creep = _creep(fronts, run.times, length)
        regime = "frozen" if creep < FROZEN else "moving"  # NaN: not known, moving
    more.setdefault("theory", np.full(len(run.bins), np.nan))
    more.setdefault("theory_status", "none")
    return Deposit(run=run, h0=h, length=length, yield_=yield_, g_x=g_x,
                   x=run.bins + 0.5 * run.dx,
                   thickness=np.where(run.surface[k] > 0, run.surface[k], np.nan),
                   alpha_wall=fields["alpha_wall"], alpha_max=fields["alpha_max"],
                   tension_wall=fields["tension_wall"], tension=fields["tension"],
                   fronts=fronts, switch_off=switch_off(h, g_x * h, yield_), regime=regime,
                   wall_quadrature=fields["wall_quadrature"],
                   columns={n: fields[n] for n in ("rows", "count", "z")}, **more)  # fmt: skip


#: the far field of a supply-fed layer before the cut: from FAR[0] H to FAR[1] H past the
#: gate (beyond the paste that was at the gate at t = 0, which the supply's start shears
#: and which creeps along the wall some 4 H by t = 100), at least 4 H behind the paste
#: of the layer's front at t = 0; once frozen, from DRAINED[0] H to DRAINED[1] H past
#: the deposit's tail
FAR, DRAINED = (6.0, 10.0), (2.0, 6.0)
#: the supply's cut, by default: once the layer has sheared STEADY_STRAIN at its wall's
#: steady rate (the uniform layer started from rest is then steady: Fig. E's column
#: within 0.06 % of its steady wall alpha at t = 100, 43 / its rate 0.43), on a multiple
#: of CUT_STEP; the run to 10 t_cut, and the supply's ramp from rest over 0.3 t_cut
#: (the uniform layer's own start: its wall's alpha within 3 % of steady at t = 30)
STEADY_STRAIN, CUT_STEP, RUN_CUTS, RAMP = 43.0, 10.0, 10, 0.3
#: the grid resolves the wall's alpha when the periodic 2-D layer on it is within this of
#: the column (Fig. E's layer needs some 30 cells: 14 % low on 8 at kappa = 200 S, 3 %
#: on 16, 0.003 % on 30; at 800 S, 25 %, 9 % and 2 %)
WALL_RESOLVED = 0.01


def supply_cut(h: float = 5.0, gravity: float = 0.406, angle: float = 0.3,
               yield_: float = 0.3, *, length: float = 70.0, t_cut: float | None = None,
               kappa: float = 800.0, t_end: float | None = None, cells: int = 16,
               samples: int = 100, reach: float = 150.0,
               wall_traction: str = "sum") -> Deposit:  # fmt: skip
    """A layer fed at its upstream end, its supply cut, drained and frozen (see the module
    docstring); the defaults are the command's (natmetric.scenes.drying.params.SUPPLY):
    the Fig. E material, sigma_Y/S = 0.3 at the forcing ratio rho G_x H/sigma_Y = 2.

    The layer, H thick, starts at rest: a reservoir upstream of a gate, then ``length``
    of layer.  Until ``t_cut`` the reservoir's grid nodes move at the steady uniform
    layer's velocity profile u(z) under the same G_x (the model's flow curve,
    :func:`fed_profile`: the solver's weakly compressed paste), brought up from rest
    over RAMP t_cut: paste leaves it at the steady flux, and the layer downstream starts up under
    gravity as the uniform layer does.
    At ``t_cut`` the reservoir's paste is taken away (natmetric.studies.plane.Inflow):
    the upstream end is a free end, and the layer drains and freezes.  The reservoir is
    1.1 u(H) t_cut + 2 H long, so that its top has not reached the gate by then.

    Parameters
    ----------
    h : float
        The layer's thickness H (l0).
    gravity, angle : float
        rho g (S/l0) and the incline's angle theta (rad); the forcing rho G_x H lies
        between the yield stress and STRESS_LIMIT S.
    yield_, kappa : float
        sigma_Y/S and the bulk modulus (S).
    length : float
        The layer downstream of the gate at t = 0 (l0).
    t_cut, t_end : float, optional
        When the supply is cut (a multiple of t_end/samples; default STEADY_STRAIN over
        the steady wall's shear rate, rounded up to CUT_STEP: 100 for the defaults) and
        the end (default RUN_CUTS t_cut), tau0.
    cells, samples : int
        Grid cells across H; output times.
    reach : float
        How far (l0) the grid extends down the slope beyond the layer's front at t = 0.
    wall_traction : str
        ``sum`` or ``mean``, as :func:`release`'s (the periodic reference layer too).
    """
    from natmetric.declaration.registry import declared
    from natmetric.studies.lubrication import STRESS_LIMIT, ShallowLayer
    from natmetric.studies.plane import Inflow, run_plane

    check_number("yield", yield_, "(0, 1)", "sigma_Y/S")
    check_number("h", h, "(0, 100]", "l0")
    check_number("kappa", kappa, "[10, 1e5]", "S")
    check_number("length", length, f"[{(FAR[1] + 4) * h:g}, 1e4]", "l0",
                 why=f"the far field, {FAR[1]:g} H past the gate, 4 H behind the front")
    g_x, g_z = gravity * math.sin(angle), gravity * math.cos(angle)
    tau_y = shear_yield_stress(yield_)
    if not tau_y < g_x * h < STRESS_LIMIT:
        raise NatmetricInputError(f"the layer's wall stress rho G_x H = {g_x * h:g} S must lie "
                                  f"between its yield stress {tau_y:.4g} S and {STRESS_LIMIT} "
                                  "S (else it does not flow, or runs away)",
                                  ("gravity", "angle", "h"))  # fmt: skip
    t_cut, t_end = supply_times(g_x * h, yield_, t_cut, t_end)
    profile = fed_profile(ShallowLayer(g_x, g_z, yield_), h, kappa)
    top = float(profile(np.array([h]))[0])
    gate = 1.1 * top * t_cut + 2.0 * h
    sc = declared("incline")
    vals = sc.values({"h": h, "length": gate + length, "gravity": gravity, "angle": angle,
                      "yield": yield_, "kappa": kappa, "slip": 0.0, "t_end": t_end})  # fmt: skip
    reach = check_number("reach", reach, "(0, 1e4]", "l0")
    run = run_plane(sc, vals, t_end, cells=cells, reach=(reach, 0.1 * h + 2 * h / cells),
                    samples=samples, committed=True, wall_traction=wall_traction,
                    inflow=Inflow(gate=gate, t_cut=t_cut, ramp=RAMP * t_cut,
                                  profile=profile))  # fmt: skip
    dep = _deposit(run, h, gate + length, yield_, g_x, history="supply-cut")
    dep.far_field = far_field(dep, gate, t_cut, kappa)
    dep.far_field.update(drain(dep, ShallowLayer(g_x, g_z, yield_), t_cut))
    return dep


def fed_profile(layer, h: float, kappa: float, points: int = 4001):
    """u(z) of the steady uniform layer of the 2-D solver's weakly compressible paste (its
    bulk modulus ``kappa``) at the heights z it takes under its weight.  At the height Z
    it would have at rest, the paste above weighs rho (H - Z): the shear stress is
    G_x (H - Z), the pressure rho g_z (H - Z), and J = 1 - rho g_z (H - Z)/kappa; the
    state b carries the Kirchhoff stress J sigma (natmetric.numerics.mpm), so the paste
    shears at the rate r(J G_x (H - Z)) (the model's flow curve,
    natmetric.studies.plane.steady_shear_rate) over its compressed height, dz = J dZ.
    So the paste the supply moves leaves it as the steady layer of the solver's own
    paste: its wall's alpha is -log sqrt(1 - (J G_x H)^2), below the incompressible
    column's by some 4 s^2/(1 - s^2) rho g_z H/kappa (``layer``'s ShallowLayer.profile
    without slip as kappa grows: 0.5 % for the defaults)."""
    from natmetric.studies.plane import steady_shear_rate

    big_z = np.linspace(0.0, h, points)
    j = 1.0 - layer.g_z * (h - big_z) / kappa
    dz = np.diff(big_z)
    z = np.concatenate([[0.0], np.cumsum(0.5 * (j[1:] + j[:-1]) * dz)])
    rate = steady_shear_rate(j * layer.g_x * (h - big_z), layer.yield_) * j  # du/dZ
    u = np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * dz)])
    return lambda heights: np.interp(heights, z, u)


def supply_times(forcing: float, yield_: float, t_cut: float | None = None,
                 t_end: float | None = None) -> tuple[float, float]:
    """(t_cut, t_end) of a supply-fed layer under ``forcing`` = rho G_x H (S), checked;
    the defaults from its steady wall's shear rate (see STEADY_STRAIN)."""
    from natmetric.studies.plane import steady_shear_rate

    if t_cut is not None:
        check_number("t_cut", t_cut, "> 0", "tau0")
    if t_cut is None:
        rate = float(steady_shear_rate(forcing, yield_))
        t_cut = CUT_STEP * math.ceil(STEADY_STRAIN / rate / CUT_STEP)
    t_end = RUN_CUTS * t_cut if t_end is None else t_end
    check_number("t_end", t_end, "> 0", "tau0")
    t_cut = check_number("t_cut", t_cut, f"(0, {float(t_end)!r})", "tau0", why="before t_end")
    return t_cut, t_end


def far_field(dep: Deposit, gate: float, t_cut: float, kappa: float) -> dict:
    """The supply-fed layer far from its ends: before the cut (the sample at t_cut), the
    alpha at the wall (natmetric.studies.plane.wall_value) and the thickness from FAR[0]
    H to FAR[1] H past the gate, against the steady uniform layer at the same forcing
    (-log sqrt(1 - s_w^2), s_w = rho G_x H), the registered ``slope`` column started up
    the same way (forced from rest, at t_cut) and the periodic 2-D layer (``layer2d``) on
    the same grid (``grid_resolves_wall`` when that is within WALL_RESOLVED of the
    column); once frozen, the mean thickness from DRAINED[0] H to DRAINED[1] H past the
    deposit's tail and over the same window past the gate, against the yield
    thickness H_f = tau_Y/(rho G_x)."""
    from natmetric.declaration.registry import declared
    from natmetric.studies.plane import run_plane, wall_value, wall_values
    from natmetric.studies.run import run as run_column

    r, h = dep.run, dep.h0
    cut = int(np.argmin(np.abs(r.times - t_cut)))
    out: dict = {"gate": gate, "t_cut": t_cut}
    if r.reached <= cut:
        return out
    lo, hi = gate + FAR[0] * h, gate + FAR[1] * h
    where = (r.x[cut] >= lo) & (r.x[cut] < hi)
    alpha = wall_value(r.z[cut], -np.log(r.fields["bzz"][cut]), where)
    s_w = dep.g_x * h
    steady = -0.5 * math.log(1.0 - s_w * s_w)
    column = run_column(declared("slope"), {"h": h, "forcing": s_w, "yield": dep.yield_,
                                            "t_star": 2 * t_cut}, t_end=t_cut, cells=40,
                        committed=True)  # fmt: skip
    col = float(column.samples[-1, column.fields.index("alpha"), 0])
    sc = declared("layer2d")
    vals = sc.values({"h": h, "width": h / r.cells * 8, "forcing": s_w, "yield": dep.yield_,
                      "t_star": 2 * t_cut, "kappa": kappa, "t_end": t_cut})  # fmt: skip
    periodic = run_plane(sc, vals, t_cut, cells=r.cells, samples=2, committed=True,
                         wall_traction=r.wall_traction)  # fmt: skip
    plane = float(wall_values(periodic.z, -np.log(periodic.fields["bzz"]))[-1])
    surf = r.surface[cut][(r.bins >= lo) & (r.bins + r.dx <= hi)]
    out.update({"window": [lo, hi], "alpha_wall": alpha, "alpha_wall_steady": steady,
                "alpha_wall_column": col, "alpha_wall_layer2d": plane,
                "alpha_wall_error": alpha / col - 1, "alpha_wall_layer2d_error": alpha / plane - 1,
                "layer2d_error": plane / col - 1,
                "grid_resolves_wall": bool(abs(plane / col - 1) <= WALL_RESOLVED),
                "thickness": float(np.mean(surf)),
                "thickness_error": float(np.mean(surf)) / h - 1})  # fmt: skip
    tail, _ = dep.extent
    inside = (dep.x >= tail + DRAINED[0] * h) & (dep.x <= tail + DRAINED[1] * h)
    frozen = _mean(dep.thickness[inside])
    h_f = shear_yield_stress(dep.yield_) / dep.g_x
    there = (dep.x >= lo) & (dep.x <= hi)
    frozen_far = _mean(dep.thickness[there])

    def quadrature(where: np.ndarray) -> float:
        return math.nan if dep.wall_quadrature is None else _mean(dep.wall_quadrature[where])

    out.update({"frozen_window": [tail + DRAINED[0] * h, tail + DRAINED[1] * h],
                "frozen_thickness": frozen, "yield_thickness": h_f,
                "frozen_thickness_error": frozen / h_f - 1,
                "frozen_quadrature": quadrature(inside),
                "frozen_far_thickness": frozen_far,
                "frozen_far_error": frozen_far / h_f - 1,
                "frozen_far_quadrature": quadrature(there)})  # fmt: skip
    return out


def _mean(values: np.ndarray) -> float:
    """The mean of the finite ``values``, NaN where there is none."""
    finite = values[np.isfinite(values)]
    return float(finite.mean()) if finite.size else math.nan


def drain(dep: Deposit, layer, t_cut: float) -> dict:
    """The far field's drain after the cut by the kinematic wave of the shallow-layer
    theory (``layer``, a natmetric.studies.lubrication.ShallowLayer): the layer drains
    from its free upstream end, and where its thickness varies slowly (h_x << G_x/G_z)
    h_t + c(h) h_x = 0 with c = dq/dh at the slope's drive G_x (Whitham 1974, Linear and
    Nonlinear Waves, ch. 2).  The cut at the gate at t_cut starts a centred fan,
    c(h) = (x - gate)/(t - t_cut), from the far field's thickness down to H_f, where c
    falls to zero: a point L past the gate comes down to H_f only as L/t.  It gives the
    mean thickness over the far window at the run's last sample (``drain_far_thickness``,
    against H_f): how far the run's far field should have thinned by its end."""
    r, far = dep.run, dep.far_field
    k = r.reached - 1
    if "window" not in far or r.times[k] <= t_cut:
        return {}
    h_f, top = far["yield_thickness"], far["thickness"]
    heights = np.linspace(h_f, top, 2001)
    speed = np.gradient(layer.flux(heights, layer.g_x)[0], heights)  # c(h), rising from 0
    if not np.all(np.diff(speed) > 0):  # beyond the theory's STRESS_LIMIT: no fan to read
        return {}
    lo, hi = far["window"]
    x = np.linspace(lo, hi, 201)
    fan = np.interp((x - far["gate"]) / (r.times[k] - t_cut), speed, heights)
    thick = float(np.mean(fan))
    return {"drain_far_thickness": thick, "drain_far_error": thick / h_f - 1}


#: long_name and model unit of a deposit's variables (natmetric.studies.dataset.info)
INFO = {
    "x": ("position x along the incline, the centre of a bin of one grid cell", "l0"),
    "x_dried": ("position x of a dried column of the deposit", "l0"),
    "thickness": ("frozen thickness h(x) of the deposit: its free surface", "l0"),
    "theory": ("thickness of the same release by the shallow-layer theory", "l0"),
    "alpha_wall": ("residual alpha = -log b_zz at the wall", "1"),
    "alpha_max": ("residual alpha = -log b_zz, its largest over the depth", "1"),
    "tension_wall": ("residual normal stress difference (sigma_xx - sigma_zz) at the wall",
                     "S"),
    "tension": ("residual tension: the largest in-plane principal tension over the depth, "
                "the column brought to rest", "S"),
    "t_onset": ("time of the crack's onset while drying", "tau0"),
    "far_field_gate": ("position of the supply's gate", "l0"),
    "far_field_t_cut": ("time the supply is cut", "tau0"),
    "far_field_thickness": ("thickness of the far field before the cut", "l0"),
    "far_field_frozen_thickness": ("frozen thickness past the deposit's tail", "l0"),
    "far_field_yield_thickness": ("yield thickness tau_Y/(rho G_x)", "l0"),
    "far_field_frozen_far_thickness": ("frozen thickness over the far field's window", "l0"),
    "far_field_drain_far_thickness": ("thickness over the far field's window by the "
                                      "shallow-layer theory's drain", "l0"),
    "wall_crowded_from": ("start of the deposit where its wall's grid cell is crowded", "l0"),
    "wall_crowded_to": ("end of the deposit where its wall's grid cell is crowded", "l0"),
    "wall_quadrature": ("share of the paste's shear stress at the wall that the solver's "
                        "wall takes, 1 where the material points fill the first cell evenly",
                        "1"),
}  # fmt: skip


@dataclass
class DepositCracks:
    """The deposit dried x by x: at each dried x (``x`` [n]) the drying's result."""

    x: np.ndarray
    results: list

    def summary(self) -> dict:
        """Where it cracks first, and which parts crack across the flow (normal x),
        isotropically or otherwise, by the fraction of the dried columns."""
        if not self.results:  # no column of the deposit two rows thick
            return {"columns": 0, "crack_normals": {}, "first_crack_x": None,
                    "first_crack_normal": None, "first_t_onset": None}  # fmt: skip
        onset = np.array([r.t_onset if r.t_onset is not None else np.inf for r in self.results])
        normals = [r.crack_normal or "none" for r in self.results]
        first = int(np.argmin(onset))
        kinds = {n: normals.count(n) / len(normals) for n in sorted(set(normals))}
        return {"columns": len(self.results), "crack_normals": kinds,
                "first_crack_x": float(self.x[first]) if np.isfinite(onset[first]) else None,
                "first_crack_normal": normals[first] if np.isfinite(onset[first]) else None,
                "first_t_onset": float(onset[first]) if np.isfinite(onset[first]) else None}

    def rows(self) -> list[dict]:
        """One row per dried x: the crack normal, onset time and tensions there."""
        return [{"x": float(x), **{k: r.summary()[k] for k in
                 ("regime", "crack_normal", "t_onset", "sigma_xx_onset", "sigma_yy_onset",
                  "anisotropy_before_drying", "tension_before_drying")}}
                for x, r in zip(self.x, self.results, strict=True)]  # fmt: skip


def dry_deposit(deposit: Deposit, drying: DryingCase, columns: int = MAX_DRIED) -> DepositCracks:
    """Dry the deposit x by x (see the module docstring): every bin thicker than EDGE H0
    with at least two rows of paste, or every k-th of them so that at most ``columns``
    are dried."""
    if deposit.regime != "frozen":
        raise NatmetricInputError(f"the deposit is {deposit.regime}, not frozen: dry a "
                                  "deposit that has stopped (run it longer, or resolve it)",
                                  ("t_end",))  # fmt: skip
    cols = deposit.columns
    filled = cols["count"] > 0
    ok = (np.nan_to_num(deposit.thickness) > EDGE * deposit.h0) & (filled.sum(axis=1) >= 2)
    where = np.flatnonzero(ok)
    where = where[:: max(1, math.ceil(len(where) / columns))]
    results = []
    for k in where:
        rows = cols["rows"][k][filled[k]]
        results.append(dry(embedded(rows), cols["z"][filled[k]], drying))
    return DepositCracks(x=deposit.x[where], results=results)
