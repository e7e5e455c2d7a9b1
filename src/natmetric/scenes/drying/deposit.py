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

    def to_dataset(self, cracks: DepositCracks | None = None):
        """The deposit as a CF-1.10 xarray Dataset on x: its fields, the theory's
        thickness and, with ``cracks``, the crack normal and onset of each dried x (on
        their own coordinate x_dried); the summary's numbers as results."""
        import xarray as xr

        from natmetric.studies.dataset import finish, info, provenance, results

        data = {name: ("x", np.asarray(getattr(self, name), dtype=float), info(name, INFO))
                for name in ("thickness", "theory", "alpha_wall", "alpha_max",
                             "tension_wall", "tension")}  # fmt: skip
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
                               "deposit_history": summary["history"]})  # fmt: skip
        return finish(ds)

    def summary(self) -> dict:
        """The JSON object of ``natmetric deposit --json``."""
        from natmetric.numerics.windows import finite_or_none

        def clean(v):
            if isinstance(v, dict):
                return {k: clean(w) for k, w in v.items()}
            return finite_or_none(v) if isinstance(v, float) else v

        k = self.run.reached - 1
        run = self.run.summary()
        return clean({"history": "release", "status": run["status"], "regime": self.regime,
                      "unresolved": run["unresolved"], "t_reached": run["t_reached"],
                      "yield_thickness": shear_yield_stress(self.yield_) / self.g_x,
                      "forcing_ratio": self.g_x * self.h0 / self.yield_,
                      "final_speed": float(self.run.max_speed[k]),
                      "front_creep": _creep(self.fronts, self.run.times, self.length),
                      "lubrication": {"status": self.theory_status, **self.comparison()},
                      "memory": self.memory(), "switch_off": self.switch_off,
                      "run": {n: run[n] for n in ("cells", "particles", "steps", "area_drift",
                                                  "max_j_error", "energy_residual",
                                                  "wall_seconds")}})  # fmt: skip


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
    return {"area": per_bin * area / (edges[1] - edges[0]), "alpha_wall": alpha_wall,
            "alpha_max": alpha_max, "tension_wall": tension_wall, "tension": tension,
            "rows": mean, "count": count, "z": (np.arange(rows) + 0.5) * cell}  # fmt: skip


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
            reach: float = 30.0) -> Deposit:  # fmt: skip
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
                    samples=samples, committed=True)  # fmt: skip
    k = run.reached - 1
    edges = np.concatenate([run.bins, [run.bins[-1] + run.dx]])
    b = tuple(run.fields[n][k] for n in ("bxx", "bzz", "bxz"))
    area = h * length / run.x[0].size
    fields = along_x(run.x[k], run.z[k], b, edges, run.dx, area)
    centres = run.bins + 0.5 * run.dx
    x, h0 = rectangle(length, h, THEORY_CELL * h, reach)
    theory_run = spread(ShallowLayer(g_x, g_z, yield_, slip), x, h0, run.times[1:])
    if 1 <= k <= theory_run.reached:  # the theory at the run's last time (times[1:])
        theory = np.interp(centres, x, theory_run.h[k - 1])
    else:  # the theory stopped before it (it says why), or the run never moved
        theory = np.full(len(centres), np.nan)
    fronts = np.array([float(np.nanmax(run.x[j])) for j in range(k + 1)])
    if run.status != "ok":
        regime = run.status
    else:
        creep = _creep(fronts, run.times, length)
        regime = "frozen" if creep < FROZEN else "moving"  # NaN: not known, moving
    return Deposit(run=run, h0=h, length=length, yield_=yield_, g_x=g_x, x=centres,
                   thickness=np.where(run.surface[k] > 0, run.surface[k], np.nan),
                   alpha_wall=fields["alpha_wall"], alpha_max=fields["alpha_max"],
                   tension_wall=fields["tension_wall"], tension=fields["tension"],
                   theory=theory, theory_status=theory_run.status, fronts=fronts,
                   switch_off=switch_off(h, g_x * h, yield_), regime=regime,
                   columns={n: fields[n] for n in ("rows", "count", "z")})  # fmt: skip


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
