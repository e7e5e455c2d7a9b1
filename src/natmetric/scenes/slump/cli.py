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
    material, density = _material(args)
    result = run_slump(args.h, args.width, args.gravity, args.yield_, kappa=args.kappa,
                       slip=args.slip, t_end=args.t_end, cells=args.cells,
                       samples=args.samples)  # fmt: skip
    if args.out:
        from natmetric.studies.dataset import to_netcdf

        to_netcdf(result.to_dataset(material, density), args.out)
    if args.figure:
        from natmetric.scenes.slump.figures import slump_figure

        slump_figure(result, args.figure)
    from natmetric.studies.flags import print_summary

    return print_summary(result.summary(material, density), args.json)


def _material(args: argparse.Namespace):
    """A block in metres of a fit's material (``--fit``, ``--density``, ``--height-m``,
    ``--half-width-m``), converted into the model's h, width, gravity and yield on
    ``args``; (material, density), or (None, None) in model units."""
    from natmetric.errors import NatmetricInputError
    from natmetric.studies.units import read_material

    metres = (args.height_m, args.half_width_m)
    if args.fit is None:  # (metres without a fit are refused as idle flags)
        return None, None
    if args.density is None or any(m is None for m in metres):
        raise NatmetricInputError("a block in metres needs --density, --height-m and "
                                  "--half-width-m with --fit", ("density", "height_m"))
    from natmetric.scenes.slump.flow import model_inputs

    material = read_material(args.fit).material
    for k, v in model_inputs(material, args.density, *metres).items():
        setattr(args, k, v)
    return material, args.density


def add_commands(sub) -> None:
    """Add ``slump`` to the command line's subparsers."""
    from natmetric.numerics.problem import (
        DEFAULT_CELLS_2D,
        DEFAULT_SAMPLES,
        MAX_CELLS_2D,
        MIN_CELLS_2D,
    )
    from natmetric.scenes.slump.params import PARAMS
    from natmetric.studies.flags import Idle, declare, param_arguments

    sl = sub.add_parser("slump", help="a block of paste slumps on a wall: its arrested deposit "
                                      "against lubrication theory")  # fmt: skip
    param_arguments(sl, PARAMS, PARAMS)
    sl.add_argument("--cells", type=int, default=DEFAULT_CELLS_2D,
                    help=f"grid cells across the height, in [{MIN_CELLS_2D}, {MAX_CELLS_2D}] "
                         f"(default {DEFAULT_CELLS_2D})")  # fmt: skip
    sl.add_argument("--samples", type=int, default=DEFAULT_SAMPLES,
                    help=f"output times, in [2, 100000] (default {DEFAULT_SAMPLES})")
    sl.add_argument("--fit", metavar="FIT.json", default=None,
                    help="a fit's material (natmetric fit --json): the block is then given "
                         "in metres (--height-m, --half-width-m) with --density, and the "
                         "results are in SI units too (default: model units)")  # fmt: skip
    sl.add_argument("--density", type=float, default=None,
                    help="the paste's density, kg/m^3, > 0 (with --fit; default: none)")
    sl.add_argument("--height-m", type=float, default=None,
                    help="the block's height H0 in metres, > 0 (with --fit; default: none)")
    sl.add_argument("--half-width-m", type=float, default=None,
                    help="the block's half-width L0 in metres, > 0 (with --fit; default: none)")
    sl.add_argument("--out", help="write the run as a netCDF file (default: none)")
    sl.add_argument("--figure",
                    help="draw the deposit and its history to this file (default: none)")
    sl.add_argument("--json", action="store_true", help="print one JSON object")
    sl.set_defaults(func=cmd_slump, flag_aliases={"yield": "yield_"})
    declare(sl, Idle(("--h", "--width", "--gravity", "--yield"), lambda a: a.fit is not None,
                     "with --fit: the block is given in metres (--height-m, --half-width-m) "
                     "and the material is the fit's"),
            Idle(("--density", "--height-m", "--half-width-m"), lambda a: a.fit is None,
                 "without --fit: metres convert with a fit's material"))  # fmt: skip
