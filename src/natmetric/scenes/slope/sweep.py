"""Sweeps of slope-flow cases: inputs from CSV, a TOML grid or a preset; results to CSV.

Cases run over a local process pool (``jobs``, default all local cores) or a
Dask distributed cluster (``scheduler``).  Each finished case is appended to
the output CSV and flushed at once, so an interrupted sweep keeps what it
finished and ``resume=True`` skips the cases already in the file; a case whose
worker dies is retried.  Bad input (a malformed CSV line, an unknown column, a
value out of range) is reported with its line before anything runs.
"""

from __future__ import annotations

import csv
import itertools
import os
import sys
import tomllib
from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from natmetric.errors import NatmetricInputError
from natmetric.scenes.slope.accuracy import check_accuracy
from natmetric.scenes.slope.flow import SUMMARY_FIELDS, SlopeCase, column, run_slope

#: the columns that identify a case (cells is what was used, also when chosen by accuracy)
KEY_COLUMNS = ("h", "forcing", "yield", "t_star", "t_end", "cells", "cfl", "omega")
INPUT_COLUMNS = (*KEY_COLUMNS, "accuracy")
REQUIRED = ("h", "forcing", "yield", "t_star", "t_end")
RESULT_COLUMNS = tuple(k for k in SUMMARY_FIELDS if k != "cells")  # cells is an input
COLUMNS = INPUT_COLUMNS + RESULT_COLUMNS


def _case(values: dict[str, str | float], where: str, accuracy: float | None = None) -> SlopeCase:
    if accuracy is not None and values.get("cells") in (None, ""):
        values = {**values, "accuracy": values.get("accuracy") or accuracy}
    unknown = set(values) - set(INPUT_COLUMNS)
    if unknown:
        raise NatmetricInputError(
            f"{where}: unknown column(s) {sorted(unknown)}; valid: {', '.join(INPUT_COLUMNS)}"
        )
    missing = [c for c in REQUIRED if values.get(c) in (None, "")]
    if missing:
        raise NatmetricInputError(f"{where}: missing value(s) for {', '.join(missing)}")
    try:
        kw = {
            ("yield_" if k == "yield" else k): (int(float(v)) if k == "cells" else float(v))
            for k, v in values.items()
            if v not in (None, "")
        }
    except ValueError as exc:
        raise NatmetricInputError(f"{where}: not a number ({exc})") from None
    try:
        return SlopeCase(**kw)
    except NatmetricInputError as exc:
        raise NatmetricInputError(f"{where}: {exc}") from None


def cases_from_csv(path: Path, accuracy: float | None = None) -> list[SlopeCase]:
    with open(path, newline="") as fh:
        reader = csv.DictReader(fh)
        if reader.fieldnames is None:
            raise NatmetricInputError(f"{path}: empty file, expected a header line")
        out = []
        for row in reader:
            where = f"{path}, line {reader.line_num}"
            if None in row:
                raise NatmetricInputError(f"{where}: more values than columns")
            out.append(_case(row, where, accuracy))
    if not out:
        raise NatmetricInputError(f"{path}: no cases")
    return out


def cases_from_toml(path: Path, accuracy: float | None = None) -> list[SlopeCase]:
    """A grid: [grid] with a list (or a single value) per column; the cartesian product."""
    try:
        data = tomllib.loads(Path(path).read_text())
    except tomllib.TOMLDecodeError as exc:
        raise NatmetricInputError(f"{path}: {exc}") from None
    grid = data.get("grid")
    if not isinstance(grid, dict):
        raise NatmetricInputError(f"{path}: expected a [grid] table")
    keys = list(grid)
    axes = [v if isinstance(v, list) else [v] for v in grid.values()]
    return [
        _case(dict(zip(keys, combo, strict=True)), f"{path}, grid point {k + 1}", accuracy)
        for k, combo in enumerate(itertools.product(*axes))
    ]


def shake_preset(quick: bool = False, accuracy: float | None = None) -> list[SlopeCase]:
    """The shaken layer: amplitude rho A omega^2 H/S against omega, h = 2, sigma_Y/S = 0.3.

    T* = 100 tau0 and 200 tau0 more after the shaking stops; omega from well below
    to above the layer's quarter-wave frequency pi/(2h) = 0.785 / tau0.
    """
    amplitudes = (0.05, 0.1, 0.15, 0.2, 0.3, 0.45, 0.6, 0.8) if not quick else (0.1, 0.3, 0.6)
    omegas = (0.1, 0.3, 0.6, 0.785, 1.0, 2.0) if not quick else (0.3, 1.0)
    return [
        SlopeCase(
            h=2.0, forcing=a, yield_=0.3, t_star=100.0, t_end=300.0, omega=w, accuracy=accuracy
        )
        for a, w in itertools.product(amplitudes, omegas)
    ]


#: The paper's sweep (section IV E): 801 cases at T* = 100 tau0 and 689 at 200 tau0.
PAPER_COUNTS = {100.0: 801, 200.0: 689}
PAPER_QUICK = 60  # cases (T* = 100) of the -quick variants


def paper_preset(
    part: str = "paper", quick: bool = False, accuracy: float | None = None
) -> list[SlopeCase]:
    """The paper's sweep over the Fig. A1 and Fig. A2 boxes, t_end = 2 T*.

    Points of the unscrambled 3-D Halton sequence (scipy.stats.qmc; bases 2, 3, 5;
    point 0 skipped): the first 801 at T* = 100, the next 689 at T* = 200.  Per
    point (u1, u2, u3): h = H/l0 = 0.2 * 40^u1 (log-uniform over Fig. A1's
    0.2 .. 8), sigma_Y/S = 0.05 + 0.25 u2 (0.05 .. 0.30); even-numbered points fill
    Fig. A2's box, x = rho G_x H/sigma_Y = 0.3 + u3 (0.3 .. 1.3: the elastic and
    unsteady regimes and the (*r) range), odd-numbered ones Fig. A1's box,
    rho G_x H/S = sigma_Y + (0.72 - sigma_Y) u3.  ``part``: "paper" (all),
    "paper-a1" or "paper-a2" (the odd or even points); ``quick``: the first 60."""
    from scipy.stats import qmc

    total = PAPER_QUICK if quick else sum(PAPER_COUNTS.values())
    points = qmc.Halton(d=3, scramble=False).random(total + 1)[1:]
    t_stars = [100.0] * (PAPER_QUICK if quick else PAPER_COUNTS[100.0])
    t_stars += [200.0] * (total - len(t_stars))
    cases = []
    for k, ((u1, u2, u3), ts) in enumerate(zip(points, t_stars, strict=True)):
        box_a2 = k % 2 == 0
        if (part == "paper-a1" and box_a2) or (part == "paper-a2" and not box_a2):
            continue
        y = 0.05 + 0.25 * u2
        forcing = (0.3 + u3) * y if box_a2 else y + (0.72 - y) * u3
        h = round(0.2 * 40.0**u1, 6)
        cases.append(
            SlopeCase(
                h=h,
                forcing=round(forcing, 6),
                yield_=round(y, 6),
                t_star=ts,
                t_end=2 * ts,
                accuracy=accuracy,
            )
        )
    return cases


def preset(name: str, accuracy: float | None = None) -> list[SlopeCase]:
    """`paper` (:func:`paper_preset`), `paper-a1`, `paper-a2`, `shake`, and `-quick`
    variants of each."""
    quick = name.endswith("-quick")
    base = name.removesuffix("-quick")
    if base == "shake":
        return shake_preset(quick, accuracy)
    if base not in ("paper", "paper-a1", "paper-a2"):
        raise NatmetricInputError(
            f"unknown preset {name!r}; valid: paper, paper-a1, paper-a2, shake (each with -quick)"
        )
    return paper_preset(base, quick, accuracy)


def load_cases(source: str, accuracy: float | None = None) -> list[SlopeCase]:
    """Cases from a CSV file, a TOML grid or a preset; ``accuracy`` picks the cells of
    every case that does not give them (natmetric.scenes.slope.accuracy.cells_for)."""
    if accuracy is not None:
        check_accuracy(accuracy)
    p = Path(source)
    if p.suffix == ".csv":
        return cases_from_csv(p, accuracy)
    if p.suffix == ".toml":
        return cases_from_toml(p, accuracy)
    if p.exists():
        raise NatmetricInputError(f"{p}: expected a .csv or .toml file")
    return preset(source, accuracy)


def _key(values: Iterable) -> tuple[float, ...]:
    return tuple(round(float(v), 9) for v in values)


def case_key(c: SlopeCase) -> tuple[float, ...]:
    """The identity of a case: the values of KEY_COLUMNS."""
    return _key((c.h, c.forcing, c.yield_, c.t_star, c.t_end, c.cells, c.cfl, c.omega))


def run_row(c: SlopeCase, settle: bool = True) -> dict:
    """One case run and turned into its CSV row (the inputs, then RESULT_COLUMNS)."""
    s = run_slope(c, settle=settle, energy=False).summary()
    row = {
        "h": c.h,
        "forcing": c.forcing,
        "yield": c.yield_,
        "t_star": c.t_star,
        "t_end": c.t_end,
        "cells": c.cells,
        "cfl": c.cfl,
        "omega": c.omega,
        "accuracy": c.accuracy,
    }
    row.update({k: s[k] for k in RESULT_COLUMNS})
    return row


def _schedules(cases: list[SlopeCase]) -> tuple[str, ...]:
    return tuple(sorted({"sine" if c.omega > 0 else "step" for c in cases}))


def warm(schedules: tuple[str, ...] = ("step",)) -> None:
    """Compile the slope kernels in this process before any case runs.

    Each process loads the generated integrators once, from numba's on-disk cache
    (compiling them when it is cold; numba writes cache files to a temporary name and
    renames them, so processes sharing it never read a partial file); warming each
    worker first means no case pays for it and no two threads compile at once."""
    for name in schedules:
        column(name)


def worker_context():
    """The way local workers are started: forked from a clean server process.

    Forking the sweep's own process (the default on Linux) copies whatever locks
    its other threads hold at that moment; a pool rebuilt after a worker died can
    then hang at start.  The fork server is single-threaded and has natmetric's
    modules loaded, so workers still start in a fraction of a second (the kernels
    come from numba's disk cache)."""
    import multiprocessing

    if "forkserver" not in multiprocessing.get_all_start_methods():  # pragma: no cover
        return multiprocessing.get_context("spawn")
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["natmetric.scenes.slope.sweep"])
    return ctx


#: seconds to wait for a Dask scheduler before giving up
CONNECT_TIMEOUT = 10


class SweepError(RuntimeError):
    """A sweep could not finish (the cases it finished are kept in its CSV)."""


def _local(todo, jobs, settle, write, retries):
    """Run ``todo`` on a local process pool; a pool broken by a dead worker is replaced
    and the unfinished cases are retried (at most ``retries`` times)."""
    from concurrent.futures.process import BrokenProcessPool

    remaining = {case_key(c): c for c in todo}
    for attempt in range(retries + 1):
        pool = ProcessPoolExecutor(
            max_workers=jobs,
            mp_context=worker_context(),
            initializer=warm,
            initargs=(_schedules(todo),),
        )
        broken = False
        try:
            futures = {pool.submit(run_row, c, settle): k for k, c in remaining.items()}
            for fut in as_completed(futures):
                if isinstance(fut.exception(), BrokenProcessPool):
                    broken = True
                    continue
                write(fut.result())
                del remaining[futures[fut]]
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        pool.shutdown(wait=True)
        if not broken:
            return
        if attempt == retries:
            raise SweepError(
                f"a worker died {retries + 1} times; {len(remaining)} case(s) not run "
                "(the finished ones are in the CSV: rerun with --resume)"
            )


def _connect(address: str):
    """A Dask client for the scheduler at ``address`` (the `cluster` extra), or a clear
    error before anything is written."""
    try:
        from distributed import Client
    except ImportError:
        raise NatmetricInputError(
            "--scheduler needs Dask distributed: pip install 'natmetric[cluster]'"
        ) from None
    try:
        return Client(address, timeout=f"{CONNECT_TIMEOUT}s")
    except (OSError, TimeoutError) as exc:
        raise SweepError(
            f"cannot reach the Dask scheduler at {address!r} within {CONNECT_TIMEOUT} s "
            f"({exc}); nothing was run"
        ) from None


def _dask(todo, client, settle, write, retries):
    """Run ``todo`` on a Dask cluster: every worker (also one that joins or restarts
    later) compiles the kernels once before it takes a case, and a case whose worker
    dies is rescheduled by Dask (``retries`` more times)."""
    from distributed import WorkerPlugin
    from distributed import as_completed as dask_completed

    schedules = _schedules(todo)

    class Warm(WorkerPlugin):
        name = "natmetric-warm"

        def setup(self, worker):
            warm(schedules)

    with client:
        threads = set(client.nthreads().values())
        if threads - {1}:
            sys.stderr.write(
                f"natmetric sweep: warning: workers with {sorted(threads)} threads; numba "
                "kernels run one per core, start workers with --nthreads 1\n"
            )
        client.register_plugin(Warm())
        futures = [client.submit(run_row, c, settle, pure=False, retries=retries) for c in todo]
        try:
            for fut in dask_completed(futures):
                write(fut.result())
        except BaseException:
            client.cancel(futures)
            raise


def run_sweep(
    cases: list[SlopeCase],
    out: Path,
    *,
    jobs: int | None = None,
    resume: bool = False,
    progress: Callable[[int, int], None] | None = None,
    scheduler: str | None = None,
    settle: bool = True,
    retries: int = 2,
) -> int:
    """Run ``cases``, appending one CSV row per finished case to ``out``; return rows written.

    Local processes (``jobs``, default all cores) or a Dask cluster (``scheduler``,
    its address).  ``settle``: stop each case once its observables have settled
    (natmetric.scenes.slope.flow.integrate_column).  When every case is done the file is
    rewritten in the order of ``cases``, so that a run gives the same file however
    it was scheduled."""
    jobs = jobs or os.cpu_count() or 1
    if jobs < 1:
        raise NatmetricInputError(f"--jobs must be >= 1, got {jobs}")
    out = Path(out)
    done: set[tuple[float, ...]] = set()
    if resume and out.exists():
        with open(out, newline="") as fh:
            reader = csv.DictReader(fh)
            if tuple(reader.fieldnames or ()) != COLUMNS:
                raise NatmetricInputError(
                    f"--resume: {out} has other columns than this version writes; "
                    "delete it or choose another --out"
                )
            for row in reader:
                done.add(_key(row[c] for c in KEY_COLUMNS))
    elif out.exists() and not resume:
        out.unlink()
    todo = [c for c in cases if case_key(c) not in done]
    client = _connect(scheduler) if scheduler and todo else None
    new_file = not out.exists()
    written = 0
    with open(out, "a", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS)
        if new_file:
            writer.writeheader()
            fh.flush()
        if progress:
            progress(0, len(todo))

        def write(row: dict) -> None:
            nonlocal written
            writer.writerow(row)
            fh.flush()
            written += 1
            if progress:
                progress(written, len(todo))

        if client is not None:
            _dask(todo, client, settle, write, retries)
        elif todo:
            _local(todo, jobs, settle, write, retries)
    _sort(out, cases)
    return written


def _sort(out: Path, cases: list[SlopeCase]) -> None:
    """Rewrite ``out`` with its rows in the order of ``cases`` (atomically)."""
    order = {case_key(c): k for k, c in enumerate(cases)}
    with open(out, newline="") as fh:
        rows = list(csv.DictReader(fh))
    rows.sort(key=lambda r: order.get(_key(r[c] for c in KEY_COLUMNS), len(order)))
    tmp = out.with_name(out.name + ".tmp")
    with open(tmp, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    os.replace(tmp, out)


def read_results(path: Path) -> list[dict]:
    """Rows of a sweep CSV with numbers as floats, True/False as bools, empty as None."""

    def value(v: str):
        if v in ("", "None"):
            return None
        if v in ("True", "False"):
            return v == "True"
        try:
            return float(v)
        except ValueError:
            return v

    with open(path, newline="") as fh:
        return [{k: value(v) for k, v in row.items()} for row in csv.DictReader(fh)]


def text_progress(k: int, n: int) -> None:
    """A one-line progress bar on stderr (redrawn in place on a terminal; in a log
    file, one line per tenth of the sweep)."""
    width = 30
    filled = width * k // max(1, n)
    if not sys.stderr.isatty():
        if k == n or (10 * k) // max(1, n) > (10 * (k - 1)) // max(1, n):
            sys.stderr.write(f"[{'#' * filled}{'.' * (width - filled)}] {k}/{n}\n")
        return
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {k}/{n}")
    if k == n:
        sys.stderr.write("\n")
    sys.stderr.flush()
