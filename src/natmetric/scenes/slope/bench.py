"""`natmetric bench`: the generated kernel against its peers, all measured in one run.

Every peer integrates the same slope case in yield flow (h = 2,
rho G_x H : sigma_Y : S = 0.6 : 0.3 : 1) with the same scheme on the same grid
(natmetric.scenes.slope.peers), so the ratios hold on a noisy, shared machine:

* ``kernel``: the generated kernel through natmetric.numerics.richtmyer (as a sweep runs it,
  without the energy budget), one core;
* ``hand``: the same scheme written by hand in one numba loop (the speed to match);
* ``numpy``: the scheme vectorized with numpy on the generated rates_numpy;
* ``numpy_batch``: the same vectorized over a batch of BATCH cases as well (what a
  numpy user writes for a sweep); its figure counts the cell updates of all cases;
* ``mol``: the method of lines with scipy's DOP853 at matched accuracy: the
  cheapest (cells, rtol) whose error against a converged run is no larger than
  the kernel's; its figure is the kernel's cell updates over the MOL wall time
  (cell updates per second at equal accuracy);
* ``pyclaw``: PyClaw's wave-propagation method (clawpack, the ``bench`` extra; it
  needs gfortran), on the kernel's grid, and at matched accuracy: the fewest cells
  whose error is no larger than the kernel's (``pyclaw_matched``); null with the
  reason when clawpack is not installed;
* ``parallel_efficiency``: a sweep on 2 worker processes against 1 (warm pools);
* ``plane``: the same layer on the 2-D label space (the registry's ``layer2d`` scene,
  the material point method, 8 label columns periodic along the slope): its
  material-point updates per second on 1 and 2 threads, their parallel
  efficiency (and again on a layer wide enough to run on 2 threads by default),
  and its cost per label column over the 1-D column kernel's on the same layer,
  grid and time.

A cell update is one node advanced by one time step.  Each timing is the best of
``repeats`` runs.
"""

from __future__ import annotations

import math
import os
import time
from functools import cache

import numpy as np

from natmetric.scenes.slope.flow import kernel as slope_kernel
from natmetric.scenes.slope.peers import (
    hand_integrate,
    mol_integrate,
    numpy_batch_integrate,
    numpy_integrate,
    pyclaw_integrate,
)
from natmetric.studies.layer import SlopeCase, run_layer

#: The benchmark case: yield flow (sigma_Y < rho G_x H < S), forcing on throughout.
CASE = dict(h=2.0, forcing=0.6, yield_=0.3)
#: cases in the numpy peer's batch: sigma_Y/S = 0.3, rho G_x H/S spread over yield flow
BATCH = 64


def _best(fn, repeats: int) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def _grid(cells: int, t_end: float) -> tuple[SlopeCase, float, int]:
    case = SlopeCase(**CASE, t_star=t_end, t_end=t_end, cells=cells)
    dt = case.cfl * case.h / cells
    n_steps = max(1, math.ceil(case.t_end / dt - 1e-9))
    return case, case.t_end / n_steps, n_steps


def kernel_speed(cells: int = 200, t_end: float = 50.0, repeats: int = 3) -> dict:
    """Cell updates per second of the generated kernel, the hand-written one and numpy."""
    case, dt, n_steps = _grid(cells, t_end)
    col = slope_kernel()
    dz, force, y = case.h / cells, case.forcing / case.h, case.yield_
    nodes = cells + 1

    def kernel():
        run_layer(case, col, energy=False)

    def hand():
        hand_integrate(np.zeros((3, nodes)), dz, dt, n_steps, (force, y, 2 * t_end))

    np_steps = max(1, n_steps // 50)  # numpy is slow: a fiftieth of the run

    def numpy_run():
        numpy_integrate(np.zeros((3, nodes)), dz, dt, np_steps, (force, y, 2 * t_end))

    forces = np.linspace(0.35, 0.95, BATCH) / case.h

    def numpy_batch():
        numpy_batch_integrate(np.zeros((3, BATCH, nodes)), dz, dt, np_steps,
                              (forces, np.full(BATCH, y), 2 * t_end))  # fmt: skip

    hand_integrate(np.zeros((3, nodes)), dz, dt, 2, (force, y, 2 * t_end))  # compile
    updates = nodes * n_steps
    return {
        "kernel_cell_updates_per_s": updates / _best(kernel, repeats),
        "hand_cell_updates_per_s": updates / _best(hand, repeats),
        "numpy_cell_updates_per_s": nodes * np_steps / _best(numpy_run, repeats),
        "numpy_batch_cell_updates_per_s": BATCH * nodes * np_steps / _best(numpy_batch, repeats),
        "grid": {"cells": cells, "t_end": t_end, "steps": n_steps, "dt": dt},
    }


def _error(q: np.ndarray, ref: np.ndarray) -> float:
    """Largest error over the nodes, relative to each field's largest value."""
    return max(float(np.abs(q[f] - ref[f]).max() / np.abs(ref[f]).max()) for f in range(3))


@cache
def _matched_reference(cells: int, t_end: float, ref_cells: int):
    """(the kernel's case, its steps, the ``ref_cells`` reference at t_end, the kernel's
    error against it): what every matched-accuracy peer is compared with, computed once."""
    col = slope_kernel()
    kcase, _, k_steps = _grid(cells, t_end)
    ref = run_layer(_grid(ref_cells, t_end)[0], col, energy=False).snapshots[-1]
    k_err = _error(run_layer(kcase, col, energy=False).snapshots[-1],
                   ref[:, :: ref_cells // cells])  # fmt: skip
    return kcase, k_steps, ref, k_err


def matched_mol(
    cells: int = 100,
    t_end: float = 20.0,
    ref_cells: int = 1600,
    mol_cells: tuple[int, ...] = (50, 100, 200, 400),
    rtols: tuple[float, ...] = (1e-3, 1e-4, 1e-6),
) -> dict:
    """The method of lines at the kernel's accuracy (all fields at t_end against a
    ``ref_cells`` run of the kernel, at the coarse nodes)."""
    col = slope_kernel()
    kcase, k_steps, ref, k_err = _matched_reference(cells, t_end, ref_cells)
    k_wall = _best(lambda: run_layer(kcase, col, energy=False), 3)
    tried = []
    for n in mol_cells:
        for rtol in rtols:
            t0 = time.perf_counter()
            q, nfev = mol_integrate(
                np.zeros((3, n + 1)), kcase.h / n, t_end,
                (kcase.forcing / kcase.h, kcase.yield_, 2 * t_end), rtol,
            )  # fmt: skip
            wall = time.perf_counter() - t0
            err = _error(q, ref[:, :: ref_cells // n])
            tried.append({"cells": n, "rtol": rtol, "error": err, "seconds": wall, "nfev": nfev})
    ok = [t for t in tried if t["error"] <= k_err]
    best = min(ok, key=lambda t: t["seconds"]) if ok else None
    updates = (cells + 1) * k_steps
    return {
        "mol_cell_updates_per_s": updates / best["seconds"] if best else None,
        "mol_matched": best,
        "mol_tried": tried,
        "matched_kernel": {"cells": cells, "error": k_err, "seconds": k_wall},
        "matched_kernel_cell_updates_per_s": updates / k_wall,
    }


def _pause(seconds: float) -> None:
    time.sleep(seconds)


def parallel_efficiency(n_cases: int = 60, repeats: int = 3) -> dict:
    """The sweep's cases (the paper preset, quick) on 2 warm worker processes against 1:
    T_1 / (2 T_2).  Warm: each worker has compiled the kernels (natmetric.scenes.slope.sweep.warm)
    before the clock starts; the one-off compile time is reported beside it."""
    from concurrent.futures import ProcessPoolExecutor

    from natmetric.scenes.slope.sweep import preset, run_row, warm

    cases = preset("paper-quick")[:n_cases]
    walls, start = {}, {}
    for jobs in (1, 2):
        t0 = time.perf_counter()
        with ProcessPoolExecutor(max_workers=jobs, initializer=warm) as pool:
            list(pool.map(_pause, [0.3] * jobs))  # every worker has run its initializer
            start[jobs] = time.perf_counter() - t0
            walls[jobs] = _best(lambda p=pool: list(p.map(run_row, cases)), repeats)
    return {
        "parallel_efficiency": walls[1] / (2 * walls[2]),
        "parallel": {
            "cases": len(cases),
            "seconds_1_core": walls[1],
            "seconds_2_cores": walls[2],
            "worker_start_and_compile_seconds": start[2],
        },
    }


def pyclaw_speed(
    cells: int = 200,
    t_end: float = 50.0,
    matched: tuple[int, int, float] = (100, 1600, 20.0),
    tried: tuple[int, ...] = (50, 100, 200, 400, 800),
) -> dict:
    """PyClaw's cell updates per second on the kernel's grid (``cells``, ``t_end``), and
    the fewest cells of the ``tried`` whose error (all fields at t_end, at the cell
    centres) is no larger than the kernel's at ``matched`` = (its cells, the reference's
    cells, t_end); null with the reason when clawpack is not installed."""
    try:
        import clawpack.pyclaw  # noqa: F401
    except ImportError:
        return {"pyclaw_cell_updates_per_s": None, "pyclaw_matched": None,
                "pyclaw": "clawpack not installed: apt-get install gfortran, then "
                          "pip install 'natmetric[bench]'"}  # fmt: skip
    case, _, _ = _grid(cells, t_end)
    physics = (case.forcing / case.h, case.yield_, 2 * t_end)
    t0 = time.perf_counter()
    _, steps = pyclaw_integrate(cells, case.h, t_end, physics)
    speed = cells * steps / (time.perf_counter() - t0)
    k_cells, ref_cells, t_m = matched
    kcase, _, ref, k_err = _matched_reference(k_cells, t_m, ref_cells)
    nodes = np.linspace(0.0, kcase.h, ref_cells + 1)
    runs = []
    for n in tried:
        t0 = time.perf_counter()
        q, n_steps = pyclaw_integrate(n, kcase.h, t_m, (physics[0], physics[1], 2 * t_m))
        wall = time.perf_counter() - t0
        centres = (np.arange(n) + 0.5) * kcase.h / n
        exact = np.vstack([np.interp(centres, nodes, ref[f]) for f in range(3)])
        runs.append({"cells": n, "steps": n_steps, "error": _error(q, exact), "seconds": wall})
    ok = [r for r in runs if r["error"] <= k_err]
    return {
        "pyclaw_cell_updates_per_s": speed,
        "pyclaw_matched": min(ok, key=lambda r: r["seconds"]) if ok else None,
        "pyclaw_tried": runs,
        "pyclaw": f"classic wave propagation, MC limiter, Strang-split sources; {cells} cells",
    }


def _plane_threads(sc, vals, cells: int, t_end: float) -> dict[int, object]:
    """The 2-D run of ``vals`` on 1 and (where there are 2) 2 threads, each after a warm-up
    run (its compile excluded): threads -> run."""
    import numba

    from natmetric.studies.plane import run_plane

    out = {}
    for threads in sorted({1, min(2, numba.get_num_threads())}):
        run_plane(sc, vals, 0.05, cells=cells, samples=2, committed=True, threads=threads)
        out[threads] = run_plane(sc, vals, t_end, cells=cells, samples=2, committed=True,
                                 threads=threads)  # fmt: skip
    return out


def plane_speed(cells: int = 45, t_end: float = 20.0, columns: int = 8,
                wide_columns: int = 300, wide_t_end: float = 0.5) -> dict:  # fmt: skip
    """The 2-D solver on the slope's layer (Fig. E's case: h = 5, 0.6 : 0.3 : 1) on 1 and 2
    threads, and the 1-D column kernel on the same layer: seconds per label column over
    the column's; and the parallel efficiency again on a layer ``wide_columns`` wide
    (by default 45 x 300 cells: 54 000 material points, above PARALLEL_MIN_POINTS, where
    a run uses both threads; the quick bench's is far smaller)."""
    from natmetric.declaration.registry import declared
    from natmetric.studies.run import run as run_scene

    sc = declared("layer2d")
    runs = _plane_threads(sc, sc.values({"width": 5.0 / cells * columns, "t_end": t_end}),
                          cells, t_end)  # fmt: skip
    wide = _plane_threads(sc, sc.values({"width": 5.0 / cells * wide_columns,
                                         "t_end": wide_t_end}), cells, wide_t_end)
    col_args = ({"h": 5.0, "forcing": 0.6, "yield": 0.3, "t_star": 100.0}, t_end, cells)
    run_scene(declared("slope"), col_args[0], t_end=0.1, cells=cells, committed=True)  # warm
    col = run_scene(declared("slope"), *col_args[:2], cells=cells, committed=True)
    one, r = runs[1].wall_seconds, runs[1]

    def efficiency(rs: dict) -> float | None:
        return rs[1].wall_seconds / (2 * rs[2].wall_seconds) if 2 in rs else None

    def updates(run) -> float:
        return run.steps * run.x[0].size / run.wall_seconds

    return {
        "plane_point_updates_per_s": updates(r),
        "plane_point_updates_per_s_2_threads": updates(runs[2]) if 2 in runs else None,
        "plane_parallel_efficiency": efficiency(runs),
        "plane_parallel_efficiency_wide": efficiency(wide),
        "plane_cost_per_column_vs_1d": (one / columns) / col.wall_seconds,
        "plane": {"cells": cells, "columns": columns, "t_end": t_end,
                  "material_points": int(r.x[0].size), "steps": r.steps,
                  "seconds_1_thread": one,
                  "seconds_2_threads": runs[2].wall_seconds if 2 in runs else None,
                  "column_seconds": col.wall_seconds, "column_steps": col.steps,
                  "wide_material_points": int(wide[1].x[0].size), "wide_steps": wide[1].steps,
                  "wide_seconds": {k: v.wall_seconds for k, v in wide.items()}},
    }  # fmt: skip


def run(quick: bool = False) -> dict:
    """Every peer, in one process, and the generated kernel's speed over each."""
    out: dict = {"cpu_count": os.cpu_count()}
    if quick:
        out.update(kernel_speed(cells=50, t_end=5.0, repeats=1))
        out.update(matched_mol(cells=25, t_end=2.0, ref_cells=200, mol_cells=(25, 50),
                               rtols=(1e-3,)))  # fmt: skip
        out.update(parallel_efficiency(n_cases=4))
        out.update(plane_speed(cells=9, t_end=2.0, wide_columns=40, wide_t_end=0.2))
    else:
        out.update(plane_speed())
        out.update(kernel_speed())
        out.update(matched_mol())
        out.update(parallel_efficiency())
    if quick:
        out.update(pyclaw_speed(cells=50, t_end=5.0, matched=(25, 200, 2.0), tried=(25, 50)))
    else:
        out.update(pyclaw_speed())
    k = out["kernel_cell_updates_per_s"]
    ratios = {
        "kernel_vs_hand": k / out["hand_cell_updates_per_s"],
        "kernel_vs_numpy": k / out["numpy_cell_updates_per_s"],
        "kernel_vs_numpy_batch": k / out["numpy_batch_cell_updates_per_s"],
        "kernel_vs_mol": (
            out["matched_kernel_cell_updates_per_s"] / out["mol_cell_updates_per_s"]
            if out["mol_cell_updates_per_s"]
            else None
        ),
        "kernel_vs_pyclaw": (
            k / out["pyclaw_cell_updates_per_s"] if out["pyclaw_cell_updates_per_s"] else None
        ),
        # at equal accuracy: the kernel's wall time over PyClaw's at its matched grid
        "kernel_vs_pyclaw_matched": (
            out["pyclaw_matched"]["seconds"] / out["matched_kernel"]["seconds"]
            if out["pyclaw_matched"]
            else None
        ),
        "parallel_efficiency": out["parallel_efficiency"],
        "plane_parallel_efficiency": out["plane_parallel_efficiency"],
        "plane_parallel_efficiency_wide": out["plane_parallel_efficiency_wide"],
        "plane_cost_per_column_vs_1d": out["plane_cost_per_column_vs_1d"],
    }
    out["ratios"] = ratios
    return out
