"""The ``natmetric`` command line: a thin layer over the Python API.

Commands:
  natmetric verify [--topic NAME ...] [--latex] [--brief] [--jobs N] [--list]
      run the derivation checks of derivations/ and print each by its paper label.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import io
import os
import sys
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor

from natmetric.errors import NatmetricInputError


def _topics() -> tuple[str, ...]:
    from natmetric.derivations import TOPICS

    return TOPICS


def _run_topic(name: str, show: bool, latex: bool) -> tuple[str, list[tuple[str, bool, float]]]:
    """Run one topic in this process; return its printed report and (label, ok, seconds)."""
    from natmetric.verification import Printer

    module = importlib.import_module(f"natmetric.derivations.{name}")
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        results = module.topic.run(Printer(show=show, latex=latex))
    return buf.getvalue(), [(r.label, r.passed, r.seconds) for r in results]


def cmd_verify(args: argparse.Namespace) -> int:
    topics = _topics()
    if args.list:
        for name in topics:
            module = importlib.import_module(f"natmetric.derivations.{name}")
            print(f"{name}: {module.topic.title}")
            for c in module.topic.checks:
                print(f"    {c.label:<20} {c.title}")
        return 0
    chosen = args.topic or list(topics)
    unknown = [t for t in chosen if t not in topics]
    if unknown:
        raise NatmetricInputError(
            f"--topic: unknown topic(s) {', '.join(unknown)}; valid: {', '.join(topics)}"
        )
    if args.jobs < 1:
        raise NatmetricInputError(f"--jobs must be >= 1, got {args.jobs}")
    t0 = time.perf_counter()
    summary: list[tuple[str, str, bool, float]] = []
    show = not args.brief
    if args.jobs == 1 or len(chosen) == 1:
        outcomes = (_run_topic(name, show, args.latex) for name in chosen)
        for name, (text, rows) in zip(chosen, outcomes, strict=True):
            print(text, end="", flush=True)
            summary += [(name, *row) for row in rows]
    else:
        with ProcessPoolExecutor(max_workers=args.jobs) as pool:
            futures = [pool.submit(_run_topic, name, show, args.latex) for name in chosen]
            for name, fut in zip(chosen, futures, strict=True):
                text, rows = fut.result()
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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="natmetric", description="Lagrangian continuum mechanics on a relaxing natural metric."
    )
    sub = parser.add_subparsers(dest="command", required=True)
    v = sub.add_parser("verify", help="check every derivation of the paper, by equation label")
    v.add_argument("--topic", action="append", help="run only this topic (repeatable)")
    v.add_argument("--latex", action="store_true", help="print derived forms as LaTeX")
    v.add_argument("--brief", action="store_true", help="do not print the derived forms")
    v.add_argument(
        "--jobs",
        type=int,
        default=min(2, os.cpu_count() or 1),
        help="topics run in parallel processes (default: up to 2)",
    )
    v.add_argument("--list", action="store_true", help="list topics and checks, run nothing")
    v.set_defaults(func=cmd_verify)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except NatmetricInputError as exc:
        print(f"natmetric {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
