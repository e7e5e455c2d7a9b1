"""`natmetric paper`: reproduce Fig. E, Fig. A1 and Fig. A2 and compare with the paper's numbers.

Writes into the output folder: fig_e.png / fig_e.csv (profiles of alpha, sigma~,
U at several times), sweep.csv (every case of the preset, resumable),
fig_a1.png / fig_a1.csv and fig_a2.png / fig_a2.csv, each CSV with its metadata
beside it (NAME.csv.json: the natmetric version, the figure, the units of the
columns), and prints the comparison with section IV E.
"""

from __future__ import annotations

import csv
import math
from dataclasses import asdict
from pathlib import Path

from natmetric.scenes.slope.flow import SlopeCase, run_slope
from natmetric.scenes.slope.sweep import preset, read_results, run_sweep
from natmetric.studies.dataset import write_metadata

FIG_E = SlopeCase(h=5, forcing=0.6, yield_=0.3, t_star=100, t_end=200)
FIG_E_TIMES = (5.0, 10.0, 25.0, 50.0, 75.0, 100.0, 150.0, 200.0)


def _write(path: Path, rows: list[dict], columns: list[str]) -> None:
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)


def elastic_threshold(
    h: float = 3.0, yield_: float = 0.3, steps: int = 12, cells: int = 120
) -> float:
    """Largest x = rho G_x H / sigma_Y (bisection) at which alpha stays exactly 0.

    The paper's threshold is x = 1/2: after the sudden start the elastic stress
    at the wall overshoots to twice its static value.  One grid for every x (the
    accuracy rule would refine as x nears 1/2 from above, not below).
    """
    lo, hi = 0.3, 0.7

    def creates_alpha(x: float) -> bool:
        case = SlopeCase(h=h, forcing=x * yield_, yield_=yield_, t_star=50, t_end=50, cells=cells)
        return bool((run_slope(case).alpha_max > 0).any())

    if creates_alpha(lo) or not creates_alpha(hi):
        raise ArithmeticError("the elastic threshold is not bracketed by x in [0.3, 0.7]")
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if creates_alpha(mid) else (mid, hi)
    return lo


def _where(row: dict | None) -> tuple | None:
    return row and (row["h"], row["forcing"], row["yield"], row["t_star"])


def reproduce(out: Path, quick: bool = False, jobs: int | None = None, progress=None) -> dict:
    """Run everything; return the comparison numbers (also printed by the CLI);
    ``progress(k, n)`` is told of the sweep's cases as they finish."""
    from natmetric.scenes.slope.figures import fig_a1, fig_a2, slope_panels
    from natmetric.studies.figures import save

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    report: dict = {}

    e = run_slope(FIG_E, snapshot_times=FIG_E_TIMES)
    save(slope_panels(e), out / "fig_e.png")
    with open(out / "fig_e.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t", "zeta", "alpha", "sigma", "U"])
        for k, t in enumerate(e.requested_times):  # the panels' times
            for j, z in enumerate(e.zeta):
                w.writerow([t, z, *e.snapshots[k][:, j]])
    write_metadata(out / "fig_e.csv", {
        "figure": "Fig. E of arXiv:0804.0966: alpha, sigma~ and U against zeta at 8 times",
        "case": {k.rstrip("_"): v for k, v in asdict(FIG_E).items()},
        "columns": {"t": "tau0 (the panel's time; the step nearest it)", "zeta": "l0",
                    "alpha": "1", "sigma": "S (sigma~ = sigma_xz/S)", "U": "l0/tau0"},
    })  # fmt: skip
    z4 = -0.5 * math.log(1 - FIG_E.forcing**2)
    report["fig_e"] = {
        "zeta_Y analytic (paper 2.58)": e.yield_height_steady,
        "zeta_Y measured": e.yield_height,
        "steady max alpha": e.alpha_max_forced,
        "(z4)": z4,
        "relative deviation from (z4)": e.alpha_max_forced / z4 - 1,
        "residual max alpha (paper: > 0)": e.alpha_max_residual,
    }

    report["fig_e"]["alpha stays 0 up to x = rho G_x H/sigma_Y (paper: 1/2)"] = elastic_threshold()

    sweep_csv = out / "sweep.csv"
    cases = preset("paper-quick" if quick else "paper")
    run_sweep(cases, sweep_csv, jobs=jobs, resume=True, progress=progress)
    rows = [r for r in read_results(sweep_csv) if r["status"] == "ok"]

    # Fig. A1.  The paper plots the spatial maximum of alpha where it is steady over
    # T*/2..3T*/4.  Near yield (x = rho G_x H/sigma_Y <~ 1.1) that maximum sits in a
    # band above zeta_Y that yielded in the start-up overshoot and froze, and the
    # wall, where the flowing solution (z3) has its maximum, is still approaching
    # (z3) because its relaxation time diverges at yield.  The comparison with (z4)
    # therefore uses the wall value over the same window, with the paper's
    # steadiness criterion applied to that same series; the spatial maximum is
    # reported beside it.  A flow is steady when the surface velocity passes the
    # same test: thick layers (h = 8, T* = 100) still ring at 1-2 % and their
    # window mean is off by as much.
    box = [r for r in rows if r["yield"] < r["forcing"] < 0.72]
    a1 = [r for r in box if r["forced_steady"]]
    for r in box:
        r["z4"] = -0.5 * math.log(1 - r["forcing"] ** 2)
        r["deviation"] = r["alpha_max_forced"] / r["z4"] - 1
        r["wall_deviation"] = r["alpha_wall_forced"] / r["z4"] - 1
    wall = [r for r in box if r["wall_steady"] and r["flow_steady"]]
    columns = [
        "h",
        "forcing",
        "yield",
        "t_star",
        "alpha_max_forced",
        "forced_steady",
        "alpha_wall_forced",
        "wall_steady",
        "flow_steady",
        "z4",
        "deviation",
        "wall_deviation",
    ]
    _write(out / "fig_a1.csv", box, columns)
    write_metadata(out / "fig_a1.csv", {
        "figure": "Fig. A1 of arXiv:0804.0966: steady alpha against rho G_x H/S, with (z4)",
        "from": "sweep.csv (the cases with sigma_Y < rho G_x H < 0.72 S)",
        "columns": {c: "1" for c in columns[4:]} | {"h": "H/l0", "forcing": "rho G_x H/S",
                                                   "yield": "sigma_Y/S", "t_star": "tau0"},
    })  # fmt: skip
    save(fig_a1(wall, spatial=a1), out / "fig_a1.png")
    worst = max(a1, key=lambda r: abs(r["deviation"]), default=None)
    worst_wall = max(wall, key=lambda r: abs(r["wall_deviation"]), default=None)
    report["fig_a1"] = {
        "cases in the box": len(box),
        "wall alpha and surface U steady in T*/2..3T*/4": len(wall),
        "of these, wall alpha within 1% of (z4)": sum(
            abs(r["wall_deviation"]) < 0.01 for r in wall
        ),
        "worst wall deviation": worst_wall and worst_wall["wall_deviation"],
        "worst wall case (h, forcing, yield, T*)": _where(worst_wall),
        "spatial max steady (the paper's plotted observable)": len(a1),
        "of these, within 1% of (z4)": sum(abs(r["deviation"]) < 0.01 for r in a1),
        "worst spatial-max deviation (frozen band near yield)": worst and worst["deviation"],
        "worst spatial-max case (h, forcing, yield, T*)": _where(worst),
    }

    a2 = [
        r
        for r in rows
        if r["forcing"] > r["yield"] / 2
        and r["residual_steady"]
        and r["alpha_max_residual"] is not None
    ]
    for r in a2:
        r["x"] = r["forcing"] / r["yield"]
        r["scaled"] = r["alpha_max_residual"] / r["yield"] ** 2
        r["fit"] = 0.75 * r["x"] - 0.2
    _write(out / "fig_a2.csv", a2, ["h", "forcing", "yield", "t_star", "x", "scaled", "fit"])
    write_metadata(out / "fig_a2.csv", {
        "figure": "Fig. A2 of arXiv:0804.0966: residual alpha (S/sigma_Y)^2 against x, with (*r)",
        "from": "sweep.csv (the cases above sigma_Y/2 whose residual alpha is steady)",
        "columns": {"h": "H/l0", "forcing": "rho G_x H/S", "yield": "sigma_Y/S", "t_star": "tau0",
                    "x": "rho G_x H/sigma_Y", "scaled": "residual max alpha (S/sigma_Y)^2",
                    "fit": "(*r): 0.75 x - 0.2"},
    })  # fmt: skip
    save(fig_a2(a2), out / "fig_a2.png")
    core = [r for r in a2 if 1.1 - 1e-9 <= r["x"] <= 1.3 + 1e-9]
    near = [r for r in a2 if 1.0 < r["x"] < 1.1 - 1e-9]
    report["fig_a2"] = {
        "cases with 1.1 <= x <= 1.3": len(core),
        "max |deviation from (*r)| there": max(
            (abs(r["scaled"] - r["fit"]) for r in core), default=None
        ),
        "cases with 1 < x < 1.1": len(near),
        "max |deviation| for 1 < x < 1.1 (a rough guide in the paper)": max(
            (abs(r["scaled"] - r["fit"]) for r in near), default=None
        ),
    }
    return report
