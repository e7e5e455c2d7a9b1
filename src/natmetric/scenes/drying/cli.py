"""The drying scene's subcommands: crack (one history, then the drying), crack-map and
predict (a fitted paste in an experiment)."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from natmetric.errors import NatmetricInputError
from natmetric.numerics.windows import json_text
from natmetric.studies.executors import jobs_arg
from natmetric.studies.figures import plot_target, save
from natmetric.studies.flags import Idle, declare
from natmetric.studies.plane import WALL_TRACTIONS

LOG = logging.getLogger(__name__)


def _drying_arguments(p: argparse.ArgumentParser, until: bool = True,
                      required: bool = True) -> None:  # fmt: skip
    """--dry-rate and --strength (both required, or with ``required`` False both optional:
    then the drying happens only when both are given), and --dry-until with ``until``."""
    need = "required" if required else "with the other, default: no drying"
    p.add_argument("--dry-rate", type=float, required=required, metavar="R",
                   help=f"isotropic contraction rate R of the natural metric, 1/tau0, > 0 "
                        f"({need})")  # fmt: skip
    p.add_argument("--strength", type=float, required=required, metavar="SC",
                   help="tensile strength sigma_c/S, > 0: cracks start where the largest "
                        f"in-plane tension reaches it ({need})")  # fmt: skip
    if until:
        p.add_argument("--dry-until", type=float, default=float("inf"), metavar="T",
                       help="the drying stops at T, tau0, > 0 (default: never)")  # fmt: skip


def cmd_crack(args: argparse.Namespace) -> int:
    from natmetric.scenes.drying.flow import DryingCase
    from natmetric.scenes.drying.history import crack
    from natmetric.studies.layer import case_from

    if args.plot:
        plot_target(args.plot)
    if args.history == "shake" and args.omega <= 0:
        raise NatmetricInputError("--history shake needs --omega W > 0 (the shaking frequency)")
    case = None if args.history == "rest" else case_from(args)
    drying = DryingCase(dry_rate=args.dry_rate, strength=args.strength, yield_=args.yield_,
                        stop=args.dry_until)  # fmt: skip
    result = crack(args.history, case, drying, along=args.along)
    if args.plot and result.drying is not None:
        from natmetric.scenes.drying.figures import onset

        save(onset(result.drying), args.plot)
    summary = result.summary()
    if args.json:
        print(json_text(summary))
    else:
        for key, value in summary.items():
            print(f"{key:>26}: {value}")
    return 0


def cmd_crack_map(args: argparse.Namespace) -> int:
    from natmetric.scenes.drying.study import map_cases, read_map, run_map, scaling
    from natmetric.studies.dataset import check_distinct
    from natmetric.studies.executors import check_scheduler
    from natmetric.studies.progress import progress_bar
    from natmetric.studies.sweeps import (
        check_fresh,
        checked_output,
        sweep_command,
        sweep_outputs,
    )

    out = checked_output(Path(args.out))
    check_fresh(out, args.resume, args.overwrite)
    check_distinct(sweep_outputs(out, {"--plot": args.plot}))
    if args.plot:
        plot_target(args.plot)
    if args.scheduler is not None:
        check_scheduler(args.scheduler)
    cases = map_cases(args.strength, args.dry_rate, history=args.history, h=args.h,
                     omega=args.omega, quick=args.quick)  # fmt: skip
    done, code = sweep_command("crack-map", out, lambda: run_map(
        cases, out, jobs=args.jobs, resume=args.resume, overwrite=args.overwrite,
        scheduler=args.scheduler,
        progress=None if args.quiet else progress_bar()))  # fmt: skip
    if code is not None:
        return code
    rows = read_map(out)
    if args.plot:
        from natmetric.scenes.drying.figures import crack_map

        save(crack_map(rows), args.plot)
    counts: dict[str, int] = {}
    for r in rows:
        counts[r["regime"] or r["status"]] = counts.get(r["regime"] or r["status"], 0) + 1
    print("regimes: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    for key, what in (("anisotropy_before_drying", "before drying"),
                      ("anisotropy_onset", "at the onset")):  # fmt: skip
        for x, fit in scaling(rows, key).items():
            print(f"x = {x:g}: anisotropy {what} ~ {fit['prefactor']:.3g} (sigma_Y/S)^"
                  f"{fit['power']:.3f} ({fit['cases']} cases)")  # fmt: skip
    return 1 if done.failed else 0


def cmd_predict(args: argparse.Namespace) -> int:

    from natmetric.scenes.drying.predict import Experiment, predict
    from natmetric.studies.units import read_material

    exp = Experiment(args.history, thickness=args.thickness, density=args.density,
                     duration=args.duration, angle=args.angle, amplitude=args.amplitude,
                     frequency=args.frequency, dry_rate=args.dry_rate,
                     strength=args.strength)  # fmt: skip
    if args.samples is None:
        args.samples = 0 if args.history == "supply-cut" else 16
    if args.accept_unidentified and args.samples == 0:
        raise NatmetricInputError("--accept-unidentified draws the parameters the data do "
                                  "not determine: give --samples N >= 1", ("samples",))
    result = predict(read_material(args.fit), exp, n_samples=args.samples,
                     accept_unidentified=args.accept_unidentified)  # fmt: skip
    if args.json:
        print(json_text(result, indent=1))
        return 0
    for k, v in result["prediction"].items():
        print(f"{k:>22}: {v}")
    print(f"over {result['uncertainty']['samples']} materials drawn from the fit:")
    for k, v in result["uncertainty"].items():
        if k != "samples":
            print(f"{k:>22}: {v}")
    if "held" in result:
        from natmetric.studies.units import UNITS_OF

        held = ", ".join(
            f"{p} ({h['status']}) drawn log-uniform from {h['range'][0]:.3g} to "
            f"{h['range'][1]:.3g} {UNITS_OF[p]}"
            for p, h in result["held"].items()
        )
        print(f"with {held} ({result['uncertainty_with_held']['samples']} materials):")
        for k, v in result["uncertainty_with_held"].items():
            if k != "samples":
                print(f"{k:>22}: {v}")
        dep = result["depends_on_held"]
        LOG.warning("these conclusions depend on parameters the data do not determine: %s",
                    ", ".join(dep) if dep else "none")  # fmt: skip
    return 0


#: the deposit command's other options, by history: (cells, samples, reach)
DEPOSIT_RUNS = {"release": (8, 60, 30.0), "supply-cut": (16, 100, 150.0)}


def _deposit_defaults(args: argparse.Namespace) -> None:
    """Fill the options left unset with the history's defaults."""
    from natmetric.scenes.drying.params import RELEASE, SUPPLY

    params = RELEASE if args.history == "release" else SUPPLY
    for name, p in params.items():
        dest = "yield_" if name == "yield" else name
        if getattr(args, dest) is None:
            setattr(args, dest, p.default)
    for dest, value in zip(("cells", "samples", "reach"), DEPOSIT_RUNS[args.history],
                           strict=True):  # fmt: skip
        if getattr(args, dest) is None:
            setattr(args, dest, value)


def cmd_deposit(args: argparse.Namespace) -> int:
    from natmetric.scenes.drying.deposit import dry_deposit, release, supply_cut
    from natmetric.studies.dataset import check_distinct, check_output, to_netcdf
    from natmetric.studies.flags import print_summary

    check_distinct({"--plot": args.plot, "--save": args.save})
    if args.plot:  # checked before anything runs
        plot_target(args.plot)
    if args.save:
        check_output(args.save, (".nc",), "--save")
    _deposit_defaults(args)
    drying = None
    if args.dry_rate is not None:  # checked before anything runs
        from natmetric.scenes.drying.flow import DryingCase

        drying = DryingCase(dry_rate=args.dry_rate, strength=args.strength, yield_=args.yield_)
    if args.history == "release":
        dep = release(args.h, args.length, args.gravity, args.angle, args.yield_,
                      kappa=args.kappa, slip=args.slip, t_end=args.t_end, cells=args.cells,
                      samples=args.samples, reach=args.reach,
                      wall_traction=args.wall_traction)  # fmt: skip
    else:
        dep = supply_cut(args.h, args.gravity, args.angle, args.yield_, length=args.length,
                         t_cut=args.t_cut, kappa=args.kappa,
                         t_end=args.t_end,
                         cells=args.cells, samples=args.samples, reach=args.reach,
                         wall_traction=args.wall_traction)  # fmt: skip
    cracks = None
    summary = dep.summary()
    wall = summary.get("wall") or {}
    if wall.get("crowded_fraction") and args.wall_traction == "sum":
        LOG.warning("in %d patches between x = %.4g and %.4g (%.0f %% of the deposit) its "
                    "material points crowd the wall's grid cell (the wall's quadrature up to "
                    "%.3g): the wall holds more than the paste's stress there, and the paste "
                    "can stand up to that much thicker than its yield thickness: its "
                    "thickness there is the grid's (--wall-traction mean takes their mean)",
                    wall["crowded_patches"],
                    wall["crowded_from"], wall["crowded_to"], 100 * wall["crowded_fraction"],
                    wall["quadrature_max"])  # fmt: skip
    if drying is not None:
        if dep.regime == "frozen":
            cracks = dry_deposit(dep, drying)
            summary["cracks"] = cracks.summary()
        else:
            summary["cracks"] = None
            LOG.warning("the deposit is %s, not frozen: it is not dried (run it longer, or "
                        "resolve it)", dep.regime)  # fmt: skip
    if args.plot:
        from natmetric.scenes.drying.figures import deposit

        save(deposit(dep, cracks), args.plot)
    if args.save:
        to_netcdf(dep.to_dataset(cracks), args.save)
    code = print_summary(summary, args.json)
    return code if code else (0 if dep.regime == "frozen" else 3)


def cmd_deposit_table(args: argparse.Namespace) -> int:
    from natmetric.scenes.drying.memory_table import read_table, run_table, table_cases
    from natmetric.studies.executors import check_scheduler
    from natmetric.studies.progress import progress_bar
    from natmetric.studies.sweeps import check_fresh, checked_output, sweep_command

    fed = args.history == "supply-cut"
    cells = args.cells if args.cells is not None else (8 if fed else 4)
    t_end = args.t_end if args.t_end is not None or fed else 4000.0
    cases = table_cases(quick=args.quick, cells=cells, t_end=t_end,
                        history=args.history)  # checked
    out = checked_output(Path(args.out))
    check_fresh(out, args.resume, args.overwrite)
    if args.scheduler is not None:
        check_scheduler(args.scheduler)
    done, code = sweep_command("deposit-table", out, lambda: run_table(
        cases, out, jobs=args.jobs, resume=args.resume, overwrite=args.overwrite,
        scheduler=args.scheduler, progress=None if args.quiet else progress_bar()))  # fmt: skip
    if code is not None:
        return code
    from natmetric.scenes.drying.deposit import extensional_alpha

    print(f"{'Y':>5} {'x':>4} {'regime':>8} {'deposit alpha':>14} {'/ stretch':>9} "
          f"{'switch-off':>11} {'(*r)':>8} {'deposit/switch-off':>18}")  # fmt: skip
    for r in read_table(out):
        a = r["alpha_max_mean"]
        shown = [f"{v:.4g}" if isinstance(v, float) else "-" for v in
                 (a, a / extensional_alpha(r["yield"]) if a is not None else None,
                  r["switch_off_alpha_max"], r["fit"], r["alpha_max_over_switch_off"])]
        print(f"{r['yield']:>5g} {r['x']:>4g} {r['regime'] or r['status']:>8} {shown[0]:>14} "
              f"{shown[1]:>9} {shown[2]:>11} {shown[3]:>8} {shown[4]:>18}")  # fmt: skip
    print("deposit alpha: the mean along x of the largest over the depth; / stretch: over "
          "2 asinh(Y/2), paste stretched to its yield")
    return 1 if done.failed else 0


def add_commands(sub) -> None:
    """Add ``crack``, ``crack-map``, ``deposit`` and ``predict`` to the command line's
    subparsers."""
    from natmetric.scenes.drying.params import RELEASE, SUPPLY
    from natmetric.studies.layer import case_arguments

    dp = sub.add_parser("deposit", help="a block released on an incline, or a layer whose "
                                        "supply is cut, flows and freezes: its deposit along "
                                        "x, its memory and, with --dry-rate and --strength, "
                                        "where it cracks")  # fmt: skip
    dp.add_argument("--history", choices=tuple(DEPOSIT_RUNS), default="release",
                    help="how the deposit was made: release, a block let go on the incline; "
                         "supply-cut, a layer fed at its upstream end until --t-cut, then "
                         "drained (default release)")  # fmt: skip
    for name in dict.fromkeys([*RELEASE, *SUPPLY]):
        tables = [(h, t[name]) for h, t in (("release", RELEASE), ("supply-cut", SUPPLY))
                  if name in t]  # fmt: skip
        units = "" if tables[0][1].units in ("-", "1", "") else f", {tables[0][1].units}"

        def where(p) -> str:
            valid = p.valid.strip()
            return f", {'in ' if valid[:1] in '[(' else ''}{valid}"

        if len({(p.doc, p.valid) for _, p in tables}) == 1:
            text = f"{tables[0][1].doc}{units}{where(tables[0][1])} (default: " + ", ".join(
                f"{h} {p.default:g}" for h, p in tables) + ")"
        else:
            text = "; ".join(f"{h}: {p.doc}{units}{where(p)} (default {p.default:g})"
                             for h, p in tables)  # fmt: skip
        if name == "t_end":
            text += "; supply-cut: 10 t_cut"
        dp.add_argument(f"--{name.replace('_', '-')}", dest="yield_" if name == "yield" else name,
                        type=float, default=None, help=text)  # fmt: skip
    dp.add_argument("--t-cut", type=float, default=None,
                    help="supply-cut: when the supply is cut, tau0, > 0, before t_end and a "
                         "multiple of t_end/samples (default: once the wall has sheared 43 at "
                         "its steady rate, rounded up to 10: 100 for the defaults)")  # fmt: skip
    runs = {k: [f"{h} {v[k]:g}" for h, v in DEPOSIT_RUNS.items()] for k in range(3)}
    dp.add_argument("--cells", type=int, default=None,
                    help="grid cells across the thickness, in [4, 256] (default: "
                         f"{', '.join(runs[0])}; 4 runs a release 6 times faster, its "
                         "deposit under 2 cells thick; 8 a supply cut 8 times faster, its "
                         "wall's alpha then 25 %% low at kappa = 800 S)")  # fmt: skip
    dp.add_argument("--samples", type=int, default=None,
                    help=f"output times, in [2, 100000] (default: {', '.join(runs[1])})")
    dp.add_argument("--reach", type=float, default=None,
                    help="how far (l0) the grid extends beyond the paste's front, in (0, 1e4] "
                         f"(default: {', '.join(runs[2])})")  # fmt: skip
    dp.add_argument("--wall-traction", choices=WALL_TRACTIONS, default=WALL_TRACTIONS[0],
                    help="the wall's traction from the material points in its grid cell: "
                         "sum, each weighted by its share of the quadrature (the solver's "
                         "transfers), or mean, their mean: the paste's own stress where "
                         "the points crowd the wall under a front (default: sum)")  # fmt: skip
    _drying_arguments(dp, until=False, required=False)
    dp.add_argument("--json", action="store_true", help="print one JSON object")
    dp.add_argument("--plot", metavar="FILE",
                    help="draw the deposit coloured by its residual tension, with the crack "
                         "normals, to FILE (default: none)")  # fmt: skip
    dp.add_argument("--save", metavar="FILE.nc",
                    help="write the deposit along x as a netCDF file (default: none)")
    dp.set_defaults(func=cmd_deposit, flag_aliases={"yield": "yield_"})
    declare(dp, Idle(("--dry-rate",), lambda a: a.strength is None,
                     "without --strength: drying needs the tensile strength too"),
            Idle(("--strength",), lambda a: a.dry_rate is None,
                 "without --dry-rate: drying needs the contraction rate too"),
            Idle(("--t-cut",), lambda a: a.history == "release",
                 "with --history release: a release has no supply to cut"),
            Idle(("--slip",), lambda a: a.history == "supply-cut",
                 "with --history supply-cut: the fed layer holds no slip, as the paper's "
                 "column"))  # fmt: skip

    dt = sub.add_parser("deposit-table", help="the residual alpha of deposits (released, or "
                                              "fed and cut) against the switch-off's and the "
                                              "paper's (*r), over sigma_Y/S and the forcing")
    dt.add_argument("--out", required=True, help="output CSV (its store beside it; required)")
    dt.add_argument("--history", choices=tuple(DEPOSIT_RUNS), default="release",
                    help="the deposits: release (blocks let go) or supply-cut (layers fed, "
                         "then cut) (default release)")  # fmt: skip
    dt.add_argument("--cells", type=int, default=None,
                    help="grid cells across each deposit's thickness, in [4, 256] (default: "
                         "release 4, supply-cut 8)")  # fmt: skip
    dt.add_argument("--t-end", type=float, default=None,
                    help="end of each run, tau0, > 0 (default: release 4000; supply-cut ten "
                         "times each case's cut)")  # fmt: skip
    dt.add_argument("--jobs", type=jobs_arg, default=None,
                    help="processes, an integer >= 1 (default: all cores)")  # fmt: skip
    dt.add_argument("--resume", action="store_true", help="keep the cases already in --out")
    dt.add_argument("--overwrite", action="store_true",
                    help="replace an earlier table in --out (once the first new case "
                         "finishes)")  # fmt: skip
    dt.add_argument("--scheduler", metavar="ADDRESS", default=None,
                    help="run on this Dask scheduler, tcp://HOST:PORT (default: local "
                         "processes)")  # fmt: skip
    dt.add_argument("--quick", action="store_true", help="a 2-case table for a first look")
    dt.set_defaults(func=cmd_deposit_table)
    declare(dt, Idle(("--jobs",), lambda a: a.scheduler is not None,
                     "with --scheduler: the cluster has its own workers"))  # fmt: skip

    cr = sub.add_parser("crack", help="a history (slope, shake or rest), then drying until "
                                      "the layer cracks: the crack's orientation")  # fmt: skip
    cr.add_argument("--history", choices=("slope", "shake", "rest"), default="slope",
                    help="what the layer went through before drying: slope, shake or rest "
                         "(default slope)")  # fmt: skip
    cr.add_argument("--along", choices=("x", "y"), default="x",
                    help="the direction of the slope's flow, x or y (default x)")  # fmt: skip
    case_arguments(cr, defaults={"h": 2.0, "forcing": 0.6, "yield_": 0.3})
    _drying_arguments(cr)
    cr.add_argument("--json", action="store_true", help="print one JSON object")
    cr.add_argument("--plot", metavar="FILE",
                    help="draw the tensions at the onset depth to FILE, PNG (default: none)")
    cr.set_defaults(func=cmd_crack)
    flow = ("--h", "--forcing", "--t-star", "--t-end", "--cells", "--accuracy", "--cfl",
            "--omega", "--along")  # fmt: skip
    declare(cr, Idle(flow, lambda a: a.history == "rest",
                     "with --history rest: the layer never moved before the drying"),
            Idle(("--omega",), lambda a: a.history == "slope",
                 "with --history slope: it shakes the layer (use --history shake)"),
            Idle(("--along",), lambda a: a.history == "shake",
                 "with --history shake: the layer is shaken along x"))  # fmt: skip

    cm = sub.add_parser("crack-map", help="the memory phase diagram: crack patterns over "
                                          "sigma_Y/S and the forcing")  # fmt: skip
    _drying_arguments(cm, until=False)
    cm.add_argument("--history", choices=("slope", "shake"), default="slope",
                    help="the flow before the drying: slope or shake (default slope)")  # fmt: skip
    cm.add_argument("--h", type=float, default=2.0,
                    help="layer thickness H/l0, l0, > 0 (default 2)")  # fmt: skip
    cm.add_argument("--omega", type=float, default=0.5,
                    help="with --history shake: shaking frequency, 1/tau0, > 0 "
                         "(default 0.5)")  # fmt: skip
    cm.add_argument("--out", required=True, help="output CSV (its store beside it; required)")
    cm.add_argument("--jobs", type=jobs_arg, default=None,
                    help="processes, an integer >= 1 (default: all cores)")  # fmt: skip
    cm.add_argument("--resume", action="store_true", help="keep the cases already in --out")
    cm.add_argument("--overwrite", action="store_true",
                    help="replace an earlier map in --out (once the first new case finishes)")
    cm.add_argument("--scheduler", metavar="ADDRESS", default=None,
                    help="run on this Dask scheduler, tcp://HOST:PORT (default: local "
                         "processes)")  # fmt: skip
    cm.add_argument("--plot", metavar="FILE",
                    help="draw the phase diagram to FILE, PNG (default: none)")
    cm.add_argument("--quick", action="store_true", help="a 6-case map for a first look")
    cm.set_defaults(func=cmd_crack_map)
    declare(cm, Idle(("--omega",), lambda a: a.history == "slope",
                     "with --history slope: it is the shaking frequency (use --history "
                     "shake)"),
            Idle(("--jobs",), lambda a: a.scheduler is not None,
                 "with --scheduler: the cluster has its own workers"))  # fmt: skip

    pr = sub.add_parser("predict", help="a fitted paste in an experiment: regime, residual "
                                        "tension, crack orientation, with uncertainty")  # fmt: skip
    pr.add_argument("fit", metavar="FIT.json", help="from natmetric fit --json")
    pr.add_argument("--history", choices=("slope", "shake", "supply-cut"), required=True,
                    help="the experiment: slope, shake, or supply-cut (a layer fed down the "
                         "slope for --duration, then drained: a 2-D run of minutes per "
                         "material) (required)")  # fmt: skip
    pr.add_argument("--angle", type=float, help="slope and supply-cut (required): "
                                                "inclination, degrees, in (0, 90)")  # fmt: skip
    pr.add_argument("--amplitude", type=float, help="shake (required): amplitude, m, > 0")
    pr.add_argument("--frequency", type=float, help="shake (required): frequency, Hz, > 0")
    pr.add_argument("--thickness", type=float, required=True,
                    help="layer thickness H, m, > 0 (required)")  # fmt: skip
    pr.add_argument("--density", type=float, required=True,
                    help="paste density, kg/m^3, > 0 (required)")  # fmt: skip
    pr.add_argument("--duration", type=float, required=True,
                    help="flow or shaking time T*, s, > 0, then as long at rest; supply-cut: "
                         "the supply's time, run up to the time the layer takes to become "
                         "steady (required)")  # fmt: skip
    pr.add_argument("--dry-rate", type=float,
                    help="drying rate R, 1/s, > 0, with --strength (default: no drying)")
    pr.add_argument("--strength", type=float,
                    help="tensile strength sigma_c, Pa, > 0, with --dry-rate (default: no "
                         "drying)")  # fmt: skip
    pr.add_argument("--samples", type=int, default=None,
                    help="materials drawn from the fit's uncertainties, an integer >= 0 "
                         "(default 16; supply-cut 0: each is a 2-D run)")  # fmt: skip
    pr.add_argument("--accept-unidentified", action="store_true",
                    help="predict from a fit with a parameter the data do not determine "
                         "(unidentified, on a bound, at the ceiling), drawing it over its "
                         "range and naming the conclusions that depend on it")  # fmt: skip
    pr.add_argument("--json", action="store_true", help="print one JSON object")
    pr.set_defaults(func=cmd_predict, flag_aliases={"n_samples": "samples"})
