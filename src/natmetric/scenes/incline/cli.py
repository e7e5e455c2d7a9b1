"""The incline's subcommand: incline."""

from __future__ import annotations

import argparse


def cmd_incline(args: argparse.Namespace) -> int:
    from natmetric.scenes.incline.flow import run_incline
    from natmetric.studies.dataset import check_output

    if args.out:  # checked before anything runs
        check_output(args.out, (".nc",), "--out")
    from natmetric.studies.flags import metres_inputs, print_summary

    material, density = metres_inputs(args)
    result = run_incline(args.h, args.length, args.gravity, args.angle, args.yield_,
                         kappa=args.kappa, slip=args.slip, t_end=args.t_end, cells=args.cells,
                         samples=args.samples, reach=args.reach)  # fmt: skip
    if args.out:
        from natmetric.studies.dataset import to_netcdf

        to_netcdf(result.to_dataset(material, density), args.out)
    return print_summary(result.summary(material, density), args.json)


def add_commands(sub) -> None:
    """Add ``incline`` to the command line's subparsers."""
    from natmetric.numerics.problem import DEFAULT_SAMPLES, MAX_CELLS_2D, MIN_CELLS_2D
    from natmetric.scenes.incline.params import PARAMS
    from natmetric.studies.flags import metres_arguments, param_arguments

    ic = sub.add_parser("incline", help="a finite layer on an incline thins and stops: its "
                                        "thickness against its yield thickness")  # fmt: skip
    param_arguments(ic, PARAMS, PARAMS)
    ic.add_argument("--cells", type=int, default=8,
                    help=f"grid cells across the thickness, in [{MIN_CELLS_2D}, {MAX_CELLS_2D}] "
                         "(default 8)")  # fmt: skip
    ic.add_argument("--samples", type=int, default=DEFAULT_SAMPLES,
                    help=f"output times, in [2, 100000] (default {DEFAULT_SAMPLES})")
    ic.add_argument("--reach", type=float, default=None,
                    help="how far (l0) the grid extends beyond the layer's initial front, in "
                         "(0, 1e4] (default: 1.5 times its growth to H_f, plus 4 H0)")
    metres_arguments(ic, {"h": ("thickness", "the layer's thickness H0"),
                          "length": ("length", "the layer's length")}, "layer", PARAMS)
    ic.add_argument("--out", help="write the run as a netCDF file (default: none)")
    ic.add_argument("--json", action="store_true", help="print one JSON object")
    ic.set_defaults(func=cmd_incline, flag_aliases={"yield": "yield_"})
