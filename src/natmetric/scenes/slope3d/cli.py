"""The 3-D slope's subcommand: slope3d."""

from __future__ import annotations

import argparse

from natmetric.studies.figures import plot_target, save
from natmetric.studies.flags import Idle, declare
from natmetric.studies.layer import case_arguments, case_from


def fmt(v) -> str:
    """A table cell: six significant digits, or null."""
    return "null" if v is None else f"{v:.6g}"


def cmd_slope3d(args: argparse.Namespace) -> int:
    from natmetric.numerics.windows import json_text
    from natmetric.scenes.slope3d.flow import run_slope3d, table

    if args.plot:
        plot_target(args.plot)
    if args.table:
        rows = table(lambda f, y: case_from(args, forcing=f, yield_=y))
        if args.plot:
            from natmetric.scenes.slope3d.figures import fig_3d

            save(fig_3d(rows), args.plot)
        if args.json:
            print(json_text(rows))
        else:
            keys = ("yield", "x", "n1_residual_wall", "n2_residual_wall", "alpha3_wall_forced",
                    "alpha3_steady", "alpha2_wall_forced", "alpha3_wall_residual",
                    "alpha2_wall_residual", "n1_2d_wall")  # fmt: skip
            print(" ".join(f"{k:>20}" for k in keys))
            for r in rows:
                print(" ".join(f"{fmt(r[k]):>20}" for k in keys))
        return 0
    summary = run_slope3d(case_from(args)).summary()
    if args.json:
        print(json_text(summary))
    else:
        for key, value in summary.items():
            print(f"{key:>22}: {value}")
    return 0


def add_commands(sub) -> None:
    """Add ``slope3d`` to the command line's subparsers."""
    s3 = sub.add_parser("slope3d", help="the 3-D slope: residual normal-stress differences")
    case_arguments(s3, defaults={"h": 2.0}, unless={"forcing": "--table", "yield_": "--table"})
    s3.add_argument("--table", action="store_true", help="sweep forcing and yield (figure data)")
    s3.add_argument("--json", action="store_true", help="print one JSON object (--table: a list)")
    s3.add_argument("--plot", metavar="FILE",
                    help="with --table: draw the figure to FILE, PNG (default: none)")
    s3.set_defaults(func=cmd_slope3d)
    declare(s3, Idle(("--forcing", "--yield"), lambda a: a.table,
                     "with --table: the table runs its own forcings and yields"),
            Idle(("--plot",), lambda a: not a.table,
                 "without --table: it draws the table's figure (add --table)"))  # fmt: skip
