"""The periodic layer's subcommand: layer2d."""

from __future__ import annotations

import argparse

#: the range of the slope's angle (rad) for a layer given in metres
ANGLE_RANGE = "(0, 1.5]"


def cmd_layer2d(args: argparse.Namespace) -> int:
    from natmetric.scenes.layer2d.flow import incline_forcing, run_layer2d
    from natmetric.studies.flags import metres_inputs, print_summary

    material, density = metres_inputs(args, also=("angle",))
    if material is not None:
        from natmetric.errors import NatmetricInputError
        from natmetric.params import check_number

        angle = check_number("angle", args.angle, ANGLE_RANGE, "rad")
        args.forcing = incline_forcing(args.gravity, angle, args.h)
        if not args.forcing < 1.0:  # the model's shear stress cannot exceed about S
            raise NatmetricInputError(
                f"the layer in metres, with the fit's material, has the wall stress rho g "
                f"sin(theta) H = {args.forcing:g} S: at S or more the flow runs away (set by "
                "--density, --thickness-m and --angle)", ("density", "thickness_m", "angle"))
    result = run_layer2d(args.h, args.forcing, args.yield_, args.t_star, columns=args.columns,
                         cells=args.cells, kappa=args.kappa, t_end=args.t_end)  # fmt: skip
    return print_summary(result.summary(material, density), args.json)


def add_commands(sub) -> None:
    """Add ``layer2d`` to the command line's subparsers."""
    from natmetric.numerics.problem import MAX_CELLS_2D, MIN_CELLS_2D
    from natmetric.scenes.layer2d.params import PARAMS
    from natmetric.studies.flags import Idle, declare, metres_arguments, param_arguments

    ly = sub.add_parser("layer2d", help="the slope's layer on the 2-D solver against the 1-D "
                                        "column (Fig. E's observables)")  # fmt: skip
    param_arguments(ly, PARAMS, ("h", "forcing", "yield", "t_star", "kappa", "t_end"))
    ly.add_argument("--cells", type=int, default=90,
                    help=f"cells across the layer, in [{MIN_CELLS_2D}, {MAX_CELLS_2D}] "
                         "(default 90)")  # fmt: skip
    ly.add_argument("--columns", type=int, default=8,
                    help="label columns along the period, in [1, 1000] (default 8)")
    metres_arguments(ly, {"h": ("thickness", "the layer's thickness H")}, "layer", PARAMS,
                     replaced=("--forcing", "--yield"))
    ly.add_argument("--angle", type=float, default=None,
                    help=f"the slope's angle to the horizontal (rad), in {ANGLE_RANGE}, with "
                         "--fit: the forcing rho g sin(angle) H (default: none)")  # fmt: skip
    declare(ly, Idle(("--angle",), lambda a: a.fit is None,
                     "without --fit: the forcing is given by --forcing"))
    ly.add_argument("--json", action="store_true", help="print one JSON object")
    ly.set_defaults(func=cmd_layer2d, flag_aliases={"yield": "yield_"})
