"""Duran's brick's subcommand: brick."""

from __future__ import annotations

import argparse

from natmetric.studies.figures import plot_target, save
from natmetric.studies.flags import Idle, declare


def cmd_brick(args: argparse.Namespace) -> int:
    from natmetric.numerics.windows import json_text
    from natmetric.scenes.brick.flow import VARIANTS, run_brick

    params = {
        k: v
        for k, v in (("tilt_rate", args.tilt_rate), ("mu_s", args.mu_s), ("T_Y", args.T_Y))
        if v is not None
    }
    variants = VARIANTS if args.variant == "all" else (args.variant,)
    if args.plot:
        plot_target(args.plot)
    results = [run_brick(v, **params) for v in variants]  # each uses the parameters it has
    if args.plot:
        from natmetric.scenes.brick.figures import fig_h

        save(fig_h(results), args.plot)
    if args.json:
        out = [r.summary() for r in results]
        print(json_text(out[0] if len(out) == 1 else out))
    else:
        for r in results:
            print(r.summary())
    return 0


def add_commands(sub) -> None:
    """Add ``brick`` to the command line's subparsers."""
    br = sub.add_parser("brick", help="Duran's brick on a slowly tilted slope (Fig. H)")
    from natmetric.scenes.brick.flow import DEFAULTS, RANGES

    def rng(name: str) -> str:
        lo, hi = RANGES[name]
        return f"in ({lo:g}, {hi:g}] (default {DEFAULTS[name]:g})"

    br.add_argument(
        "--variant",
        choices=("coulomb", "bingham", "unified", "all"),
        default="all",
        help="(a) coulomb, (b) bingham, (c) unified, or all (default all)",
    )
    br.add_argument("--tilt-rate", type=float, default=None,
                    help=f"tilt rate d theta/dt, rad per unit time, {rng('tilt_rate')}; "
                         "bingham and unified")  # fmt: skip
    br.add_argument("--mu-s", type=float, default=None,
                    help=f"static friction coefficient, {rng('mu_s')}; coulomb and "
                         "unified")  # fmt: skip
    br.add_argument("--T-Y", dest="T_Y", type=float, default=None,
                    help=f"yield tension of the Bingham-like element, in units of the "
                         f"brick's weight, {rng('T_Y')}; bingham")  # fmt: skip
    br.add_argument("--json", action="store_true", help="JSON output")
    br.add_argument("--plot", metavar="FILE", help="draw Fig. H to FILE, PNG (default: none)")
    br.set_defaults(func=cmd_brick)
    declare(br, Idle(("--tilt-rate",), lambda a: a.variant == "coulomb",
                     "with --variant coulomb: Coulomb's brick slips at tan(theta) = mu_s "
                     "whatever the tilt rate"),
            Idle(("--mu-s",), lambda a: a.variant == "bingham",
                 "with --variant bingham: the Bingham-like element has no static friction"),
            Idle(("--T-Y",), lambda a: a.variant in ("coulomb", "unified"),
                 "with --variant coulomb or unified: only the Bingham-like element has a "
                 "yield tension"))  # fmt: skip
