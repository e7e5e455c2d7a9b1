"""The periodic layer's subcommand: layer2d."""

from __future__ import annotations

import argparse


def cmd_layer2d(args: argparse.Namespace) -> int:
    from natmetric.scenes.layer2d.flow import run_layer2d

    result = run_layer2d(args.h, args.forcing, args.yield_, args.t_star, columns=args.columns,
                         cells=args.cells, kappa=args.kappa, t_end=args.t_end)  # fmt: skip
    from natmetric.studies.flags import print_summary

    return print_summary(result.summary(), args.json)


def add_commands(sub) -> None:
    """Add ``layer2d`` to the command line's subparsers."""
    from natmetric.numerics.problem import MAX_CELLS_2D, MIN_CELLS_2D
    from natmetric.scenes.layer2d.params import PARAMS
    from natmetric.studies.flags import param_arguments

    ly = sub.add_parser("layer2d", help="the slope's layer on the 2-D solver against the 1-D "
                                        "column (Fig. E's observables)")  # fmt: skip
    param_arguments(ly, PARAMS, ("h", "forcing", "yield", "t_star", "kappa", "t_end"))
    ly.add_argument("--cells", type=int, default=90,
                    help=f"cells across the layer, in [{MIN_CELLS_2D}, {MAX_CELLS_2D}] "
                         "(default 90)")  # fmt: skip
    ly.add_argument("--columns", type=int, default=8,
                    help="label columns along the period, in [1, 1000] (default 8)")
    ly.add_argument("--json", action="store_true", help="print one JSON object")
    ly.set_defaults(func=cmd_layer2d, flag_aliases={"yield": "yield_"})
