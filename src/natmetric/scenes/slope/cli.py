"""The slope's subcommands: slope, sweep, paper, convergence, bench (and `derive slope`)."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from natmetric.errors import NatmetricInputError
from natmetric.studies.dataset import check_distinct
from natmetric.studies.executors import check_scheduler, jobs_arg
from natmetric.studies.figures import plot_target, require_matplotlib, save
from natmetric.studies.flags import Idle, declare
from natmetric.studies.layer import accuracy_argument, case_arguments, case_from
from natmetric.studies.sweeps import check_fresh, checked_output, sweep_command, sweep_outputs
from natmetric.studies.units import material_arguments

LOG = logging.getLogger(__name__)


def derive_slope_json() -> dict:
    """`natmetric derive slope --json`: the derived system in the paper's dimensional symbols."""
    import sympy as sp

    from natmetric.scenes.slope.model import derive_system
    from natmetric.symbolic import symbols as sy

    system = derive_system()
    field_names = ("alpha", "sigma", "U")
    names = {f: sp.Function(n)(*f.args) for f, n in zip(system.fields, field_names, strict=True)}

    def text(e: sp.Expr) -> str:
        return sp.sstr(e.subs(sy.nu, system.nu_law).xreplace(names))

    return {
        "scene": "slope",
        "fields": list(field_names),
        "coordinates": ["zeta", "t"],
        "rates": {
            n: text(system.rates[f]) for f, n in zip(system.fields, field_names, strict=True)
        },
        "eps": text(system.eps),
        "nu": text(system.nu_law),
        "equations": {"alpha": "(*a)", "sigma": "(*s)", "U": "(*u)", "eps": "(Eps)", "nu": "(*3)"},
    }


def derive(args: argparse.Namespace) -> int:
    """`natmetric derive slope`: the reduced system (eqs:1D) as the symbolic core derives it."""
    import sympy as sp

    from natmetric.numerics.windows import json_text
    from natmetric.scenes.slope.model import derive_system
    from natmetric.symbolic.algebra import compact

    if args.json:
        print(json_text(derive_slope_json(), indent=2))
        return 0
    system = derive_system()
    labels = dict(zip(system.fields, ("(*a)", "(*s)", "(*u)"), strict=True))
    for f in system.fields:
        rhs = sp.simplify(compact(system.rates[f]))
        name = compact(f)
        if args.latex:
            print(f"{labels[f]}: \\partial_t {sp.latex(name)} = {sp.latex(rhs)}")
        else:
            print(f"{labels[f]}  d_t {name} = {rhs}")
    eps, nu = compact(system.eps), compact(system.nu_law)
    print(f"(Eps): {sp.latex(eps) if args.latex else eps}")
    print(f"(*3):  nu = {sp.latex(nu) if args.latex else nu}")
    return 0


def cmd_slope(args: argparse.Namespace) -> int:
    from natmetric.numerics.windows import json_text
    from natmetric.scenes.slope.flow import run_slope
    from natmetric.studies.units import material_from

    material, density = material_from(args)
    case = case_from(args)
    check_distinct({"--plot": args.plot, "--save": args.save})
    if args.plot:
        plot_target(args.plot)
    if args.save:
        from natmetric.studies.dataset import check_output

        check_output(args.save, (".nc",), "--save")
    early = tuple(t for t in (5, 10, 25, 50) if t < case.t_end)
    panel_times = (*early, case.t_star, 0.5 * (case.t_star + case.t_end), case.t_end)
    every = args.history_every
    if every is None and args.save:
        every = case.t_end / 200
    result = run_slope(case, snapshot_times=panel_times, history_every=every)
    if args.plot:
        from natmetric.scenes.slope.figures import slope_panels

        save(slope_panels(result), args.plot)
    if args.save:
        from natmetric.studies.dataset import to_netcdf

        LOG.info("wrote %s", to_netcdf(result.to_dataset(material, density), args.save))
    summary = result.summary()
    if args.json:
        print(json_text(summary))
    else:
        for key, value in summary.items():
            print(f"{key:>20}: {value}")
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from natmetric.scenes.slope.sweep import load_cases, run_sweep
    from natmetric.studies.dataset import check_output
    from natmetric.studies.progress import progress_bar

    if (args.source is None) == (args.preset is None):
        raise NatmetricInputError("give a source file or --preset NAME (one of them)")
    if args.scheduler is not None:
        check_scheduler(args.scheduler)
    # the output and the cluster's address are checked before the cases are loaded
    sources = [Path(args.source)] if args.source else []
    out = checked_output(Path(args.out), sources)
    check_fresh(out, args.resume, args.overwrite)
    check_distinct(sweep_outputs(out, {"--parquet": args.parquet}))
    if args.parquet:
        check_output(args.parquet, (".parquet",), "--parquet")
        from natmetric.scenes.slope.sweep import require_pyarrow

        require_pyarrow("--parquet")
    # validates every case before anything runs
    cases = load_cases(args.source or args.preset, accuracy=args.accuracy)
    done, code = sweep_command("sweep", out, lambda: run_sweep(
        cases,
        out,
        jobs=args.jobs,
        resume=args.resume,
        overwrite=args.overwrite,
        progress=None if args.quiet else progress_bar(),
        scheduler=args.scheduler,
        settle=not args.full_runs,
        sources=sources,
    ))  # fmt: skip
    if code is not None:
        return code
    if args.parquet:
        from natmetric.scenes.slope.sweep import load_results, to_parquet

        LOG.info("wrote %s", to_parquet(load_results(out), args.parquet))
    if done.failed:
        print(
            f"natmetric sweep: {done.failed} case(s) failed; their rows have status "
            "'error' and a message",
            file=sys.stderr,
        )
        return 1
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from natmetric.numerics.windows import json_text
    from natmetric.scenes.slope.bench import run

    result = run(quick=args.quick)
    if args.json:
        print(json_text(result))
        return 0
    for key in ("kernel", "hand", "numpy", "numpy_batch", "mol", "pyclaw"):
        v = result[f"{key}_cell_updates_per_s"]
        print(f"{key:>12}: {'n/a' if v is None else f'{v:.3g}'} cell updates/s")
    if result["pyclaw_cell_updates_per_s"] is None:
        print(f"      pyclaw: {result['pyclaw']}")
    print(f"parallel efficiency (2 cores vs 1): {result['parallel_efficiency']:.3f}")
    for name, ratio in result["ratios"].items():
        print(f"{name:>20}: {'n/a' if ratio is None else f'{ratio:.3g}'}")
    return 0


def cmd_convergence(args: argparse.Namespace) -> int:
    from dataclasses import asdict

    from natmetric.numerics.windows import json_text
    from natmetric.scenes.slope import convergence as cv

    if args.sample:
        from natmetric.studies.accuracy import DEFAULT_ACCURACY

        rows = cv.sample(n_cases=80)  # calibration: the first 80 points of the paper preset
        held_out = cv.sample(start=80, cells=(), tols=(DEFAULT_ACCURACY,))  # the next 40
        env, check = cv.envelopes(rows), cv.held(held_out)
        rows += held_out
        if args.json:
            print(json_text({"rows": rows, "envelopes": env, "default_accuracy": check}))
        else:
            for k, v in env.items():
                print(f"{k} = {v:.3g}  (natmetric.studies.accuracy: measured envelope x 1.25)")
            for k, v in check.items():
                print(f"at --accuracy {DEFAULT_ACCURACY}, 40 other cases: {k} = {v}")
        return 0
    if args.plot:
        plot_target(args.plot)
    points = cv.study()
    order = cv.orders(points)
    if args.plot:
        from natmetric.scenes.slope.figures import fig_convergence

        save(fig_convergence(points), args.plot)
    if args.json:
        print(json_text({"points": [asdict(p) for p in points],
                          "orders": {" / ".join(k): v for k, v in order.items()}}))  # fmt: skip
        return 0
    print(
        f"{'regime':>10} {'observable':>15} {'cells':>6} {'error':>10} {'order':>6} {'seconds':>8}"
    )
    for key, ords in order.items():
        series = sorted((p for p in points if (p.regime, p.observable) == key),
                        key=lambda p: p.cells)  # fmt: skip
        for k, p in enumerate(series):
            o = ords[k - 1] if k else None
            print(f"{p.regime:>10} {p.observable:>15} {p.cells:>6} {p.error:>10.3g} "
                  f"{'' if o is None else f'{o:.2f}':>6} {p.seconds:>8.3f}")  # fmt: skip
    return 0


def cmd_paper(args: argparse.Namespace) -> int:
    from natmetric.scenes.slope.paper import reproduce

    require_matplotlib()
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise NatmetricInputError(f"--out {out} is a file; give a folder (made if missing)")
    if not out.parent.is_dir():
        raise NatmetricInputError(f"--out {out}: the folder {out.parent} does not exist")
    from natmetric.studies.progress import progress_bar

    report = reproduce(out, quick=args.quick, jobs=args.jobs,
                       progress=None if args.quiet else progress_bar())  # fmt: skip
    for fig, numbers in report.items():
        print(f"\n{fig}:")
        for k, v in numbers.items():
            print(f"  {k}: {v:.4f}" if isinstance(v, float) else f"  {k}: {v}")
    print(f"\nfigures and CSV files in {args.out}")
    return 0


def add_commands(sub) -> None:
    """Add the slope's subcommands to the command line's subparsers."""
    sl = sub.add_parser("slope", help="integrate one slope-flow case (section IV)")
    case_arguments(sl, unless={"yield_": "--fit"})
    sl.add_argument("--json", action="store_true", help="print one JSON object")
    sl.add_argument("--plot", metavar="FILE",
                    help="draw the Fig. E panels to FILE, PNG (default: none)")
    sl.add_argument(
        "--save",
        metavar="FILE.nc",
        help="write the fields, histories and results as NetCDF with CF-1.10 metadata "
        "(xarray.open_dataset reads it; an existing FILE is replaced whole, once the "
        "run is done; default: no file)",
    )
    sl.add_argument(
        "--history-every",
        type=float,
        metavar="DT",
        help="with --save: keep the fields every DT tau0, > 0 (default t_end/200)",
    )
    material_arguments(sl)
    sl.set_defaults(func=cmd_slope)
    declare(sl, Idle(("--history-every", "--density"), lambda a: not a.save,
                     "without --save: it shapes the NetCDF file only"))  # fmt: skip

    sw = sub.add_parser("sweep", help="run many slope cases (CSV, TOML grid or preset)")
    sw.add_argument(
        "source",
        nargs="?",
        help="a .csv or .toml file, or a preset: paper, paper-a1, "
        "paper-a2, shake (add -quick for a small version)",
    )
    sw.add_argument("--preset", default=None,
                    help="a preset by name, the same as giving it as source (default: the "
                         "source)")  # fmt: skip
    accuracy_argument(sw)
    sw.add_argument("--out", required=True,
                    help="output CSV, one row per finished case (required)")  # fmt: skip
    sw.add_argument("--jobs", type=jobs_arg, default=None,
                    help="processes, an integer >= 1 (default: all cores)")  # fmt: skip
    sw.add_argument("--resume", action="store_true", help="skip cases already in --out")
    sw.add_argument("--overwrite", action="store_true",
                    help="replace an earlier sweep in --out (once the first new case finishes)")
    sw.add_argument(
        "--parquet",
        metavar="FILE",
        help="also write the results as Parquet, needs the 'parquet' extra: pyarrow "
        "(default: CSV only)",
    )
    sw.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on this Dask distributed scheduler, e.g. tcp://host:8786; needs the "
        "'cluster' extra; start workers with --nthreads 1 (default: local processes)",
    )
    sw.add_argument(
        "--full-runs",
        action="store_true",
        help="integrate every case to t_end (default: stop once its observables settled)",
    )
    sw.set_defaults(func=cmd_sweep)
    declare(sw, Idle(("--jobs",), lambda a: a.scheduler is not None,
                     "with --scheduler: the cluster has its own workers"))  # fmt: skip

    cv = sub.add_parser("convergence", help="error against grid and wall time (the trade)")
    cv.add_argument("--json", action="store_true", help="print one JSON object")
    cv.add_argument("--plot", metavar="FILE",
                    help="draw error against cells and time to FILE, PNG (default: none)")
    cv.add_argument(
        "--sample",
        action="store_true",
        help="measure the error envelopes of natmetric.studies.accuracy over 80 cases of "
        "the box and check the default accuracy on 40 others (about 10 minutes)",
    )
    cv.set_defaults(func=cmd_convergence)
    declare(cv, Idle(("--plot",), lambda a: a.sample,
                     "with --sample: it measures the envelopes and draws nothing"))  # fmt: skip

    be = sub.add_parser("bench", help="the generated kernel against its peers (one run)")
    be.add_argument("--json", action="store_true", help="print one JSON object")
    be.add_argument("--quick", action="store_true", help="tiny sizes (a smoke test)")
    be.set_defaults(func=cmd_bench)

    pa = sub.add_parser("paper", help="reproduce Fig. E, Fig. A1, Fig. A2 and compare")
    pa.add_argument("--out", required=True, help="output folder, made if missing (required)")
    pa.add_argument("--quick", action="store_true", help="a small sweep for a first look")
    pa.add_argument("--jobs", type=jobs_arg, default=None,
                    help="processes, an integer >= 1 (default: all cores)")  # fmt: skip
    pa.set_defaults(func=cmd_paper)
