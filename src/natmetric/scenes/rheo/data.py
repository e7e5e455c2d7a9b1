"""Rheometer data with units: natmetric's CSV files and the instruments' text exports.

natmetric's own format is a CSV file whose header names each column and its unit,
such as ``shear_rate [1/s], stress [Pa]`` (a flow curve) or ``strain_amplitude [-],
G' [Pa], G'' [Pa], angular_frequency [rad/s]`` (an amplitude or a frequency sweep).
A column without a unit, or with a unit natmetric does not know, is refused by name.

Rheometers write tables instead: tab- or semicolon-separated, a row of column names
followed by a row of units, then the numbers (:func:`read_export`).  The layout read
is TA Instruments' TRIOS text export (key/value header lines, then ``[step]`` blocks,
each with its step name, the names row, the units row and the data rows, as RheoJAX
and hermes-rheo document it), and the same table without the blocks, with ``;`` as
separator and decimal commas.  The columns natmetric fits are found by name (``Shear
rate``, ``Stress``, ``Storage modulus``, ``Loss modulus``, ``Oscillation strain``,
``Angular frequency``, ...); the other columns an instrument writes are left out.
"""

from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from natmetric.errors import NatmetricInputError

#: the columns natmetric reads, their units and the factor to SI
UNITS: dict[str, dict[str, float]] = {
    "shear_rate": {"1/s": 1.0},
    "stress": {"Pa": 1.0, "kPa": 1e3, "mPa": 1e-3},
    "strain_amplitude": {"-": 1.0, "1": 1.0, "%": 0.01},
    "G'": {"Pa": 1.0, "kPa": 1e3},
    "G''": {"Pa": 1.0, "kPa": 1e3},
    "angular_frequency": {"rad/s": 1.0},
    "frequency": {"Hz": 2 * math.pi},  # read as an angular frequency, rad/s
}
#: the columns that must be > 0 (a rate, a stress, an amplitude, a frequency), and the one a
#: data set measures (it must vary: constant data determine nothing)
POSITIVE = ("shear_rate", "stress", "strain_amplitude", "angular_frequency")
MEASURED = {"flow-curve": "stress", "oscillation": "G'"}
#: the magnitudes (SI) a rheometer's rates, stresses, amplitudes, frequencies and G' lie
#: far inside; beyond them a value is a unit slip or a corrupt row, and the fit's
#: arithmetic would overflow
PLAUSIBLE = (1e-12, 1e12)
#: the most rows a data set may have (a rheometer's sweep has tens to hundreds)
MAX_ROWS = 100_000
_HEADER = re.compile(r"^\s*(?P<name>[^\[\]]+?)\s*\[(?P<unit>[^\[\]]*)\]\s*$")
#: an instrument's column names (lower case) -> natmetric's
EXPORT_NAMES = {
    "shear rate": "shear_rate",
    "stress": "stress",
    "shear stress": "stress",
    "storage modulus": "G'",
    "loss modulus": "G''",
    "oscillation strain": "strain_amplitude",
    "strain": "strain_amplitude",
    "shear strain": "strain_amplitude",
    "angular frequency": "angular_frequency",
    "frequency": "frequency",
}
#: TRIOS step names (lower case, any suffix such as " - 1") natmetric fits
_STEPS = {"flow sweep": "flow-curve", "flow ramp": "flow-curve", "flow curve": "flow-curve",
          "steady state flow": "flow-curve", "amplitude sweep": "oscillation",
          "frequency sweep": "oscillation", "oscillation amplitude": "oscillation",
          "oscillation frequency": "oscillation"}  # fmt: skip


@dataclass
class Data:
    """One data set: ``kind`` "flow-curve" or "oscillation", its columns in SI units."""

    kind: str
    source: str
    columns: dict[str, np.ndarray]

    @property
    def size(self) -> int:
        return len(next(iter(self.columns.values())))

    @property
    def axis(self) -> str:
        """The column the data set sweeps: the shear rate, or the strain amplitude (an
        amplitude sweep) or the angular frequency (a frequency sweep)."""
        if self.kind == "flow-curve":
            return "shear_rate"
        amp = self.columns["strain_amplitude"]
        return "strain_amplitude" if np.ptp(amp) > 1e-9 * amp.max() else "angular_frequency"


def check_data(data: Data) -> Data:
    """``data`` if a fit can use it, else an error saying why: negative or zero rates,
    stresses, amplitudes or frequencies, a measured column that does not vary, more than
    MAX_ROWS rows."""
    n = len(next(iter(data.columns.values()), ()))
    if n > MAX_ROWS:
        raise NatmetricInputError(f"{data.source}: {n} rows; a data set has at most "
                                  f"{MAX_ROWS}", ("data",))  # fmt: skip
    for name in POSITIVE:
        v = data.columns.get(name)
        if v is not None and (v <= 0).any():
            k = int(np.argmax(v <= 0))
            raise NatmetricInputError(
                f"{data.source}: {name} must be > 0, got {v[k]:g} in data row {k + 1}",
                ("data",),
            )
    lo, hi = PLAUSIBLE
    for name in (*POSITIVE, "G'"):
        v = data.columns.get(name)
        if v is not None and ((np.abs(v) < lo) | (np.abs(v) > hi)).any():
            k = int(np.argmax((np.abs(v) < lo) | (np.abs(v) > hi)))
            raise NatmetricInputError(
                f"{data.source}: {name} = {v[k]:g} (SI) in data row {k + 1} is outside "
                f"[{lo:g}, {hi:g}]: a unit slip or a corrupt row?", ("data",))  # fmt: skip
    measured = data.columns.get(MEASURED.get(data.kind, ""))
    if measured is not None and n > 1 and np.ptp(measured) == 0:
        raise NatmetricInputError(
            f"{data.source}: {MEASURED[data.kind]} is the same in every row: constant "
            "data determine nothing", ("data",))  # fmt: skip
    return data


def _kind(path, names) -> str:
    have = set(names)
    if {"shear_rate", "stress"} <= have:
        return "flow-curve"
    if {"strain_amplitude", "G'", "G''", "angular_frequency"} <= have:
        return "oscillation"
    raise NatmetricInputError(
        f"{path}: give shear_rate and stress (a flow curve), or strain_amplitude, G', G'' "
        f"and angular_frequency or frequency (an oscillation); found "
        f"{', '.join(names) if names else 'no column names'}",
        ("data",),
    )


def _numbers(path, k: int, row, factors, decimal_comma: bool = False) -> list[float]:
    """One data row in SI units, or an error naming the line."""
    try:
        vals = [float(c.replace(",", ".") if decimal_comma else c) * f
                for c, f in zip(row, factors, strict=True)]  # fmt: skip
    except ValueError:
        raise NatmetricInputError(f"{path}, line {k}: not a number in {row}", ("data",)) from None
    if not all(math.isfinite(v) for v in vals):
        raise NatmetricInputError(f"{path}, line {k}: a value is not finite", ("data",))
    return vals


def read_data(path: str | Path) -> Data:
    """A data set from a CSV file with ``name [unit]`` headers (see the module docstring)."""
    path = Path(path)
    text = _text(path)
    rows = list(csv.reader(text.splitlines()))
    if len(rows) < 2:
        raise NatmetricInputError(f"{path}: a header and at least one row are needed", ("data",))
    names, factors = [], []
    for head in rows[0]:
        m = _HEADER.match(head)
        if not m:
            raise NatmetricInputError(
                f"{path}: column {head.strip()!r} has no unit: write it as 'name [unit]'",
                ("data",),
            )
        name, unit = m["name"].strip(), m["unit"].strip()
        if name not in UNITS:
            raise NatmetricInputError(
                f"{path}: unknown column {name!r}; natmetric reads {', '.join(UNITS)}", ("data",)
            )
        if unit not in UNITS[name]:
            raise NatmetricInputError(
                f"{path}: column {name!r} has the unknown unit {unit!r}; use "
                f"{' or '.join(repr(u) for u in UNITS[name])}",
                ("data",),
            )
        factors.append(UNITS[name][unit])
        name = "angular_frequency" if name == "frequency" else name
        if name in names:
            raise NatmetricInputError(f"{path}: the column {name} is given twice", ("data",))
        names.append(name)
    values = []
    for k, row in enumerate(rows[1:], start=2):
        if not row or all(not c.strip() for c in row):
            continue
        if len(values) >= MAX_ROWS:
            raise NatmetricInputError(f"{path}: more than {MAX_ROWS} rows; a data set has at "
                                      "most that many", ("data",))  # fmt: skip
        if len(row) != len(names):
            raise NatmetricInputError(f"{path}, line {k}: {len(row)} values for "
                                      f"{len(names)} columns", ("data",))  # fmt: skip
        values.append(_numbers(path, k, row, factors))
    cols = {n: np.array([v[i] for v in values]) for i, n in enumerate(names)}
    return check_data(Data(_kind(path, names), str(path), cols))


def _text(path: Path) -> str:
    try:
        raw = path.read_bytes()
        if raw[:2] in (b"\xff\xfe", b"\xfe\xff"):  # a UTF-16 export
            return raw.decode("utf-16")
        if b"\x00" in raw:
            raise NatmetricInputError(f"{path}: holds NUL bytes, so it is binary or UTF-16 "
                                      "without a byte-order mark; save it as UTF-8 text",
                                      ("data",))  # fmt: skip
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError:  # instruments often write Windows code pages
        return raw.decode("cp1252", errors="replace")
    except OSError as exc:
        raise NatmetricInputError(f"{path}: cannot read it ({exc})", ("data",)) from None


def _unit(text: str) -> str:
    """An instrument's unit as natmetric spells it: brackets dropped, ``s^-1`` as 1/s."""
    u = text.strip().strip("[]()").strip()
    return {"s-1": "1/s", "s^-1": "1/s", "1/s": "1/s", "rad/s": "rad/s", "": "-"}.get(u, u)


#: rows of a TRIOS step before its names row, and the labels that lead its names, units and
#: data rows (the "Export to LIMS" layouts RheoJAX and hermes-rheo read)
_PREAMBLE = ("number of points", "step name")
_ROW_LABELS = ("variables", "data point", "")


def _is_number(cell: str) -> bool:
    try:
        float(cell.strip().replace(",", "."))
    except ValueError:
        return False
    return True


def _table(path: Path, source: str, rows: list[tuple[int, list[str]]], decimal_comma: bool):
    """One exported table -> Data: the names row, the units row, the numeric rows."""
    while rows and (len(rows[0][1]) < 2 or all(_is_number(c) for c in rows[0][1] if c.strip())
                    or rows[0][1][0].strip().lower() in _PREAMBLE):  # fmt: skip
        rows = rows[1:]  # a step name, a count of points or a blank line before the names
    if len(rows) < 3:
        raise NatmetricInputError(f"{source}: a names row, a units row and data are needed",
                                  ("data",))  # fmt: skip
    heads, units = rows[0][1], rows[1][1]
    if heads and heads[0].strip().lower() in _ROW_LABELS:  # "Variables", "Data point", ""
        heads = heads[1:]
        units = units[1:] if units and units[0].strip().lower() in _ROW_LABELS else units
    picked: dict[str, tuple[int, float]] = {}
    for i, head in enumerate(heads):
        name = EXPORT_NAMES.get(head.strip().lower())
        if name is None or name in picked:
            continue
        unit = _unit(units[i]) if i < len(units) else "-"
        if unit not in UNITS[name]:
            raise NatmetricInputError(
                f"{source}: column {head.strip()!r} has the unknown unit {unit!r}; use "
                f"{' or '.join(repr(u) for u in UNITS[name])}",
                ("data",),
            )
        picked[name] = (i, UNITS[name][unit])
    if "angular_frequency" in picked:
        picked.pop("frequency", None)
    elif "frequency" in picked:
        picked["angular_frequency"] = picked.pop("frequency")
    names = list(picked)
    kind = _kind(source, names)
    keep = ("shear_rate", "stress") if kind == "flow-curve" else (
        "strain_amplitude", "G'", "G''", "angular_frequency")  # fmt: skip
    idx = [picked[n][0] for n in keep]
    factors = [picked[n][1] for n in keep]
    values = []
    for k, row in rows[2:]:
        cells = row[1:] if row and row[0].strip().lower() == "data point" else row
        if not cells or all(not c.strip() for c in cells):
            continue
        if len(values) >= MAX_ROWS:
            raise NatmetricInputError(f"{source}: more than {MAX_ROWS} rows; a data set has at "
                                      "most that many", ("data",))  # fmt: skip
        if len(cells) <= max(idx):
            raise NatmetricInputError(f"{source}, line {k}: {len(cells)} values for "
                                      f"{len(heads)} columns", ("data",))  # fmt: skip
        values.append(_numbers(path, k, [cells[i] for i in idx], factors, decimal_comma))
    if not values:
        raise NatmetricInputError(f"{source}: no data rows", ("data",))
    cols = {n: np.array([v[j] for v in values]) for j, n in enumerate(keep)}
    return check_data(Data(kind, source, cols))


def read_export(path: str | Path) -> list[Data]:
    """The data sets of a rheometer's text export (see the module docstring): one per
    ``[step]`` block natmetric fits (a flow sweep, an amplitude or a frequency sweep;
    the others, such as a peak hold or a time sweep, are left out), or the one table of a
    file without blocks.  Sources are named ``path#step name``."""
    path = Path(path)
    text = _text(path)
    lines = text.splitlines()
    sep = "\t" if any("\t" in ln for ln in lines) else ";"
    decimal_comma = sep == ";"
    rows = [(k, ln.split(sep)) for k, ln in enumerate(lines, start=1)]
    starts = [i for i, (_, r) in enumerate(rows) if r and r[0].strip().lower() == "[step]"]
    if not starts:
        return [_table(path, str(path), rows, decimal_comma)]
    out = []
    for a, b in zip(starts, [*starts[1:], len(rows)], strict=True):
        block = [r for r in rows[a + 1 : b] if any(c.strip() for c in r[1])]
        if not block:
            continue
        first = block[0][1]
        name = (first[1] if first[0].strip().lower() == "step name" and len(first) > 1
                else first[0]).strip()  # fmt: skip
        base = re.sub(r"\s*(-\s*\d+|\(.*\))\s*$", "", name).strip().lower()
        if _STEPS.get(base) is None:
            continue
        out.append(_table(path, f"{path}#{name}", block[1:], decimal_comma))
    if not out:
        raise NatmetricInputError(
            f"{path}: no step natmetric fits (a flow sweep, an amplitude or a frequency "
            f"sweep)", ("data",))  # fmt: skip
    return out


def read_any(path: str | Path) -> list[Data]:
    """The data sets of a file: natmetric's CSV (one) or an instrument's export (one per
    step), told apart by the first line (an export's is tab- or semicolon-separated)."""
    path = Path(path)
    first = next((ln for ln in _text(path).splitlines() if ln.strip()), "")
    return read_export(path) if ("\t" in first or ";" in first) else [read_data(path)]


def write_data(path: Path, columns: dict[str, np.ndarray]) -> None:
    """Write a data set as the CSV :func:`read_data` reads (SI units)."""
    heads = {"shear_rate": "shear_rate [1/s]", "stress": "stress [Pa]",
             "strain_amplitude": "strain_amplitude [-]", "G'": "G' [Pa]", "G''": "G'' [Pa]",
             "angular_frequency": "angular_frequency [rad/s]"}  # fmt: skip
    names = list(columns)
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow([heads[n] for n in names])
        for row in zip(*(columns[n] for n in names), strict=True):
            w.writerow([repr(float(v)) for v in row])
