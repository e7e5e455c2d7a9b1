"""The memory of deposits against the paper's: a table over (sigma_Y/S, forcing).

For each (sigma_Y/S, x = rho G_x H0/sigma_Y) of a grid, a deposit (a block released on
an incline, natmetric.scenes.drying.deposit.release; or a layer fed down it whose
supply is cut, natmetric.scenes.drying.deposit.supply_cut: the deposit's memory shaped
by how the plastic deformation varies along x as it spreads or drains) beside the
uniform layer of the same thickness and forcing stopped by switching gravity off (the
paper's history: the slope column) and the paper's fit (*r) of the latter's residual
alpha.  Each row gives the deposit's residual alpha (its mean and range
along x of the largest over the depth, and its mean at the wall), the
switch-off's, their ratio and (*r).  The cases run through the sweep machinery
(natmetric.studies.sweeps): a store next to the CSV, ``resume``, local workers
or a Dask cluster.
"""

from __future__ import annotations

import math
from pathlib import Path

from natmetric.errors import NatmetricInputError
from natmetric.studies.store import case_key
from natmetric.studies.sweeps import Study, checked_output, read_rows, run_study

#: the grid: sigma_Y/S and x = rho G_x H0/sigma_Y; the block and slope of every case
YIELDS = (0.03, 0.05, 0.08)
XS = (1.2, 1.5, 2.0, 2.5)
QUICK_YIELDS, QUICK_XS = (0.05,), (1.5, 2.5)
BLOCK = {"h": 1.0, "length": 4.0, "angle": 0.3, "kappa": 400.0, "slip": 0.0625}
#: the supply cut's grid, faster pastes (its runs take 43/rate to become steady and ten
#: times that to freeze, the rate that of its steady wall, ~ (x - 1) sigma_Y), and its
#: layer (Fig. E's thickness; kappa = 200 S: at 8 cells the wall is not resolved anyway,
#: and 800 costs twice as much)
FED_YIELDS, FED_XS = (0.1, 0.15, 0.2, 0.3), (1.5, 2.0, 2.5)
QUICK_FED_YIELDS, QUICK_FED_XS = (0.3,), (2.0, 2.5)
FED = {"h": 5.0, "length": 70.0, "angle": 0.3, "kappa": 200.0}
HISTORIES = ("release", "supply-cut")

INPUTS = ("history", "yield", "x", "forcing", "h", "length", "angle", "gravity", "t_cut",
          "t_end", "cells")
RESULTS = ("status", "regime", "front_creep", "runout_error", "profile_error",
           "far_alpha_wall_error", "far_layer2d_error", "frozen_thickness_error",
           "alpha_max_mean", "alpha_max_min", "alpha_max_max", "alpha_wall_mean",
           "tension_mean", "switch_off_alpha_max", "fit", "fit_in_range",
           "alpha_max_over_switch_off", "alpha_max_over_yield2")  # fmt: skip
COLUMNS = (*INPUTS, *RESULTS, "message")
KINDS = {"text": frozenset({"history", "status", "regime", "message"}),
         "bool": frozenset({"fit_in_range"}), "int": frozenset({"cells"})}  # fmt: skip
UNITS = {"yield": "sigma_Y/S", "x": "rho G_x H0/sigma_Y", "forcing": "rho G_x H0/S",
         "h": "l0", "length": "l0 (release: the block; supply-cut: the layer past the "
                          "gate at t = 0)", "angle": "rad", "gravity": "S/l0",
         "t_cut": "tau0", "t_end": "tau0",
         "far_alpha_wall_error": "1 (supply-cut: the far field's wall alpha before the cut "
                                 "over the column's, - 1)",
         "far_layer2d_error": "1 (the periodic 2-D layer's on the same grid over the "
                              "column's, - 1: the grid's own error)",
         "frozen_thickness_error": "1 (supply-cut: the frozen thickness past the tail over "
                                   "H_f, - 1)",
         "alpha_max_mean": "1 (the deposit's residual alpha, largest over the depth, mean "
                           "along x)",
         "switch_off_alpha_max": "1 (the uniform layer after the switch-off)",
         "fit": "1 ((*r): (sigma_Y/S)^2 (0.75 x - 0.2))",
         "tension_mean": "S"}  # fmt: skip


def _values(job: dict) -> dict:
    return {**{k: job.get(k) for k in INPUTS}, "history": job.get("history", "release")}


def job_key(job: dict) -> str:
    """A table case's exact identity in the store."""
    return case_key({"scene": "deposit-table", **job})


def table_row(job: dict) -> dict:
    """The picklable task: a case's inputs -> its CSV row."""
    from natmetric.scenes.drying.deposit import release, supply_cut

    if job.get("history", "release") == "release":
        dep = release(job["h"], job["length"], job["gravity"], job["angle"], job["yield"],
                      kappa=job["kappa"], slip=job["slip"], t_end=job["t_end"],
                      cells=job["cells"], samples=job["samples"])  # fmt: skip
    else:
        dep = supply_cut(job["h"], job["gravity"], job["angle"], job["yield"],
                         length=job["length"], t_cut=job["t_cut"], kappa=job["kappa"],
                         t_end=job["t_end"], cells=job["cells"], samples=job["samples"],
                         reach=job["reach"])  # fmt: skip
    s = dep.summary()
    mem, off = s["memory"], s["switch_off"]
    lub, far = s.get("lubrication", {}), s.get("far_field", {})
    alpha = mem["alpha_max"] or {}
    return {**_values(job), "status": s["status"], "regime": s["regime"],
            "front_creep": s["front_creep"], "runout_error": lub.get("runout_error"),
            "profile_error": lub.get("profile_error"),
            "far_alpha_wall_error": far.get("alpha_wall_error"),
            "far_layer2d_error": far.get("layer2d_error"),
            "frozen_thickness_error": far.get("frozen_thickness_error"),
            "alpha_max_mean": alpha.get("mean"),
            "alpha_max_min": alpha.get("min"), "alpha_max_max": alpha.get("max"),
            "alpha_wall_mean": (mem["alpha_wall"] or {}).get("mean"),
            "tension_mean": (mem["tension"] or {}).get("mean"),
            "switch_off_alpha_max": off["alpha_max"], "fit": off["fit"],
            "fit_in_range": off.get("fit_in_range"),
            "alpha_max_over_switch_off": mem.get("alpha_max_over_switch_off"),
            "alpha_max_over_yield2": alpha["mean"] / job["yield"] ** 2 if alpha else None,
            "message": None}  # fmt: skip


def error_row(job: dict, message: str) -> dict:
    return {**_values(job), **dict.fromkeys(RESULTS), "status": "error", "message": message}


def table_cases(*, quick: bool = False, cells: int = 4, t_end: float | None = 4000.0,
                yields=None, xs=None, history: str = "release") -> list[dict]:  # fmt: skip
    """The table's jobs: every (sigma_Y/S, x) of the grid, the block and slope of BLOCK
    (a release) or the layer of FED (a supply cut, its t_cut from its steady rate and
    t_end ten times that unless given), rho g from the forcing, rho G_x H = x sigma_Y;
    ``cells`` and ``t_end`` checked here, before anything runs."""
    from natmetric.numerics.problem import MAX_CELLS_2D, MIN_CELLS_2D
    from natmetric.params import check_number

    cells = int(check_number("cells", cells, f"[{MIN_CELLS_2D}, {MAX_CELLS_2D}]", "",
                             integer=True))  # fmt: skip
    if history not in HISTORIES:
        raise NatmetricInputError(f"history must be one of {', '.join(HISTORIES)}, got "
                                  f"{history!r}", ("history",))  # fmt: skip
    if t_end is not None:
        t_end = check_number("t_end", t_end, "> 0", "tau0")
    if history == "supply-cut":
        return _fed_cases(cells, t_end, yields or (QUICK_FED_YIELDS if quick else FED_YIELDS),
                          xs or (QUICK_FED_XS if quick else FED_XS))  # fmt: skip
    t_end = 4000.0 if t_end is None else t_end
    jobs = []
    for y in yields or (QUICK_YIELDS if quick else YIELDS):
        for x in xs or (QUICK_XS if quick else XS):
            forcing = round(x * y, 12)
            gravity = forcing / (BLOCK["h"] * math.sin(BLOCK["angle"]))
            jobs.append({"yield": y, "x": x, "forcing": forcing, **BLOCK, "gravity": gravity,
                         "t_end": t_end, "cells": cells, "samples": 40})  # fmt: skip
    return jobs


def _fed_cases(cells: int, t_end: float | None, yields, xs) -> list[dict]:
    """The supply cut's jobs (see :func:`table_cases`), their times checked."""
    from natmetric.scenes.drying.deposit import supply_times

    jobs = []
    for y in yields:
        for x in xs:
            forcing = round(x * y, 12)
            t_cut, end = supply_times(forcing, y, None, t_end)
            step = end / 100  # the run's output times: t_cut must be one of them
            if abs(t_cut / step - round(t_cut / step)) > 1e-9:
                raise NatmetricInputError(f"t_end = {end:g}: the case sigma_Y/S = {y:g}, x = "
                                          f"{x:g} is cut at t = {t_cut:g}, not one of its "
                                          f"output times (multiples of t_end/100 = {step:g})",
                                          ("t_end",))  # fmt: skip
            gravity = forcing / (FED["h"] * math.sin(FED["angle"]))
            jobs.append({"history": "supply-cut", "yield": y, "x": x, "forcing": forcing,
                         **FED, "gravity": gravity, "t_cut": t_cut, "t_end": end,
                         "cells": cells, "samples": 100, "reach": 150.0})  # fmt: skip
    return jobs


def run_table(cases: list[dict], out: Path, **kw):
    """Run the table's cases (:func:`table_cases`) into ``out`` (a CSV, its store beside
    it); ``kw`` as :func:`natmetric.studies.sweeps.run_study` (jobs, resume, progress,
    scheduler)."""
    out = checked_output(Path(out))
    study = Study(columns=COLUMNS, key=job_key, task=table_row, error_row=error_row,
                  metadata={"scene": "deposit-table", "columns": UNITS,
                            "table": "residual alpha of deposits against the switch-off and "
                                     "(*r)"},
                  preload=(__name__,))  # fmt: skip
    return run_study(study, cases, out, **kw)


def read_table(path: Path) -> list[dict]:
    """The rows of a table's CSV, typed as they were written."""
    return read_rows(Path(path), KINDS)
