"""Sweeps of slope-flow cases: inputs from CSV, a TOML grid or a preset; results to CSV.

Cases run over local worker processes (``jobs``, default all local cores) or a
Dask distributed cluster (``scheduler``), natmetric.studies.executors.  Each
finished case is committed at once to a durable store next to the output
(``OUT.sqlite``, natmetric.studies.store), so an interrupted or killed sweep keeps
every case it finished and ``resume=True`` runs only the rest; a case that raises
is kept with its error, and a case whose worker dies is run again.  Every input is
checked before anything runs, and bad input (a malformed line, an unknown column,
a value out of range) is reported with its line.
"""

from __future__ import annotations

import csv
import io
import itertools
import logging
import math
import os
import re
import tomllib
from collections.abc import Callable, Iterable
from pathlib import Path

from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import MAX_CASES, STATUS, time_grid
from natmetric.scenes.slope.flow import SUMMARY_FIELDS, kernel, run_slope
from natmetric.studies.accuracy import check_accuracy
from natmetric.studies.executors import check_scheduler
from natmetric.studies.layer import SlopeCase
from natmetric.studies.store import SweepStore, case_key
from natmetric.studies.sweeps import (  # noqa: F401 (SweepError, SweepOutcome: the API's)
    Study,
    SweepError,
    SweepOutcome,
    checked_output,
    read_rows,
    run_study,
    typed_value,
)

INPUT_COLUMNS = ("h", "forcing", "yield", "t_star", "t_end", "cells", "cfl", "omega", "accuracy")
REQUIRED = ("h", "forcing", "yield", "t_star", "t_end")
RESULT_COLUMNS = tuple(k for k in SUMMARY_FIELDS if k != "cells")  # cells is an input
#: a CSV row: the inputs, whether the case ran to t_end, the results, and the error
#: message of a case that raised (status "error")
COLUMNS = (*INPUT_COLUMNS, "full_run", *RESULT_COLUMNS, "message")

LOG = logging.getLogger(__name__)

#: The units of each column (section IV D: stress S, length l0, time tau0), written
#: beside every sweep CSV (``OUT.json``).
COLUMN_UNITS = {
    "h": "H/l0", "forcing": "rho G_x H/S", "yield": "sigma_Y/S", "t_star": "tau0",
    "t_end": "tau0", "cells": "cells across the layer", "cfl": "Courant number",
    "omega": "1/tau0 (0: the tilted slope)", "accuracy": "target relative error",
    "full_run": "True: run to t_end; False: stopped once settled",
    "alpha_max_forced": "1", "alpha_wall_forced": "1", "alpha_max_residual": "1",
    "yield_height": "l0", "yield_height_steady": "l0", "alpha_max_steady": "1",
    "dt": "tau0", "steps": "steps", "settled_at": "tau0", "frozen_at": "tau0",
    "wall_seconds": "s",
}  # fmt: skip


def _value(column: str, v, where: str) -> float | int:
    """One input value: a number (text from a CSV, a number from TOML), never a bool,
    a list, a table or a date; cells an integer."""
    if isinstance(v, str):
        try:
            number = float(v)
        except ValueError:
            raise NatmetricInputError(f"{where}: {column} = {v!r} is not a number") from None
    elif isinstance(v, int | float) and not isinstance(v, bool):
        number = float(v)
    else:
        raise NatmetricInputError(f"{where}: {column} = {v!r} is not a number ({type(v).__name__})")
    if not math.isfinite(number):
        raise NatmetricInputError(f"{where}: {column} = {v!r} is not a finite number")
    if column == "cells":
        if number != int(number):
            raise NatmetricInputError(f"{where}: cells = {v!r} is not an integer")
        return int(number)
    return number


def _case(values: dict, where: str, accuracy: float | None = None) -> SlopeCase:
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
    kw = {
        ("yield_" if k == "yield" else k): _value(k, v, where)
        for k, v in values.items()
        if v not in (None, "")
    }
    try:
        return SlopeCase(**kw)
    except NatmetricInputError as exc:  # said in the file's column names: yield_ -> yield
        text = re.sub(r"\byield_(?!\w)", "yield", str(exc))
        names = tuple("yield" if n == "yield_" else n for n in exc.parameters)
        raise NatmetricInputError(f"{where}: {text}", names) from None


def read_text(path: Path, what: str) -> str:
    """The text of an input file (UTF-8, a byte-order mark allowed), or a one-line error."""
    try:
        return Path(path).read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise NatmetricInputError(f"{what} {path}: no such file") from None
    except IsADirectoryError:
        raise NatmetricInputError(f"{what} {path}: is a folder, not a file") from None
    except UnicodeDecodeError as exc:
        raise NatmetricInputError(
            f"{what} {path}: not UTF-8 text (byte {exc.start}: {exc.object[exc.start]:#04x})"
        ) from None
    except OSError as exc:
        raise NatmetricInputError(f"{what} {path}: cannot read it ({exc.strerror})") from None


def cases_from_csv(path: Path, accuracy: float | None = None) -> list[SlopeCase]:
    """One case per line of a CSV file whose header names the columns (INPUT_COLUMNS)."""
    reader = csv.DictReader(io.StringIO(read_text(path, "input"), newline=""))
    try:
        header = reader.fieldnames
        if header is None:
            raise NatmetricInputError(f"{path}: empty file, expected a header line")
        repeated = sorted({c for c in header if header.count(c) > 1})
        if repeated:
            raise NatmetricInputError(f"{path}: column(s) {', '.join(repeated)} given twice")
        out = []
        for row in reader:
            where = f"{path}, line {reader.line_num}"
            if len(out) >= MAX_CASES:
                raise NatmetricInputError(f"{path}: more than {MAX_CASES:.0e} cases; a sweep "
                                          "takes at most that many")  # fmt: skip
            if None in row:
                raise NatmetricInputError(f"{where}: more values than columns")
            out.append(_case(row, where, accuracy))
    except csv.Error as exc:
        raise NatmetricInputError(f"{path}, line {reader.line_num}: {exc}") from None
    if not out:
        raise NatmetricInputError(f"{path}: no cases")
    return out


def cases_from_toml(path: Path, accuracy: float | None = None) -> list[SlopeCase]:
    """A grid: [grid] with a list (or a single value) per column; the cartesian product."""
    try:
        data = tomllib.loads(read_text(path, "input"))
    except tomllib.TOMLDecodeError as exc:
        raise NatmetricInputError(f"{path}: {exc}") from None
    grid = data.get("grid")
    if not isinstance(grid, dict):
        raise NatmetricInputError(f"{path}: expected a [grid] table")
    keys = list(grid)
    axes = []
    for key, v in grid.items():
        axis = v if isinstance(v, list) else [v]
        if not axis:
            raise NatmetricInputError(f"{path}: {key} = [] has no values")
        axes.append(axis)
    n = math.prod(len(a) for a in axes)
    if n > MAX_CASES:
        raise NatmetricInputError(
            f"{path}: the grid has {n:.3g} points; a sweep takes at most {MAX_CASES:.0e}"
        )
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
    """A named list of slope cases.

    Parameters
    ----------
    name : str
        ``paper`` (the paper's 1490 cases over the Fig. A1 and Fig. A2 boxes,
        :func:`paper_preset`), ``paper-a1``, ``paper-a2``, ``shake`` (the shaken
        layer), each also as ``NAME-quick`` (a few dozen cases).
    accuracy : float, optional
        The target relative error that picks each case's cells.

    Returns
    -------
    list of SlopeCase
    """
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
    """Slope cases from a CSV file, a TOML grid or a preset, each checked.

    Parameters
    ----------
    source : str
        ``cases.csv`` (a row per case, columns h, forcing, yield, t_star, t_end
        and optionally cells, cfl, omega, accuracy), ``grid.toml`` (each key a
        number or a list: the Cartesian product) or a preset name.
    accuracy : float, optional
        Picks the cells of every case that does not give them
        (natmetric.studies.accuracy.cells_for).

    Returns
    -------
    list of SlopeCase
    """
    if accuracy is not None:
        check_accuracy(accuracy)
    p = Path(source)
    if p.suffix in (".csv", ".toml"):
        read = cases_from_csv if p.suffix == ".csv" else cases_from_toml
        cases = read(p, accuracy)
        if accuracy is not None and [c.accuracy for c in cases] == [c.accuracy for c in
                                                                     read(p, None)]:  # fmt: skip
            raise NatmetricInputError(
                f"accuracy does nothing for {p}: every case gives its cells or its own "
                "accuracy", ("accuracy",))  # fmt: skip
        return cases
    if p.exists():
        raise NatmetricInputError(f"{p}: expected a .csv or .toml file")
    return preset(source, accuracy)


#: the type of every column, for reading rows back exactly as they were written
INT_COLUMNS = frozenset({"cells", "steps"})
BOOL_COLUMNS = frozenset(
    {"full_run", "forced_steady", "wall_steady", "flow_steady", "residual_steady"}
)
TEXT_COLUMNS = frozenset({"status", "regime", "message"})


def case_values(c: SlopeCase, settle: bool = True) -> dict:
    """The inputs of a case and the settings that change its result: its store key."""
    return {
        "scene": "slope",
        "h": c.h,
        "forcing": c.forcing,
        "yield": c.yield_,
        "t_star": c.t_star,
        "t_end": c.t_end,
        "cells": c.cells,
        "cfl": c.cfl,
        "omega": c.omega,
        "accuracy": c.accuracy,
        "full_run": not settle,
    }


def sweep_key(c: SlopeCase, settle: bool = True) -> str:
    """The exact identity of a case in a sweep store (natmetric.studies.store.case_key)."""
    return case_key(case_values(c, settle))


def _input_row(c: SlopeCase, settle: bool) -> dict:
    row = case_values(c, settle)
    del row["scene"]
    return row


def run_row(c: SlopeCase, settle: bool = True) -> dict:
    """One case run and turned into its CSV row (the inputs, then RESULT_COLUMNS)."""
    s = run_slope(c, settle=settle, energy=False).summary()
    return {**_input_row(c, settle), **{k: s[k] for k in RESULT_COLUMNS}, "message": None}


def run_task(job: tuple[SlopeCase, bool]) -> dict:
    """The picklable task a worker runs: (case, settle) -> its row."""
    return run_row(*job)


def error_row(c: SlopeCase, settle: bool, message: str) -> dict:
    """The row of a case that raised: its inputs, status "error" and the message."""
    return {**_input_row(c, settle), "status": "error", "message": message}


def warm() -> None:
    """Compile the slope kernel in this process before any case runs.

    Each process loads the generated integrator once, from numba's on-disk cache
    (compiling it when it is cold; numba writes cache files to a temporary name and
    renames them, so processes sharing it never read a partial file); warming each
    worker first means no case pays for it and no two threads compile at once."""
    kernel()


KINDS = {"int": INT_COLUMNS, "bool": BOOL_COLUMNS, "text": TEXT_COLUMNS}


def typed(column: str, text: str | None):
    """A CSV cell back as the value that was written (see the *_COLUMNS sets)."""
    return typed_value(column, text, KINDS)


def _import_csv(out: Path, store: SweepStore) -> int:
    """Put the complete rows of a sweep CSV into an empty store (``--resume`` on a CSV
    whose store is gone), all in one transaction; a row is kept only if it is what a
    sweep wrote: every value typed and finite, its cells those its inputs give, and,
    where the metadata beside the CSV keeps the rows' digests, its digest one of them
    (a hand-edited cell is found).  Any other line is reported and its case runs again.
    Returns the rows imported."""
    import json

    from natmetric.studies.dataset import metadata_path
    from natmetric.studies.store import ROW_DIGESTS, row_digest

    digests = None
    try:
        meta = json.loads(metadata_path(out).read_text(encoding="utf-8"))
        digests = set(meta[ROW_DIGESTS]) if isinstance(meta.get(ROW_DIGESTS), list) else None
    except (OSError, ValueError, AttributeError):
        pass  # no metadata (or an older one): the other checks still hold
    items: list[tuple[str, dict]] = []
    with io.StringIO(read_text(out, "--resume")) as fh:
        reader = csv.DictReader(fh)
        if tuple(reader.fieldnames or ()) != COLUMNS:
            raise NatmetricInputError(
                f"resume: {out} has other columns than this version writes; "
                "delete it or choose another out file",
                ("resume", "out"),
            )
        try:
            for row in reader:
                where = f"{out}, line {reader.line_num}"
                try:
                    if None in row or None in row.values():
                        raise ValueError("too many or too few values")
                    values = {k: typed(k, v) for k, v in row.items()}
                    if values["status"] not in STATUS.values():
                        raise ValueError("no finished result")
                    bad = [k for k, v in values.items()
                           if isinstance(v, float) and not math.isfinite(v)]  # fmt: skip
                    if bad:
                        raise ValueError(f"{', '.join(bad)} not finite (never written so)")
                    if digests is not None and row_digest(COLUMNS, values) not in digests:
                        raise ValueError("it was edited after the sweep wrote it")
                    given = {k: row[k] for k in INPUT_COLUMNS if row[k] != ""}
                    if values["accuracy"] is not None:  # the cells were chosen by it
                        del given["cells"]
                    case = _case(given, where)
                    if case.cells != values["cells"]:
                        raise ValueError("its cells are not the ones its accuracy gives")
                    grid = time_grid(case.t_end, case.cfl * (case.h / case.cells))
                    if values["dt"] is not None and values["dt"] != grid[0]:
                        raise ValueError("its dt is not the one its inputs give")
                except (ValueError, KeyError, NatmetricInputError) as exc:
                    LOG.warning("natmetric sweep: %s skipped (%s); it will run again", where, exc)
                    continue
                items.append((sweep_key(case, not values["full_run"]), values))
        except csv.Error as exc:
            LOG.warning("natmetric sweep: %s: the rest skipped (%s)", out, exc)
    return store.put_all(items)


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
    sources: Iterable[Path] = (),
    overwrite: bool = False,
) -> SweepOutcome:
    """Run ``cases`` into the sweep store next to ``out`` and export ``out`` from it.

    Every finished case is committed to the store (``out`` + .sqlite,
    natmetric.studies.store) as it arrives, so nothing finished is lost, whatever
    happens to the sweep; ``resume`` keeps the store's finished cases and runs only
    the rest; an earlier sweep in ``out`` is refused without ``resume`` or
    ``overwrite``, which replaces it once the first new case has finished.  ``cases``
    must be SlopeCase objects (checked first).  A case that raises is stored with
    status "error" and its message, and the others go on.  Local processes (``jobs``,
    default all cores) or a Dask cluster (``scheduler``, its address).  ``settle``:
    stop each case once its observables have settled
    (natmetric.scenes.slope.flow.Settling).  ``out`` is written at the end (and
    when the sweep is interrupted), atomically, with the rows in the order of
    ``cases``; a duplicated case is run and written once."""
    check_cases(cases)
    out = checked_output(Path(out) if isinstance(out, str) else out, sources)
    if scheduler is not None:
        check_scheduler(scheduler)
    study = Study(
        columns=COLUMNS,
        key=lambda job: sweep_key(*job),
        task=run_task,
        error_row=lambda job, message: error_row(*job, message),
        metadata={"scene": "slope", "settle": settle, "columns": COLUMN_UNITS},
        warm=warm,
        preload=(__name__,),
        import_csv=_import_csv,
    )
    return run_study(study, [(c, settle) for c in cases], out, jobs=jobs, resume=resume,
                     overwrite=overwrite, progress=progress, scheduler=scheduler,
                     retries=retries)  # fmt: skip


def check_cases(cases) -> list[SlopeCase]:
    """``cases`` as a list of SlopeCase, or an error naming the first that is not one."""
    if isinstance(cases, str | bytes | SlopeCase) or not isinstance(cases, Iterable):
        raise NatmetricInputError(
            f"cases must be a list of SlopeCase (nm.preset, nm.load_cases), got "
            f"{type(cases).__name__}", ("cases",))  # fmt: skip
    cases = list(cases)
    for k, c in enumerate(cases):
        if not isinstance(c, SlopeCase):
            raise NatmetricInputError(
                f"cases[{k}] must be a SlopeCase, got {type(c).__name__} {c!r:.40}", ("cases",)
            )
    if not cases:
        raise NatmetricInputError("cases is empty: give at least one SlopeCase", ("cases",))
    return cases


def read_results(path: Path) -> list[dict]:
    """Rows of a sweep CSV, every value of the type it was written with (numbers,
    True/False, text; empty as None)."""
    return read_rows(path, KINDS)


def load_results(path: str | Path):
    """A sweep's results as a :class:`pandas.DataFrame`, one row per case.

    Parameters
    ----------
    path : str or Path
        A CSV written by :func:`sweep` or ``natmetric sweep``.

    Returns
    -------
    pandas.DataFrame
        The columns in the order written, typed: ``cells`` and ``steps`` as
        nullable integers, the flags as nullable booleans, ``status``, ``regime``
        and ``message`` as strings, every other column as float (NaN where the
        CSV holds no value: a case that failed, or an observable that does not
        apply).  ``attrs`` holds the metadata written beside the CSV.
    """
    import pandas as pd

    from natmetric.studies.dataset import metadata_path

    path = Path(path)
    if not path.is_file():
        what = "is a folder" if path.is_dir() else "no such file"
        raise NatmetricInputError(f"path {path}: {what} (a sweep's CSV)", ("path",))
    rows = read_results(path)
    columns = list(rows[0]) if rows else list(COLUMNS)
    frame = pd.DataFrame(rows, columns=columns)
    for c in columns:
        if c in INT_COLUMNS:
            frame[c] = frame[c].astype("Int64")
        elif c in BOOL_COLUMNS:
            frame[c] = frame[c].astype("boolean")
        elif c in TEXT_COLUMNS:
            frame[c] = frame[c].astype("string")
        else:
            frame[c] = pd.to_numeric(frame[c], errors="raise").astype(float)
    meta = metadata_path(path)
    if meta.exists():
        import json

        from natmetric.studies.store import ROW_DIGESTS

        attrs = json.loads(meta.read_text(encoding="utf-8"))
        attrs.pop(ROW_DIGESTS, None)  # for resuming from the CSV, not for its readers
        frame.attrs.update(attrs)
    return frame


def require_pyarrow(what: str = "Parquet output") -> None:
    """A one-line error naming the extra to install when pyarrow is missing (checked before
    a sweep runs, not after it)."""
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        raise NatmetricInputError(
            f"{what} needs pyarrow: pip install 'natmetric[parquet]'"
        ) from None


def to_parquet(frame, path: str | Path) -> Path:
    """Write a results DataFrame to Parquet (needs pyarrow: the ``parquet`` extra),
    atomically, with the metadata of ``frame.attrs`` in the file's schema."""
    from natmetric.studies.dataset import check_output

    path = check_output(path, (".parquet",), "parquet")
    require_pyarrow()
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        frame.to_parquet(tmp, index=False)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def sweep(
    cases: list[SlopeCase],
    out: str | Path | None = None,
    *,
    jobs: int | None = None,
    resume: bool = False,
    settle: bool = True,
    scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
    overwrite: bool = False,
):
    """Run many slope cases and return their results as a DataFrame.

    Parameters
    ----------
    cases : list of SlopeCase
        The cases (see :func:`preset`, :func:`load_cases`); a case given twice
        runs once.
    out : str or Path, optional
        The CSV to write (its store, ``out`` + ``.sqlite``, keeps every
        finished case, so that ``resume=True`` goes on where a sweep stopped).
        Default: a temporary file, removed afterwards.
    jobs : int, optional
        Local worker processes (default: all cores).
    resume : bool
        Keep the finished cases of an earlier sweep into ``out``.
    overwrite : bool
        Replace an earlier sweep into ``out`` (its cases are dropped once the first
        new one has finished); without ``resume`` or ``overwrite`` an existing ``out``
        is refused.
    settle : bool
        Stop each case once its observables have settled (the default here,
        unlike :func:`~natmetric.scenes.slope.flow.run_slope`, which runs to
        ``t_end``); the observables then differ from a full run by about 1e-4
        (``full_run`` is False in the results).
    scheduler : str, optional
        The address of a Dask distributed scheduler to run on instead.
    progress : callable, optional
        ``progress(k, n)`` as cases finish.

    Returns
    -------
    pandas.DataFrame
        As :func:`load_results`.  A case that raised has status ``error`` and
        a message; the others are unaffected.
    """
    import tempfile

    cases = check_cases(cases)
    if out is not None:
        run_sweep(cases, Path(out), jobs=jobs, resume=resume, progress=progress,
                  scheduler=scheduler, settle=settle, overwrite=overwrite)  # fmt: skip
        return load_results(out)
    with tempfile.TemporaryDirectory(prefix="natmetric-sweep-") as tmp:
        target = Path(tmp) / "sweep.csv"
        run_sweep(cases, target, jobs=jobs, progress=progress, scheduler=scheduler,
                  settle=settle)  # fmt: skip
        return load_results(target)
