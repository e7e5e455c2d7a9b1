"""The ``natmetric`` command line: a thin layer over the Python API.

Commands:
  natmetric verify [--topic NAME ...] [--latex] [--brief] [--jobs N] [--list]
      run the derivation checks of derivations/ and print each by its paper label.
  natmetric codegen [--check]
      regenerate the generated kernels (or fail if the committed ones are stale).
  natmetric derive slope [--json | --latex]
      the slope's reduced system (eqs:1D) as derived by the symbolic core.
  natmetric slope --h H --forcing F --yield Y [--t-star T] [--t-end T] [--cells N]
                  [--cfl C] [--json] [--plot FILE]
      integrate one slope-flow case and report the paper's observables.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import io
import math
import os
import sys
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from natmetric.errors import NatmetricInputError


def _topics() -> tuple[str, ...]:
    from natmetric.derivations import TOPICS

    return TOPICS


def _run_topic(name: str, show: bool, latex: bool) -> tuple[str, list[tuple[str, bool, float]]]:
    """Run one topic in this process; return its printed report and (label, ok, seconds)."""
    from natmetric.derivations.harness import Printer

    module = importlib.import_module(f"natmetric.derivations.{name}")
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        results = module.topic.run(Printer(show=show, latex=latex))
    return buf.getvalue(), [(r.label, r.passed, r.seconds) for r in results]


def cmd_verify(args: argparse.Namespace) -> int:
    topics = _topics()
    if args.list:
        for name in topics:
            module = importlib.import_module(f"natmetric.derivations.{name}")
            print(f"{name}: {module.topic.title}")
            for c in module.topic.checks:
                print(f"    {c.label:<20} {c.title}")
        return 0
    chosen = args.topic or list(topics)
    unknown = [t for t in chosen if t not in topics]
    if unknown:
        raise NatmetricInputError(
            f"--topic: unknown topic(s) {', '.join(unknown)}; valid: {', '.join(topics)}"
        )
    if args.jobs < 1:
        raise NatmetricInputError(f"--jobs must be >= 1, got {args.jobs}")
    t0 = time.perf_counter()
    summary: list[tuple[str, str, bool, float]] = []
    show = not args.brief
    if args.jobs == 1 or len(chosen) == 1:
        outcomes = (_run_topic(name, show, args.latex) for name in chosen)
        for name, (text, rows) in zip(chosen, outcomes, strict=True):
            print(text, end="", flush=True)
            summary += [(name, *row) for row in rows]
    else:
        with ProcessPoolExecutor(max_workers=args.jobs) as pool:
            futures = [pool.submit(_run_topic, name, show, args.latex) for name in chosen]
            for name, fut in zip(chosen, futures, strict=True):
                text, rows = fut.result()
                print(text, end="", flush=True)
                summary += [(name, *row) for row in rows]
    wall = time.perf_counter() - t0
    failed = [s for s in summary if not s[2]]
    print("\n== summary ==")
    for topic, label, ok, sec in summary:
        print(f"  {'PASS' if ok else 'FAIL'}  {label:<22} {topic:<16} {sec:7.2f} s")
    print(
        f"{len(summary) - len(failed)} passed, {len(failed)} failed "
        f"in {wall:.1f} s wall ({args.jobs} job{'s' if args.jobs > 1 else ''})"
    )
    return 1 if failed else 0


def _scene(spec: str):
    from natmetric.scenes.registry import get_scene

    return get_scene(spec)


def _settings(pairs: Sequence[str]) -> dict[str, float]:
    """``--set NAME=VALUE`` pairs as numbers (read with float(), never evaluated)."""
    out: dict[str, float] = {}
    for pair in pairs:
        name, eq, value = pair.partition("=")
        if not eq or not name.strip():
            raise NatmetricInputError(f"--set expects NAME=VALUE, got {pair!r}")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise NatmetricInputError(f"--set {name.strip()}: {value!r} is not a number") from None
    return out


def cmd_run(args: argparse.Namespace) -> int:
    import json

    from natmetric.studies.run import run

    scene = _scene(args.scene)
    result = run(scene, _settings(args.set or []), args.t_end, args.cells, args.cfl, args.scene)
    summary = result.summary()
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    for key, value in summary.items():
        print(f"{key:>24}: {value}")
    return 0


def _derive_scene(args: argparse.Namespace) -> int:
    import json

    import sympy as sp

    from natmetric.scenes.law import derive

    law = derive(_scene(args.scene))
    show = sp.latex if args.latex else sp.sstr
    if args.json:
        print(json.dumps({
            "scene": law.scene.name,
            "fields": list(law.fields),
            "coordinates": [str(s) for s in (*law.scene.depends_on, sp.Symbol("t"))],
            "rates": {f: sp.sstr(r) for f, r in zip(law.fields, law.rates, strict=True)},
            "K": sp.sstr(law.K_form),
            "eps": sp.sstr(law.eps),
            "nu": sp.sstr(law.nu),
            "boundary": [list(b) for b in law.boundary],
            "observables": {k: sp.sstr(v) for k, v in law.observables.items()},
            "checks": [list(c) for c in law.checks],
        }, indent=2))  # fmt: skip
        return 0
    for f, r in zip(law.fields, law.rates, strict=True):
        print(f"d_t {f} = {show(r)}")
    print(f"K (r3) = {show(law.K_form)}")
    print(f"Eps (e5) = {show(law.eps)}")
    print(f"nu (*3) = {show(law.nu)}")
    for side, field, value in law.boundary:
        print(f"boundary at the {('bottom', 'top')[side]}: {field} = {value}")
    print("checked:")
    for what, how in law.checks:
        print(f"  {what}: {how}")
    return 0


def cmd_codegen(args: argparse.Namespace) -> int:
    from natmetric.codegen import committed

    if args.scene:
        from natmetric.codegen.build import build, write

        scene = _scene(args.scene)
        if args.check:
            raise NatmetricInputError("--check applies to the built-in kernels, not to SCENE")
        if args.out:
            print(f"wrote {write(scene, Path(args.out), args.scene)}")
        else:
            print(f"built {build(scene, args.scene).__file__}")
        return 0
    if args.out:
        raise NatmetricInputError("--out needs a SCENE (the built-in kernels live in the package)")
    if args.check:
        bad = committed.stale()
        if bad:
            print(
                f"stale generated code: {', '.join(bad)}; run `natmetric codegen`", file=sys.stderr
            )
            return 1
        print("generated code is fresh: " + ", ".join(t.module for t in committed.targets()))
        return 0
    for path in committed.write_all():
        print(f"wrote {path}")
    return 0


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


def cmd_derive(args: argparse.Namespace) -> int:
    import json

    import sympy as sp

    from natmetric.derivations.harness import compact
    from natmetric.scenes.slope.model import derive_system

    if args.scene != "slope":
        return _derive_scene(args)
    if args.json:
        print(json.dumps(derive_slope_json(), indent=2))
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


def _accuracy_argument(p: argparse.ArgumentParser) -> None:
    from natmetric.scenes.slope.accuracy import DEFAULT_ACCURACY

    p.add_argument(
        "--accuracy",
        type=float,
        default=None,
        metavar="TOL",
        help="target relative error of steady and residual alpha; picks the cells "
        f"from the measured convergence (default {DEFAULT_ACCURACY})",
    )


def _case_arguments(p: argparse.ArgumentParser, required: bool = True) -> None:
    """The flags of one slope case (shared by `slope` and `slope3d`)."""
    p.add_argument("--h", type=float, required=required, help="H / l0")
    p.add_argument("--forcing", type=float, required=required, help="rho G_x H / S")
    p.add_argument("--yield", dest="yield_", type=float, required=required, help="sigma_Y / S")
    p.add_argument("--t-star", type=float, default=100.0, help="forcing time T* / tau0")
    p.add_argument("--t-end", type=float, default=200.0, help="end time / tau0")
    p.add_argument(
        "--cells",
        type=int,
        default=None,
        help="cells across the layer (default: chosen by --accuracy)",
    )
    _accuracy_argument(p)
    from natmetric.scenes.slope.accuracy import DEFAULT_CFL

    p.add_argument(
        "--cfl",
        type=float,
        default=DEFAULT_CFL,
        help=f"Courant number, (0, 1] (default {DEFAULT_CFL})",
    )
    p.add_argument(
        "--omega",
        type=float,
        default=0.0,
        help="0: tilted slope; > 0: layer shaken at this angular frequency (1/tau0) "
        "with --forcing the amplitude rho A omega^2 H / S",
    )


def _case_from(args: argparse.Namespace, **override):
    from natmetric.scenes.slope.flow import SlopeCase

    kw = dict(h=args.h, forcing=args.forcing, yield_=args.yield_, t_star=args.t_star,
              t_end=args.t_end, cells=args.cells, cfl=args.cfl, omega=args.omega,
              accuracy=args.accuracy)  # fmt: skip
    kw.update(override)
    return SlopeCase(**kw)


def cmd_slope(args: argparse.Namespace) -> int:
    import json

    from natmetric.scenes.slope.flow import run_slope

    case = _case_from(args)
    if args.plot:
        _require_matplotlib()
    early = tuple(t for t in (5, 10, 25, 50) if t < case.t_end)
    panel_times = (*early, case.t_star, 0.5 * (case.t_star + case.t_end), case.t_end)
    result = run_slope(case, snapshot_times=panel_times)
    if args.plot:
        from natmetric.studies.figures import slope_panels

        slope_panels(result, args.plot)
    summary = result.summary()
    if args.json:
        print(json.dumps(summary))
    else:
        for key, value in summary.items():
            print(f"{key:>20}: {value}")
    return 0


def cmd_slope3d(args: argparse.Namespace) -> int:
    import json

    from natmetric.scenes.slope3d.flow import run_slope3d, table

    if args.plot:
        _require_matplotlib()
    if args.table:
        rows = table(lambda f, y: _case_from(args, forcing=f, yield_=y))
        if args.plot:
            from natmetric.studies.figures import fig_3d

            fig_3d(rows, args.plot)
        if args.json:
            print(json.dumps(rows))
        else:
            keys = ("yield", "x", "n1_residual_wall", "n2_residual_wall", "alpha3_wall_forced",
                    "alpha3_steady", "alpha2_wall_forced", "alpha3_wall_residual",
                    "alpha2_wall_residual", "n1_2d_wall")  # fmt: skip
            print(" ".join(f"{k:>20}" for k in keys))
            for r in rows:
                print(" ".join(f"{_fmt(r[k]):>20}" for k in keys))
        return 0
    if args.forcing is None or args.yield_ is None:
        raise NatmetricInputError("--forcing and --yield are required (or use --table)")
    summary = run_slope3d(_case_from(args)).summary()
    if args.json:
        print(json.dumps(summary))
    else:
        for key, value in summary.items():
            print(f"{key:>22}: {value}")
    return 0


def _fmt(v) -> str:
    return "null" if v is None else f"{v:.6g}"


def cmd_sweep(args: argparse.Namespace) -> int:
    from natmetric.scenes.slope.sweep import SweepError, load_cases, run_sweep, text_progress

    if (args.source is None) == (args.preset is None):
        raise NatmetricInputError("give a source file or --preset NAME (one of them)")
    # validates every case before anything runs
    cases = load_cases(args.source or args.preset, accuracy=args.accuracy)
    try:
        n = run_sweep(
            cases,
            Path(args.out),
            jobs=args.jobs,
            resume=args.resume,
            progress=None if args.quiet else text_progress,
            scheduler=args.scheduler,
            settle=not args.full_runs,
        )
    except KeyboardInterrupt:
        print(
            f"natmetric sweep: interrupted; the finished cases are in {args.out}: "
            "rerun with --resume to do the rest",
            file=sys.stderr,
        )
        return 130
    except SweepError as exc:
        print(f"natmetric sweep: error: {exc}", file=sys.stderr)
        return 1
    print(f"{n} case(s) written to {args.out} ({len(cases) - n} already there)")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    import json

    from natmetric.scenes.slope.bench import run

    result = run(quick=args.quick)
    if args.json:
        print(json.dumps(result))
        return 0
    for key in ("kernel", "hand", "numpy", "mol", "pyclaw"):
        v = result[f"{key}_cell_updates_per_s"]
        print(f"{key:>8}: {'n/a' if v is None else f'{v:.3g}'} cell updates/s")
    print(f"parallel efficiency (2 cores vs 1): {result['parallel_efficiency']:.3f}")
    for name, ratio in result["ratios"].items():
        met = result["goals_met"][name]
        print(f"{name:>20}: {'n/a' if ratio is None else f'{ratio:.3g}'}  (goal met: {met})")
    return 0


def cmd_convergence(args: argparse.Namespace) -> int:
    import json
    from dataclasses import asdict

    from natmetric.scenes.slope.model import convergence as cv

    if args.sample:
        from natmetric.scenes.slope.accuracy import DEFAULT_ACCURACY

        rows = cv.sample(n_cases=80)  # calibration: the first 80 points of the paper preset
        held_out = cv.sample(start=80, cells=(), tols=(DEFAULT_ACCURACY,))  # the next 40
        env, check = cv.envelopes(rows), cv.held(held_out)
        rows += held_out
        if args.json:
            print(json.dumps({"rows": rows, "envelopes": env, "default_accuracy": check}))
        else:
            for k, v in env.items():
                print(f"{k} = {v:.3g}  (natmetric.scenes.slope.accuracy: measured envelope x 1.25)")
            for k, v in check.items():
                print(f"at --accuracy {DEFAULT_ACCURACY}, 40 other cases: {k} = {v}")
        return 0
    if args.plot:
        _require_matplotlib()
    points = cv.study()
    order = cv.orders(points)
    if args.plot:
        from natmetric.studies.figures import fig_convergence

        fig_convergence(points, args.plot)
    if args.json:
        print(json.dumps({"points": [asdict(p) for p in points],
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

    _require_matplotlib()
    report = reproduce(Path(args.out), quick=args.quick, jobs=args.jobs)
    for fig, numbers in report.items():
        print(f"\n{fig}:")
        for k, v in numbers.items():
            print(f"  {k}: {v:.4f}" if isinstance(v, float) else f"  {k}: {v}")
    print(f"\nfigures and CSV files in {args.out}")
    return 0


def cmd_shear(args: argparse.Namespace) -> int:
    import json

    from natmetric.scenes.shear.flow import bingham_table, run_shear

    if args.plot:
        _require_matplotlib()
        from natmetric.scenes.shear.flow import run_stress
        from natmetric.studies.figures import fig_shear

        stresses = [run_stress(0.6 * k / 40, args.yield_) for k in range(41)]
        fig_shear(
            stresses, bingham_table(args.yield_, rates=(0.01, 0.03, 0.1, 0.2, 0.3)), args.plot
        )
    if args.stress is not None:
        from natmetric.scenes.shear.flow import run_stress

        r = run_stress(args.stress, args.yield_)
        print(json.dumps(r.summary()) if args.json else r.summary())
        return 0
    results = bingham_table(args.yield_) if args.table else [run_shear(args.rate, args.yield_)]
    if args.json:
        out = [r.summary() for r in results]
        print(json.dumps(out if args.table else out[0]))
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


def cmd_brick(args: argparse.Namespace) -> int:
    import json

    from natmetric.scenes.brick.flow import VARIANTS, run_brick

    params = {
        k: v
        for k, v in (("tilt_rate", args.tilt_rate), ("mu_s", args.mu_s), ("T_Y", args.T_Y))
        if v is not None
    }
    variants = VARIANTS if args.variant == "all" else (args.variant,)
    if args.plot:
        _require_matplotlib()
    results = [run_brick(v, **params) for v in variants]  # each uses the parameters it has
    if args.plot:
        from natmetric.studies.figures import fig_h

        fig_h(results, args.plot)
    if args.json:
        out = [r.summary() for r in results]
        print(json.dumps(out[0] if len(out) == 1 else out))
    else:
        for r in results:
            print(r.summary())
    return 0


def _require_matplotlib() -> None:
    try:
        import matplotlib  # noqa: F401
    except ImportError as exc:  # pragma: no cover - depends on the installed extras
        raise NatmetricInputError("--plot needs matplotlib: pip install 'natmetric[plot]'") from exc


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="natmetric", description="Lagrangian continuum mechanics on a relaxing natural metric."
    )
    sub = parser.add_subparsers(dest="command", required=True)
    v = sub.add_parser("verify", help="check every derivation of the paper, by equation label")
    v.add_argument("--topic", action="append", help="run only this topic (repeatable)")
    v.add_argument("--latex", action="store_true", help="print derived forms as LaTeX")
    v.add_argument("--brief", action="store_true", help="do not print the derived forms")
    v.add_argument(
        "--jobs",
        type=int,
        default=min(2, os.cpu_count() or 1),
        help="topics run in parallel processes (default: up to 2)",
    )
    v.add_argument("--list", action="store_true", help="list topics and checks, run nothing")
    v.set_defaults(func=cmd_verify)

    c = sub.add_parser("codegen", help="regenerate the generated kernels from the symbolic core")
    c.add_argument(
        "--check",
        action="store_true",
        help="exit 1 if the committed generated code is stale; write nothing",
    )
    c.add_argument("scene", nargs="?", help="a scene: NAME, module:NAME or file.py:NAME")
    c.add_argument("--out", metavar="DIR", help="write the scene's module to DIR")
    c.set_defaults(func=cmd_codegen)

    d = sub.add_parser("derive", help="print a scene's reduced system as derived")
    d.add_argument("scene", help="slope, or a scene: NAME, module:NAME or file.py:NAME")
    d.add_argument("--json", action="store_true", help="one JSON object, sympy-parsable strings")
    d.add_argument("--latex", action="store_true", help="LaTeX instead of plain text")
    d.set_defaults(func=cmd_derive)

    ru = sub.add_parser("run", help="integrate any scene (registered, module:NAME, file.py:NAME)")
    ru.add_argument("scene", help="a scene: NAME, module:NAME or path/to/file.py:NAME")
    ru.add_argument("--set", action="append", metavar="NAME=VALUE", help="a parameter value")
    ru.add_argument("--t-end", type=float, default=None, help="end time / tau0")
    ru.add_argument("--cells", type=int, default=None, help="cells across a column")
    ru.add_argument("--cfl", type=float, default=0.95, help="Courant number of a column")
    ru.add_argument("--json", action="store_true", help="print one JSON object")
    ru.set_defaults(func=cmd_run)

    sl = sub.add_parser("slope", help="integrate one slope-flow case (section IV)")
    _case_arguments(sl)
    sl.add_argument("--json", action="store_true", help="print one JSON object")
    sl.add_argument("--plot", metavar="FILE", help="draw the Fig. E panels to FILE (PNG)")
    sl.set_defaults(func=cmd_slope)

    s3 = sub.add_parser("slope3d", help="the 3-D slope: residual normal-stress differences")
    _case_arguments(s3, required=False)
    s3.set_defaults(h=2.0)
    s3.add_argument("--table", action="store_true", help="sweep forcing and yield (figure data)")
    s3.add_argument("--json", action="store_true", help="print one JSON object (--table: a list)")
    s3.add_argument("--plot", metavar="FILE", help="with --table: draw the figure to FILE")
    s3.set_defaults(func=cmd_slope3d)

    sw = sub.add_parser("sweep", help="run many slope cases (CSV, TOML grid or preset)")
    sw.add_argument(
        "source",
        nargs="?",
        help="a .csv or .toml file, or a preset: paper, paper-a1, "
        "paper-a2, shake (add -quick for a small version)",
    )
    sw.add_argument("--preset", help="a preset by name (the same as giving it as source)")
    _accuracy_argument(sw)
    sw.add_argument("--out", required=True, help="output CSV (one row per finished case)")
    sw.add_argument("--jobs", type=int, default=None, help="processes (default: all cores)")
    sw.add_argument("--resume", action="store_true", help="skip cases already in --out")
    sw.add_argument("--quiet", action="store_true", help="no progress bar")
    sw.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on this Dask distributed scheduler (e.g. tcp://host:8786; needs the "
        "'cluster' extra; start workers with --nthreads 1)",
    )
    sw.add_argument(
        "--full-runs",
        action="store_true",
        help="integrate every case to t_end (default: stop once its observables settled)",
    )
    sw.set_defaults(func=cmd_sweep)

    sh = sub.add_parser("shear", help="steady simple shear against Bingham's law")
    sh.add_argument("--rate", type=float, default=0.1, help="shear rate in 1/tau0")
    sh.add_argument("--yield", dest="yield_", type=float, default=0.3, help="sigma_Y / S")
    sh.add_argument(
        "--table",
        action="store_true",
        help="a range of rates (where Eps ~ sigma^2/S^2 stops holding)",
    )
    sh.add_argument(
        "--stress",
        type=float,
        default=None,
        help="impose this shear stress sigma_xz/S instead of a rate",
    )
    sh.add_argument("--plot", metavar="FILE", help="draw the flow curve to FILE (PNG)")
    sh.add_argument("--json", action="store_true", help="JSON output")
    sh.set_defaults(func=cmd_shear)

    br = sub.add_parser("brick", help="Duran's brick on a slowly tilted slope (Fig. H)")
    br.add_argument(
        "--variant",
        choices=("coulomb", "bingham", "unified", "all"),
        default="all",
        help="(a) coulomb, (b) bingham, (c) unified, or all",
    )
    br.add_argument("--tilt-rate", type=float, default=None, help="d theta/dt (default 1e-3)")
    br.add_argument("--mu-s", type=float, default=None, help="static friction (default 0.5)")
    br.add_argument(
        "--T-Y",
        dest="T_Y",
        type=float,
        default=None,
        help="yield tension of the Bingham-like element (default 0.2)",
    )
    br.add_argument("--json", action="store_true", help="JSON output")
    br.add_argument("--plot", metavar="FILE", help="draw Fig. H to FILE (PNG)")
    br.set_defaults(func=cmd_brick)

    cv = sub.add_parser("convergence", help="error against grid and wall time (the trade)")
    cv.add_argument("--json", action="store_true", help="print one JSON object")
    cv.add_argument("--plot", metavar="FILE", help="draw error against cells and time (PNG)")
    cv.add_argument(
        "--sample",
        action="store_true",
        help="measure the error envelopes of natmetric.scenes.slope.accuracy over 80 cases of "
        "the box and check the default accuracy on 40 others (about 10 minutes)",
    )
    cv.set_defaults(func=cmd_convergence)

    be = sub.add_parser("bench", help="the generated kernel against its peers (one run)")
    be.add_argument("--json", action="store_true", help="print one JSON object")
    be.add_argument("--quick", action="store_true", help="tiny sizes (a smoke test)")
    be.set_defaults(func=cmd_bench)

    pa = sub.add_parser("paper", help="reproduce Fig. E, Fig. A1, Fig. A2 and compare")
    pa.add_argument("--out", required=True, help="output folder")
    pa.add_argument("--quick", action="store_true", help="a small sweep for a first look")
    pa.add_argument("--jobs", type=int, default=None, help="processes (default: all cores)")
    pa.set_defaults(func=cmd_paper)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except NatmetricInputError as exc:
        print(f"natmetric {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
