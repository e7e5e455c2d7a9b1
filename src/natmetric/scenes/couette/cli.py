"""Plane Couette flow's subcommand: couette."""

from __future__ import annotations

import argparse
import json


def cmd_couette(args: argparse.Namespace) -> int:
    from natmetric.scenes.couette.flow import run_couette

    result = run_couette(args.h, args.speed, args.yield_, t_end=args.t_end, cells=args.cells)
    summary = result.summary()
    if args.json:
        print(json.dumps(summary))
    else:
        for key, value in summary.items():
            print(f"{key:>18}: {value}")
    return 0


def add_commands(sub) -> None:
    """Add ``couette`` to the command line's subparsers."""
    from natmetric.numerics.problem import DEFAULT_CELLS, MAX_CELLS, MIN_CELLS
    from natmetric.scenes.couette.params import PARAMS

    co = sub.add_parser("couette", help="plane Couette flow: the steady stress against the "
                                        "flow curve at the rate V/H")  # fmt: skip
    co.add_argument("--h", type=float, default=PARAMS["h"].default, help=PARAMS["h"].describe())
    co.add_argument("--speed", type=float, default=PARAMS["speed"].default,
                    help=PARAMS["speed"].describe())  # fmt: skip
    co.add_argument("--yield", dest="yield_", type=float, default=PARAMS["yield"].default,
                    help=PARAMS["yield"].describe())  # fmt: skip
    co.add_argument("--t-end", type=float, default=PARAMS["t_end"].default,
                    help=PARAMS["t_end"].describe())  # fmt: skip
    co.add_argument("--cells", type=int, default=DEFAULT_CELLS,
                    help=f"cells across the gap, in [{MIN_CELLS}, {MAX_CELLS}] (default "
                         f"{DEFAULT_CELLS})")  # fmt: skip
    co.add_argument("--json", action="store_true", help="print one JSON object")
    co.set_defaults(func=cmd_couette, flag_aliases={"yield": "yield_"})
