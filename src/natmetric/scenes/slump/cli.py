"""The slump's subcommand: slump."""

from __future__ import annotations

import argparse


def cmd_slump(args: argparse.Namespace) -> int:
    from natmetric.scenes.slump.flow import run_slump
    from natmetric.studies.dataset import check_output

    if args.out:  # checked before anything runs
        check_output(args.out, (".nc",), "--out")
    if args.figure:
        check_output(args.figure, (".png", ".pdf", ".svg"), "--figure")
    from natmetric.studies.flags import metres_inputs, print_summary

    material, density = metres_inputs(args)
    result = run_slump(args.h, args.width, args.gravity, args.yield_, kappa=args.kappa,
                       slip=args.slip, t_end=args.t_end, cells=args.cells,
                       samples=args.samples)  # fmt: skip
    if args.out:
        from natmetric.studies.dataset import to_netcdf

        to_netcdf(result.to_dataset(material, density), args.out)
    if args.figure:
        from natmetric.scenes.slump.figures import slump_figure

        slump_figure(result, args.figure)
    return print_summary(result.summary(material, density), args.json)


def add_commands(sub) -> None:
    """Add ``slump`` to the command line's subparsers."""
    from natmetric.numerics.problem import (
        DEFAULT_CELLS_2D,
        DEFAULT_SAMPLES,
        MAX_CELLS_2D,
        MIN_CELLS_2D,
    )
    from natmetric.scenes.slump.params import PARAMS
    from natmetric.studies.flags import metres_arguments, param_arguments

    sl = sub.add_parser("slump", help="a block of paste slumps on a wall: its arrested deposit "
                                      "against lubrication theory")  # fmt: skip
    param_arguments(sl, PARAMS, PARAMS)
    sl.add_argument("--cells", type=int, default=DEFAULT_CELLS_2D,
                    help=f"grid cells across the height, in [{MIN_CELLS_2D}, {MAX_CELLS_2D}] "
                         f"(default {DEFAULT_CELLS_2D})")  # fmt: skip
    sl.add_argument("--samples", type=int, default=DEFAULT_SAMPLES,
                    help=f"output times, in [2, 100000] (default {DEFAULT_SAMPLES})")
    metres_arguments(sl, {"h": ("height", "the block's height H0"),
                          "width": ("half-width", "the block's half-width L0")},
                     "block", PARAMS)
    sl.add_argument("--out", help="write the run as a netCDF file (default: none)")
    sl.add_argument("--figure",
                    help="draw the deposit and its history to this file (default: none)")
    sl.add_argument("--json", action="store_true", help="print one JSON object")
    sl.set_defaults(func=cmd_slump, flag_aliases={"yield": "yield_"})
