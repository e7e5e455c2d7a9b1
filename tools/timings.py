"""Every timing the documentation gives, measured, and the gallery of every figure.

    python tools/timings.py measure [--only NAME ...]   # run each command, time it
    python tools/timings.py write                        # the numbers and the gallery
    python tools/timings.py check                        # exit 1 where a page disagrees

``measure`` runs each command of COMMANDS from the repository's root, in a
temporary folder for what it writes, and keeps its wall time in TIMES
(docs/timings.json) with the machine it ran on; the figures a command draws are
copied into docs/ (the gallery's figures are the ones measured).  ``write`` puts the
numbers into README.md and docs/ between markers, ``<!-- time:NAME -->12 s<!--
/time -->`` (``time:A..B,C`` a range over several), and writes the gallery page
(docs/gallery.md) from GALLERY.  ``check`` is what tests/docs/test_gallery.py runs:
every marker names a measured command and says its measured time, and the gallery
page is the one ``write`` would write.  A timing written by hand, outside the
markers, has no place in the pages: the test looks for them too.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
TIMES = DOCS / "timings.json"
GALLERY_PAGE = DOCS / "gallery.md"
#: the pages whose markers ``write`` fills
PAGES = (ROOT / "README.md", *sorted(DOCS.glob("*.md")), *sorted(DOCS.glob("guide/*.md")),
         *sorted(DOCS.glob("scenes/*.md")))  # fmt: skip
MARKER = re.compile(r"<!-- time:(?P<key>[\w.,-]+) -->(?P<text>.*?)<!-- /time -->")


@dataclass(frozen=True)
class Command:
    """A documented command: ``argv`` as the pages show it (``natmetric ...`` or
    ``python ...``), with ``{out}`` where it writes; ``figures``: the files it draws,
    copied into docs/; ``quick``: a tiny variant of the same command and figure, for
    the gallery test (None: the command itself is quick; ``()``: only its --help)."""

    argv: tuple[str, ...]
    figures: tuple[str, ...] = ()
    quick: tuple[str, ...] | None = None


FE = ("--h", "5", "--forcing", "0.6", "--yield", "0.3")
EX = "examples/rheometer"
# fmt: off
COMMANDS: dict[str, Command] = {
    "paper": Command(("natmetric", "paper", "--out", "{out}/results", "-q"),
                     ("results/fig_a1.png", "results/fig_a2.png"),
                     ("natmetric", "paper", "--quick", "--out", "{out}/results", "-q")),
    "paper-quick": Command(("natmetric", "paper", "--quick", "--out", "{out}/quick", "-q")),
    "slope-fig-e": Command(("natmetric", "slope", *FE, "--plot", "{out}/fig_e.png")),
    "crack-fig-e": Command(("natmetric", "crack", *FE, "--dry-rate", "0.01", "--strength",
                            "0.3", "--json")),
    "crack-map": Command(("natmetric", "crack-map", "--strength", "0.3", "--dry-rate", "0.01",
                          "--out", "{out}/map.csv", "--plot", "{out}/fig_crack_map.png", "-q"),
                         ("fig_crack_map.png",),
                         ("natmetric", "crack-map", "--strength", "0.3", "--dry-rate", "0.01",
                          "--out", "{out}/map.csv", "--plot", "{out}/fig_crack_map.png", "-q",
                          "--quick")),
    "crack-map-shake": Command(("natmetric", "crack-map", "--strength", "0.3", "--dry-rate",
                                "0.01", "--history", "shake", "--omega", "0.5", "--out",
                                "{out}/map_shake.csv", "--plot",
                                "{out}/fig_crack_map_shake.png", "-q"),
                               ("fig_crack_map_shake.png",),
                               ("natmetric", "crack-map", "--strength", "0.3", "--dry-rate",
                                "0.01", "--history", "shake", "--omega", "0.5", "--out",
                                "{out}/map_shake.csv", "--plot",
                                "{out}/fig_crack_map_shake.png", "-q", "--quick")),
    "convergence": Command(("natmetric", "convergence", "--plot", "{out}/fig_convergence.png"),
                           ("fig_convergence.png",), ()),
    "shear": Command(("natmetric", "shear", "--plot", "{out}/fig_shear.png"), ("fig_shear.png",)),
    "brick": Command(("natmetric", "brick", "--plot", "{out}/fig_h.png"), ("fig_h.png",)),
    "shake": Command(("python", "examples/shaken_layer.py", "--out", "{out}/fig_shake.png"),
                     ("fig_shake.png", "fig_shake.csv"),
                     ("python", "examples/shaken_layer.py", "--quick", "--out",
                      "{out}/fig_shake.png")),
    "slope3d-table": Command(("natmetric", "slope3d", "--table", "--plot", "{out}/fig_3d.png"),
                             ("fig_3d.png",),
                             ("natmetric", "slope3d", "--table", "--t-star", "10", "--t-end",
                              "20", "--plot", "{out}/fig_3d.png")),
    **{f"rheo-{p}": Command(("natmetric", "rheo", p, *extra, "--plot",
                             f"{{out}}/fig_rheo_{p}.png"),
                            (f"fig_rheo_{p}.png", *(("fig_rheo_laos_lissajous.png",)
                                                    if p == "laos" else ())))
       for p, extra in (("flow-curve", ()), ("startup", ("--rate", "0.1")),
                        ("creep", ("--stress", "0.4")), ("relax", ("--rate", "0.1")),
                        ("saos", ()), ("laos", ()))},
    "fit": Command(("natmetric", "fit", f"{EX}/flow.csv", f"{EX}/sweep.csv", "--json",
                    "--plot", "{out}/fig_rheo_fit.png"), ("fig_rheo_fit.png",),
                   ("natmetric", "fit", f"{EX}/flow.csv", "--plot", "{out}/fig_rheo_fit.png")),
    "fit-hb": Command(("natmetric", "fit", f"{EX}/herschel_bulkley.csv", "--plot",
                       "{out}/fig_rheo_fit_hb.png"), ("fig_rheo_fit_hb.png",)),
    "sweep-paper": Command(("natmetric", "sweep", "--preset", "paper", "--out", "{out}/s.csv",
                            "--jobs", "2", "-q")),
    "slope-h2": Command(("natmetric", "slope", "--h", "2", "--forcing", "0.6", "--yield", "0.3",
                         "--t-star", "50", "--t-end", "100", "--json")),
    "run-expA": Command(("natmetric", "run", "examples/slope_expA.py:scene", "--set", "h=2",
                         "--set", "forcing=0.6", "--set", "yield=0.3", "--set", "t_star=50",
                         "--set", "t_end=100", "--json")),
    "tutorial": Command(("python", "tools/tutorial_page.py", "--out", "{out}")),
    "predict": Command(("natmetric", "predict", "{fit}", "--history", "shake", "--amplitude",
                        "0.005", "--frequency", "4", "--thickness", "0.01", "--density", "1500",
                        "--duration", "1", "--dry-rate", "0.1", "--strength", "30")),
    "couette": Command(("natmetric", "couette", "--json")),
    "slump": Command(("natmetric", "slump", "--json", "--figure", "{out}/fig_slump.png"),
                     ("fig_slump.png",),
                     ("natmetric", "slump", "--t-end", "20", "--cells", "8", "--json",
                      "--figure", "{out}/fig_slump.png")),
    "layer2d": Command(("natmetric", "layer2d", "--json"), quick=()),
    "deposit": Command(("natmetric", "deposit", "--dry-rate", "0.01", "--strength", "0.13",
                        "--json", "--plot", "{out}/fig_deposit.png"), ("fig_deposit.png",),
                       ("natmetric", "deposit", "--t-end", "40", "--samples", "4", "--cells",
                        "4", "--plot", "{out}/fig_deposit.png")),
    "deposit-table": Command(("natmetric", "deposit-table", "--out", "{out}/table.csv", "-q"),
                             quick=()),
    "deposit-supply": Command(("natmetric", "deposit", "--history", "supply-cut", "--dry-rate",
                               "0.1", "--strength", "0.7", "--json", "--plot",
                               "{out}/fig_deposit_supply.png"), ("fig_deposit_supply.png",),
                              ("natmetric", "deposit", "--history", "supply-cut", "--cells",
                               "4", "--kappa", "200", "--t-end", "200", "--samples", "20",
                               "--plot", "{out}/fig_deposit_supply.png")),
    "deposit-supply-far": Command(("natmetric", "deposit", "--history", "supply-cut",
                                   "--cells", "30", "--gravity", "0.1532", "--angle", "0.9",
                                   "--kappa", "200", "--t-end", "110", "--samples", "11",
                                   "--json"), quick=()),
    "deposit-release4": Command(("natmetric", "deposit", "--cells", "4", "--json"), quick=()),
    "deposit-release-mean": Command(("natmetric", "deposit", "--wall-traction", "mean",
                                     "--json"), quick=()),
    "deposit-release4-mean": Command(("natmetric", "deposit", "--cells", "4",
                                      "--wall-traction", "mean", "--json"), quick=()),
    "deposit-release12-mean": Command(("natmetric", "deposit", "--cells", "12",
                                       "--wall-traction", "mean", "--json"), quick=()),
    "deposit-supply-drain": Command(("natmetric", "deposit", "--history", "supply-cut",
                                     "--t-end", "3000", "--samples", "300", "--json"),
                                    quick=()),
    "deposit-supply-drain8": Command(("natmetric", "deposit", "--history", "supply-cut",
                                      "--cells", "8", "--t-end", "3000", "--samples", "300",
                                      "--json"), quick=()),
    "deposit-supply-drain8-mean": Command(("natmetric", "deposit", "--history", "supply-cut",
                                           "--cells", "8", "--t-end", "3000", "--samples",
                                           "300", "--wall-traction", "mean", "--json"),
                                          quick=()),
    "deposit-supply-table": Command(("natmetric", "deposit-table", "--history", "supply-cut",
                                     "--out", "{out}/fed.csv", "--jobs", "2", "-q"),
                                    quick=()),
    "mutate": Command(("python", "tools/mutate.py"), quick=()),
}
#: the gallery: (title, figure file in docs/, the command that draws it), in page order
GALLERY: tuple[tuple[str, str, str], ...] = (
    ("Fig. E: the slope's profiles and max alpha", "fig_e.png", "slope-fig-e"),
    ("Fig. A1: steady alpha during forcing", "fig_a1.png", "paper"),
    ("Fig. A2: residual alpha", "fig_a2.png", "paper"),
    ("The memory phase diagram", "fig_crack_map.png", "crack-map"),
    ("The memory phase diagram of the shaken layer", "fig_crack_map_shake.png",
     "crack-map-shake"),
    ("The shaken layer", "fig_shake.png", "shake"),
    ("The 3-D slope", "fig_3d.png", "slope3d-table"),
    ("Simple shear against Bingham's law", "fig_shear.png", "shear"),
    ("Fig. H: Duran's brick", "fig_h.png", "brick"),
    ("Steady flow curve", "fig_rheo_flow-curve.png", "rheo-flow-curve"),
    ("Startup", "fig_rheo_startup.png", "rheo-startup"),
    ("Creep", "fig_rheo_creep.png", "rheo-creep"),
    ("Stress relaxation", "fig_rheo_relax.png", "rheo-relax"),
    ("SAOS", "fig_rheo_saos.png", "rheo-saos"),
    ("LAOS", "fig_rheo_laos.png", "rheo-laos"),
    ("Lissajous-Bowditch curves", "fig_rheo_laos_lissajous.png", "rheo-laos"),
    ("A fit to a flow curve and an amplitude sweep", "fig_rheo_fit.png", "fit"),
    ("A fit to data the model did not make", "fig_rheo_fit_hb.png", "fit-hb"),
    ("Convergence: error against cells and wall time", "fig_convergence.png", "convergence"),
    ("The slump to arrest against lubrication theory", "fig_slump.png", "slump"),
    ("A deposit on an incline: its residual tension and crack normals", "fig_deposit.png",
     "deposit"),
    ("A supply-fed layer, cut, drained and frozen: its residual tension and crack normals",
     "fig_deposit_supply.png", "deposit-supply"),
)
# fmt: on


def drawn(command: Command) -> tuple[str, ...]:
    """The files a command draws, relative to its output folder: its ``figures`` and every
    ``{out}/NAME.png`` of its arguments."""
    pngs = tuple(a.removeprefix("{out}/") for a in command.argv
                 if a.startswith("{out}/") and a.endswith(".png"))  # fmt: skip
    return tuple(dict.fromkeys((*command.figures, *pngs)))


def shown(argv: tuple[str, ...]) -> str:
    """A command as the pages show it: written files in the current folder, -q dropped."""
    words = [a.replace("{out}/", "").replace("{fit}", "fit.json") for a in argv if a != "-q"]
    return " ".join(words)


def seconds(value: float) -> str:
    """A measured time as the pages say it: 2 significant digits, at least whole seconds."""
    return f"{value:.1f} s" if value < 10 else f"{value:.0f} s"


def say(key: str, times: dict[str, float]) -> str:
    """The text of a marker: one command's time, or ``A..B`` a range over commands."""
    names = key.split(",")
    missing = [n for n in names if n not in times]
    if missing:
        raise KeyError(f"no measured time for {', '.join(missing)}")
    values = [times[n] for n in names]
    if len(values) == 1:
        return seconds(values[0])
    lo, hi = seconds(min(values)), seconds(max(values))
    return lo if lo == hi else f"{lo.removesuffix(' s')} to {hi}"


def _fit_file(where: Path) -> Path:
    """The worked example's fit file, made once for ``predict``."""
    path = where / "fit.json"
    if not path.exists():
        done = subprocess.run(["natmetric", "fit", f"{EX}/flow.csv", f"{EX}/sweep.csv",
                               "--json"], cwd=ROOT, capture_output=True, text=True)  # fmt: skip
        path.write_text(done.stdout)
    return path


def run(command: Command, out: Path, quick: bool = False) -> tuple[float, int]:
    """Run a command (its quick variant with ``quick``) with its outputs in ``out``: (wall
    seconds, exit status)."""
    argv = command.quick if quick and command.quick else command.argv
    fit = _fit_file(out) if "{fit}" in argv else None
    args = [a.format(out=out, fit=fit) for a in argv]
    if args[0] == "python":
        args[0] = sys.executable
    t0 = time.perf_counter()
    done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if done.returncode not in (0, 3):  # 3: fit's verdict on data the model did not make
        raise RuntimeError(f"{shown(argv)}: exit {done.returncode}: {done.stderr[-500:]}")
    return wall, done.returncode


def measure(only: list[str] | None = None) -> dict[str, float]:
    """Run every command (or those named), keep the times and copy the figures to docs/."""
    old = json.loads(TIMES.read_text()) if TIMES.exists() else {}
    times = dict(old.get("seconds", {}))
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        _fit_file(out)
        for name, command in COMMANDS.items():
            if only and name not in only:
                continue
            wall, _ = run(command, out)
            times[name] = round(wall, 2)
            print(f"{name}: {seconds(wall)}")
            for fig in drawn(command):
                shutil.copy(out / fig, DOCS / Path(fig).name)
    TIMES.write_text(json.dumps({
        "machine": f"{os.cpu_count()} cores, {platform.machine()}, Python "
                   f"{platform.python_version()}",
        "seconds": dict(sorted(times.items()))}, indent=1) + "\n")  # fmt: skip
    return times


def gallery(times: dict[str, float]) -> str:
    """The gallery page: every figure, the command that draws it and its measured time."""
    cores = os.cpu_count() or 1
    lines = ["# Gallery", "",
             "Every figure of the documentation, the command that draws it and the time "
             "that command took, measured by `python tools/timings.py measure` "
             f"(on {json.loads(TIMES.read_text())['machine'] if TIMES.exists() else cores}); "
             "the figures here are the ones those runs drew.", ""]  # fmt: skip
    for title, fig, name in GALLERY:
        argv = COMMANDS[name].argv
        lines += [f"## {title}", "", f"![{title}]({fig})", "", "```bash", shown(argv), "```", "",
                  f"Made in <!-- time:{name} -->{say(name, times)}<!-- /time -->.", ""]
    return "\n".join(lines)


def _filled(text: str, times: dict[str, float]) -> str:
    return MARKER.sub(lambda m: f"<!-- time:{m['key']} -->{say(m['key'], times)}<!-- /time -->",
                      text)  # fmt: skip


def write() -> None:
    """The measured numbers into the pages, and the gallery page."""
    times = json.loads(TIMES.read_text())["seconds"]
    GALLERY_PAGE.write_text(gallery(times))
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        new = _filled(text, times)
        if new != text:
            page.write_text(new, encoding="utf-8")
            print(f"wrote {_name(page)}")


def _name(page: Path) -> str:
    return str(page.relative_to(ROOT)) if page.is_relative_to(ROOT) else page.name


def problems() -> list[str]:
    """Where the pages disagree with the measured times (an empty list: nowhere)."""
    times = json.loads(TIMES.read_text())["seconds"]
    out = []
    if not GALLERY_PAGE.exists() or GALLERY_PAGE.read_text() != gallery(times):
        out.append("docs/gallery.md is not the gallery of COMMANDS and the measured times")
    for page in PAGES:
        for m in MARKER.finditer(page.read_text(encoding="utf-8")):
            try:
                want = say(m["key"], times)
            except KeyError as exc:
                out.append(f"{_name(page)}: {exc}")
                continue
            if m["text"] != want:
                out.append(f"{_name(page)}: {m['key']} says {m['text']!r}, "
                           f"measured {want!r}")  # fmt: skip
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    m = sub.add_parser("measure", help="run each documented command and time it")
    m.add_argument("--only", nargs="+", choices=list(COMMANDS))
    sub.add_parser("write", help="write the measured numbers into the pages")
    sub.add_parser("check", help="exit 1 where a page disagrees with the measured times")
    args = parser.parse_args(argv)
    if args.command == "measure":
        measure(args.only)
        write()
        return 0
    if args.command == "write":
        write()
        return 0
    bad = problems()
    print("\n".join(bad) or "every timing is the measured one")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
