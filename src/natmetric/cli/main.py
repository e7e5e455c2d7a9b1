"""The ``natmetric`` command line: a thin layer over the Python API.

Commands of every scene (SCENE: a registered name, module:NAME or path/to/file.py:NAME):
  natmetric verify [--topic NAME ...] [--latex] [--brief] [--jobs N] [--list]
      run the derivation checks of derivations/ and print each by its paper label.
  natmetric codegen [--check] | natmetric codegen SCENE [--out DIR]
      regenerate the committed kernels (or fail if they are stale); or write a scene's.
  natmetric derive SCENE [--json | --latex]
      the scene's law as derived, with every check it passed.
  natmetric run SCENE --set NAME=VALUE ... [--t-end T] [--cells N] [--json]
      integrate a scene and report its status, regime and observables.
Each registered scene adds its own subcommands (slope, sweep, paper, slope3d, shear, ...).
"""

from __future__ import annotations

import argparse
import logging
import os
import re
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from natmetric.errors import NatmetricInputError
from natmetric.numerics.problem import DEFAULT_CFL


def cmd_verify(args: argparse.Namespace) -> int:
    from natmetric.derivations import runner

    if args.list:
        print("\n".join(runner.listing()))
        return 0
    t0 = time.perf_counter()
    summary: list[tuple[str, str, bool, float]] = []
    for name, text, rows in runner.run_topics(args.topic, not args.brief, args.latex, args.jobs):
        print(text, end="", flush=True)
        summary += [(name, *row) for row in rows]
    wall = time.perf_counter() - t0
    failed = [s for s in summary if not s[2]]
    print("\n== summary ==")
    for topic, label, ok, sec in summary:
        print(f"  {'PASS' if ok else 'FAIL'}  {label:<22} {topic:<16} {sec:7.2f} s")
    print(
        f"{len(summary) - len(failed)} passed, {len(failed)} failed "
        f"in {wall:.1f} s wall ({args.jobs} job{'s' if args.jobs > 1 else ''})"
    )
    return 1 if failed else 0


def _scene(spec: str):
    from natmetric.declaration.registry import get_scene

    return get_scene(spec)


def _settings(pairs: Sequence[str]) -> dict[str, float]:
    """``--set NAME=VALUE`` pairs as numbers (read with float(), never evaluated)."""
    out: dict[str, float] = {}
    for pair in pairs:
        name, eq, value = pair.partition("=")
        if not eq or not name.strip():
            raise NatmetricInputError(f"--set expects NAME=VALUE, got {pair!r}")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise NatmetricInputError(f"--set {name.strip()}: {value!r} is not a number") from None
    return out


def _is_homogeneous(args: argparse.Namespace) -> bool:
    """Whether ``args.scene`` is a homogeneous scene (no column: no cells, no Courant number)."""
    return not _scene(args.scene).depends_on


def cmd_run(args: argparse.Namespace) -> int:
    from natmetric.numerics.windows import json_text
    from natmetric.studies.dataset import check_output
    from natmetric.studies.run import run
    from natmetric.studies.units import material_from

    scene = _scene(args.scene)
    settings = _settings(args.set or [])
    if args.save:
        check_output(args.save, (".nc",), "--save")
    args.yield_ = None
    material, density = material_from(args)
    if material is not None:
        if "yield" in settings:
            raise NatmetricInputError("--set yield and --fit both give sigma_Y/S: give one")
        if "yield" in scene.params:
            settings["yield"] = material.yield_
    cfl = DEFAULT_CFL if args.cfl is None else args.cfl
    result = run(scene, settings, args.t_end, args.cells, cfl, args.scene)
    if args.save:
        from natmetric.studies.dataset import to_netcdf

        logging.getLogger("natmetric").info(
            "wrote %s", to_netcdf(result.to_dataset(material, density), args.save))
    summary = result.summary()
    if args.json:
        print(json_text(summary, indent=2))
        return 0
    for key, value in summary.items():
        print(f"{key:>24}: {value}")
    return 0


def _derive_scene(args: argparse.Namespace) -> int:
    from natmetric.declaration.law import derive
    from natmetric.numerics.windows import json_text

    law = derive(_scene(args.scene))
    if args.json:
        print(json_text(law.as_json(), indent=2))
    else:
        print("\n".join(law.report(args.latex)))
    return 0


def _folder_for(out: Path) -> Path:
    """``codegen --out DIR`` checked before anything is derived: DIR is a folder, or can be
    made one (no file on its path), and writable."""
    for part in (out, *out.parents):
        if part.exists():
            if not part.is_dir():
                what = "is a file" if part == out else f"is under the file {part}"
                raise NatmetricInputError(f"--out {out} {what}; give a folder")
            if not os.access(part, os.W_OK):
                raise NatmetricInputError(f"--out {out}: the folder {part} is not writable")
            return out
    return out


def cmd_codegen(args: argparse.Namespace) -> int:
    from natmetric.codegen import committed
    from natmetric.declaration.registry import committed_targets

    if args.scene:
        from natmetric.codegen.build import build, write

        scene = _scene(args.scene)
        if args.check:
            raise NatmetricInputError("--check applies to the built-in kernels, not to SCENE")
        if args.out:
            out = _folder_for(Path(args.out))
            print(f"wrote {write(scene, out, args.scene)}")
        else:
            print(f"built {build(scene, args.scene).__file__}")
        return 0
    if args.out:
        raise NatmetricInputError("--out needs a SCENE (the built-in kernels live in the package)")
    if args.check:
        bad = committed.stale(committed.targets(committed_targets()))
        if bad:
            print(
                f"stale generated code: {', '.join(bad)}; run `natmetric codegen`", file=sys.stderr
            )
            return 1
        print("generated code is fresh: " + ", ".join(m for m, _ in committed_targets()))
        return 0
    for path in committed.write_all(committed.targets(committed_targets())):
        print(f"wrote {path}")
    return 0


def cmd_derive(args: argparse.Namespace) -> int:
    if args.json and args.latex:
        raise NatmetricInputError("--json and --latex are two formats: give one")
    from natmetric.declaration.registry import entries

    entry = entries().get(args.scene)
    if entry is not None and entry.derive:  # the scene's own derivation (e.g. the paper's)
        return entry.derive(args)
    return _derive_scene(args)


def build_parser() -> argparse.ArgumentParser:
    from natmetric.numerics.problem import MAX_CELLS, MIN_CELLS
    from natmetric.studies.executors import jobs_arg
    from natmetric.studies.flags import Idle, declare
    from natmetric.studies.layer import CELLS
    from natmetric.studies.units import material_arguments
    from natmetric.version import __version__

    parser = argparse.ArgumentParser(
        prog="natmetric", description="Lagrangian continuum mechanics on a relaxing natural metric."
    )
    parser.add_argument("--version", action="version", version=f"natmetric {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    v = sub.add_parser("verify", help="check every derivation of the paper, by equation label")
    v.add_argument("--topic", action="append",
                   help="run only this topic, repeatable (default: every topic; --list "
                        "names them)")  # fmt: skip
    v.add_argument("--latex", action="store_true", help="print derived forms as LaTeX")
    v.add_argument("--brief", action="store_true", help="do not print the derived forms")
    v.add_argument(
        "--jobs",
        type=jobs_arg,
        default=min(2, os.cpu_count() or 1),
        help="topics run in parallel processes, an integer >= 1 (default: up to 2)",
    )
    v.add_argument("--list", action="store_true", help="list topics and checks, run nothing")
    v.set_defaults(func=cmd_verify)
    declare(v, Idle(("--topic", "--latex", "--brief", "--jobs"), lambda a: a.list,
                    "with --list: it lists the topics and checks and runs nothing"),
            Idle(("--latex",), lambda a: a.brief,
                 "with --brief: the derived forms are not printed"))  # fmt: skip

    c = sub.add_parser("codegen", help="regenerate the generated kernels from the symbolic core")
    c.add_argument(
        "--check",
        action="store_true",
        help="exit 1 if the committed generated code is stale; write nothing",
    )
    c.add_argument("scene", nargs="?", help="a scene: NAME, module:NAME or file.py:NAME")
    c.add_argument("--out", metavar="DIR",
                   help="with SCENE: write the scene's module to DIR (default: the per-user "
                        "cache)")  # fmt: skip
    c.set_defaults(func=cmd_codegen)

    d = sub.add_parser("derive", help="print a scene's reduced system as derived")
    d.add_argument("scene", help="slope, or a scene: NAME, module:NAME or file.py:NAME")
    d.add_argument("--json", action="store_true", help="one JSON object, sympy-parsable strings")
    d.add_argument("--latex", action="store_true", help="LaTeX instead of plain text")
    d.set_defaults(func=cmd_derive)

    ru = sub.add_parser("run", help="integrate any scene (registered, module:NAME, file.py:NAME)")
    ru.add_argument("scene", help="a scene: NAME, module:NAME or path/to/file.py:NAME")
    ru.add_argument("--set", action="append", metavar="NAME=VALUE",
                    help="a parameter value in the range the scene declares, repeatable "
                         "(default: the declared defaults)")  # fmt: skip
    ru.add_argument("--t-end", type=float, default=None,
                    help="end time, tau0, in (0, 1e6] (default: the scene's t_end)")  # fmt: skip
    ru.add_argument("--cells", type=int, default=None,
                    help=f"cells across a column, in [{MIN_CELLS}, {MAX_CELLS}] (default "
                         f"{CELLS.default}; column scenes only)")  # fmt: skip
    ru.add_argument("--cfl", type=float, default=None,
                    help=f"Courant number of a column, in (0, 1] (default {DEFAULT_CFL}; "
                         "column scenes only)")  # fmt: skip
    ru.add_argument("--json", action="store_true", help="print one JSON object")
    ru.add_argument("--save", metavar="FILE.nc",
                    help="write the run as NetCDF with CF-1.10 metadata (an existing "
                         "FILE is replaced whole; default: no file)")  # fmt: skip
    material_arguments(ru, yield_flag="--set yield=...")
    ru.set_defaults(func=cmd_run)
    declare(ru, Idle(("--cells", "--cfl"), _is_homogeneous,
                     "for a homogeneous scene: it has no column"),
            Idle(("--density",), lambda a: not a.save, "without --save: lengths in SI units "
                 "are written to the NetCDF file only"))  # fmt: skip

    from natmetric.declaration.registry import entries

    for entry in entries().values():  # each scene adds its own subcommands
        if entry.commands:
            entry.commands(sub)
    for command in sub.choices.values():  # -q / -v on every command
        command.set_defaults(command_parser=command)  # errors are said in its flags
        quiet = command.add_mutually_exclusive_group()
        quiet.add_argument(
            "-q",
            "--quiet",
            action="count",
            default=0,
            help="print only the results and warnings (no progress)",
        )
        quiet.add_argument("-v", "--verbose", action="count", default=0,
                           help="say more about what is done")  # fmt: skip
    return parser


def in_flags(exc: NatmetricInputError, parser: argparse.ArgumentParser, aliases=None) -> str:
    """The error's message with each parameter it names (its Python name) said as the
    command's flag: ``yield_`` -> ``--yield``; ``aliases`` maps a Python name to the
    flag's dest where they differ (``shear_rate`` -> ``rate``)."""
    aliases = aliases or {}
    flags = {a.dest: max(a.option_strings, key=len)
             for a in parser._actions if a.option_strings}  # fmt: skip
    text = str(exc)
    for name in exc.parameters:
        flag = flags.get(aliases.get(name, name))
        if flag:
            # a name, not part of a word, a flag or an extra ("natmetric[parquet]")
            text = re.sub(rf"(?<![\w\-\[]){re.escape(name)}(?![\w\]])", flag, text)
    return text


def configure_logging(verbosity: int) -> None:
    """natmetric's log on stderr: warnings with -q, progress and notes by default, the
    details with -v."""
    level = {-1: logging.WARNING, 0: logging.INFO}.get(verbosity, logging.DEBUG)
    log = logging.getLogger("natmetric")
    log.handlers.clear()
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(message)s"))
    log.addHandler(handler)
    log.setLevel(level)
    log.propagate = False


def main(argv: Sequence[str] | None = None) -> int:
    from natmetric.studies.flags import refuse_empty, refuse_idle, typed_flags

    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) or a usage error (2), already printed
        return int(exc.code or 0)
    configure_logging(args.verbose - args.quiet if args.verbose or args.quiet else 0)
    try:
        args.typed = typed_flags(args.command_parser, argv)
        refuse_empty(args.command_parser, args)  # --save "" and the like
        refuse_idle(args, args.typed)  # a flag that would do nothing here
        return args.func(args)
    except NatmetricInputError as exc:  # bad input: exit 2, one line, nothing written
        text = in_flags(exc, args.command_parser, getattr(args, "flag_aliases", None))
        print(f"natmetric {args.command}: error: {text}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # Ctrl-C: exit 130, no traceback
        print(f"natmetric {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
