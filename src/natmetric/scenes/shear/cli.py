"""Simple shear's subcommand: shear."""

from __future__ import annotations

import argparse
import math

from natmetric.errors import NatmetricInputError
from natmetric.studies.figures import plot_target, save


def cmd_shear(args: argparse.Namespace) -> int:
    from natmetric.numerics.windows import json_text
    from natmetric.scenes.shear.flow import bingham_table, run_shear

    if args.stress is not None and (args.rate is not None or args.table):
        raise NatmetricInputError("--stress imposes the stress: give it without --rate or --table")
    if args.table and args.rate is not None:
        raise NatmetricInputError("--table runs its own range of rates: give it without --rate")
    rate = 0.1 if args.rate is None else args.rate
    if args.plot:
        plot_target(args.plot)
        from natmetric.scenes.shear.figures import fig_shear
        from natmetric.scenes.shear.flow import run_stress

        stresses = [run_stress(0.6 * k / 40, args.yield_) for k in range(41)]
        fig = fig_shear(stresses, bingham_table(args.yield_, rates=(0.01, 0.03, 0.1, 0.2, 0.3)))
        save(fig, args.plot)
    if args.stress is not None:
        from natmetric.scenes.shear.flow import run_stress

        r = run_stress(args.stress, args.yield_)
        print(json_text(r.summary()) if args.json else r.summary())
        return 0
    results = bingham_table(args.yield_) if args.table else [run_shear(rate, args.yield_)]
    if args.json:
        out = [r.summary() for r in results]
        print(json_text(out if args.table else out[0]))
        return 0
    print(
        f"{'rate':>8} {'steady':>6} {'sigma~':>9} {'sqrt(Eps)':>9} {'nu sqrt(Eps)/rate-1':>20}"
        f" {'Eps/sigma~^2':>12}"
    )
    for r in results:
        if r.sigma is None:
            print(f"{r.shear_rate:8.3g} {r.status}")
            continue
        print(
            f"{r.shear_rate:8.3g} {r.steady!s:>6} {r.sigma:9.5f} {math.sqrt(r.eps):9.5f} "
            f"{r.bingham_deviation:20.4f} {r.eps_over_sigma2:12.4f}"
        )
    return 0


def add_commands(sub) -> None:
    """Add ``shear`` to the command line's subparsers."""
    sh = sub.add_parser("shear", help="steady simple shear against Bingham's law")
    sh.add_argument("--rate", type=float, default=None,
                    help="shear rate, 1/tau0, > 0 (default 0.1; not with --stress or "
                         "--table)")  # fmt: skip
    sh.add_argument("--yield", dest="yield_", type=float, default=0.3,
                    help="yield stress, sigma_Y/S, in [0, 1) (default 0.3)")  # fmt: skip
    sh.add_argument(
        "--table",
        action="store_true",
        help="a range of rates (where Eps ~ sigma^2/S^2 stops holding)",
    )
    sh.add_argument(
        "--stress",
        type=float,
        default=None,
        help="impose this shear stress, sigma_xz/S, in [0, 1), instead of a rate "
        "(default: a rate)",
    )
    sh.add_argument("--plot", metavar="FILE",
                    help="draw the flow curve to FILE, PNG (default: none)")
    sh.add_argument("--json", action="store_true", help="JSON output")
    sh.set_defaults(func=cmd_shear, flag_aliases={"shear_rate": "rate"})
