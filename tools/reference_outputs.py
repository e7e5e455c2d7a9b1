"""Reference outputs: every number natmetric reports for a fixed set of runs, and a diff.

    python tools/reference_outputs.py write OUT [--natmetric PATH]   # run and keep them
    python tools/reference_outputs.py compare REF NEW                # 0: bit-identical

``write`` runs each command of CASES (with the ``natmetric`` on PATH, or the one
given) and keeps its standard output, and for ``paper`` every CSV it writes.
``compare`` reads two such folders and reports every value that differs.  Timing
fields are exempt: JSON keys and CSV columns in TIMING, and the seconds in the
paper's text report.  Everything else must be equal as text: a float compares by
its repr, so "bit-identical" means exactly that.  A change of code that should not
change the numbers (moving code, renaming, a new driver) is checked by writing the
outputs before and after and comparing them.
"""

from __future__ import annotations

import argparse
import csv
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FE = ("--h", "5", "--forcing", "0.6", "--yield", "0.3")  # Fig. E's case
#: name -> the arguments after ``natmetric``; ``{out}`` is the output folder
# fmt: off
CASES: dict[str, tuple[str, ...]] = {
    "paper": ("paper", "--out", "{out}/paper", "-q"),
    "slope_h5": ("slope", *FE, "--json"),
    "slope_h2_energy": ("slope", "--h", "2", "--forcing", "0.6", "--yield", "0.3",
                        "--t-star", "50", "--t-end", "100", "--json"),
    "shaken_layer": ("slope", "--h", "2", "--forcing", "0.6", "--yield", "0.3", "--omega", "0.3",
                     "--t-star", "50", "--t-end", "100", "--json"),
    "shear_rate": ("shear", "--rate", "0.2", "--json"),
    "shear_stress": ("shear", "--stress", "0.45", "--json"),
    "shear_table": ("shear", "--table", "--json"),
    "slope3d": ("slope3d", "--h", "2", "--forcing", "0.6", "--yield", "0.3", "--t-star", "50",
                "--t-end", "100", "--json"),
    "rheo_flow_curve": ("rheo", "flow-curve", "--json"),
    "rheo_startup": ("rheo", "startup", "--json"),
    "rheo_creep": ("rheo", "creep", "--json"),
    "rheo_relax": ("rheo", "relax", "--json"),
    "rheo_step": ("rheo", "step", "--json"),
    "rheo_saos": ("rheo", "saos", "--json"),
    "rheo_laos": ("rheo", "laos", "--json"),
    "crack_fig_e": ("crack", *FE, "--dry-rate", "0.01", "--strength", "0.3", "--json"),
    "crack_along_y": ("crack", "--h", "2", "--forcing", "0.6", "--yield", "0.3", "--t-star", "50",
                      "--t-end", "100", "--along", "y", "--dry-rate", "0.01", "--strength",
                      "0.3", "--json"),
    "crack_shake": ("crack", "--history", "shake", "--h", "2", "--forcing", "0.6", "--yield",
                    "0.3", "--omega", "0.3", "--t-star", "50", "--t-end", "100", "--dry-rate",
                    "0.01", "--strength", "0.3", "--json"),
    "crack_rest": ("crack", "--history", "rest", "--dry-rate", "0.01", "--strength", "0.3",
                   "--json"),
    "brick": ("brick", "--variant", "all", "--json"),
    "run_slope_expA": ("run", "examples/slope_expA.py:scene", "--set", "h=2", "--set",
                       "forcing=0.6", "--set", "yield=0.3", "--set", "t_star=50", "--set",
                       "t_end=100", "--json"),
    "run_planar_extension": ("run", "examples/planar_extension.py:scene", "--set", "rate=0.01",
                             "--set", "yield=0.3", "--t-end", "300", "--json"),
    "run_shaken_layer": ("run", "shaken_layer", "--set", "h=2", "--set", "t_star=50",
                         "--set", "t_end=100", "--json"),
    "run_shear": ("run", "shear", "--t-end", "50", "--json"),
    "run_rheo_oscillation": ("run", "rheo_oscillation", "--t-end", "30", "--json"),
    "fit": ("fit", "examples/rheometer/flow.csv", "examples/rheometer/sweep.csv", "--json"),
}
# fmt: on
#: timing fields, exempt from the comparison (JSON keys and CSV columns)
#: (a sweep's row digests cover its wall_seconds, so they change with the timing too)
TIMING = {"wall_seconds", "seconds", "elapsed", "fit_seconds", "row_sha256"}
#: the files compared: the outputs, CSV and JSON files (figures and stores are not)
TEXT = {".out", ".rc", ".csv", ".json"}
#: seconds in text reports ("in 28.7 s", "12.3 s wall")
SECONDS = re.compile(r"\b\d+(\.\d+)?\s*s\b")


def write(out: Path, natmetric: str, only: list[str] | None = None) -> int:
    """Run every case (or those named in ``only``) into ``out``; return the number of
    failed commands."""
    if out.exists() and not only:
        shutil.rmtree(out)
    out.mkdir(parents=True, exist_ok=True)
    failed = 0
    for name, argv in CASES.items():
        if only and name not in only:
            continue
        args = [a.format(out=out) for a in argv]
        done = subprocess.run([natmetric, *args], cwd=ROOT, capture_output=True, text=True)
        (out / f"{name}.out").write_text(done.stdout)
        (out / f"{name}.rc").write_text(f"{done.returncode}\n")
        if done.returncode not in (0, 1):
            failed += 1
            print(f"{name}: exit {done.returncode}: {done.stderr.strip()[-300:]}")
        else:
            print(f"{name}: exit {done.returncode}")
    return failed


def _scrub(value):
    """A JSON value with its timing fields removed."""
    if isinstance(value, dict):
        return {k: _scrub(v) for k, v in value.items() if k not in TIMING}
    if isinstance(value, list):
        return [_scrub(v) for v in value]
    return value


def _lines(path: Path) -> list[str]:
    """A file's comparable lines: JSON without timing, CSV without timing columns, text
    without seconds."""
    text = path.read_text()
    if path.suffix == ".csv":
        rows = list(csv.reader(text.splitlines()))
        if not rows:
            return []
        keep = [i for i, h in enumerate(rows[0]) if h not in TIMING]
        return [",".join(r[i] for i in keep if i < len(r)) for r in rows]
    try:
        return json.dumps(_scrub(json.loads(text)), indent=1, sort_keys=True).splitlines()
    except ValueError:
        return [SECONDS.sub("<s>", line) for line in text.splitlines()]


def compare(ref: Path, new: Path) -> int:
    """Print every difference between two output folders; return their number."""
    files = sorted({p.relative_to(ref) for p in ref.rglob("*") if p.suffix in TEXT}
                   | {p.relative_to(new) for p in new.rglob("*") if p.suffix in TEXT})  # fmt: skip
    bad = 0
    for rel in files:
        a, b = ref / rel, new / rel
        if not a.exists() or not b.exists():
            print(f"{rel}: only in {'new' if not a.exists() else 'ref'}")
            bad += 1
            continue
        la = [x.replace(str(ref.resolve()), "<out>") for x in _lines(a)]
        lb = [x.replace(str(new.resolve()), "<out>") for x in _lines(b)]
        if la != lb:
            bad += 1
            diff = [(x, y) for x, y in zip(la, lb, strict=False) if x != y][:3]
            print(f"{rel}: {len(la)} vs {len(lb)} lines; first differences:")
            for x, y in diff:
                print(f"   - {x[:160]}\n   + {y[:160]}")
    print(f"{len(files)} files compared, {bad} differ")
    return bad


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    w = sub.add_parser("write", help="run every case and keep its output")
    w.add_argument("out", type=Path)
    w.add_argument("--natmetric", default=shutil.which("natmetric") or "natmetric")
    w.add_argument("--only", nargs="+", choices=list(CASES), help="run only these cases")
    c = sub.add_parser("compare", help="diff two output folders (timing exempt)")
    c.add_argument("ref", type=Path)
    c.add_argument("new", type=Path)
    args = parser.parse_args(argv)
    if args.command == "write":
        return 1 if write(args.out.resolve(), args.natmetric, args.only) else 0
    return 1 if compare(args.ref, args.new) else 0


if __name__ == "__main__":
    sys.exit(main())
