"""The rheometer's subcommands: rheo (the protocols) and fit (to data)."""

from __future__ import annotations

import argparse
import logging

from natmetric.errors import NatmetricInputError
from natmetric.numerics.windows import json_text
from natmetric.studies.figures import plot_target, save

LOG = logging.getLogger(__name__)
PROTOCOLS = ("flow-curve", "startup", "creep", "relax", "step", "saos", "laos")
#: exit status of ``natmetric fit`` when the model does not describe the data or a bound
#: or the model's ceiling holds a parameter (2 is bad input, 1 an optimizer that failed)
POOR_FIT = 3


def _floats(text: str) -> list[float]:
    """A comma-separated list of numbers (the argparse type of --rates and friends)."""
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers separated by commas, got {text!r}") \
            from None  # fmt: skip
    if not values:
        raise argparse.ArgumentTypeError("expected one or more numbers")
    return values


def _level(text: str) -> float:
    """A relative noise level: 0.02 or 2%."""
    try:
        value = float(text[:-1]) / 100 if text.endswith("%") else float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a level such as 0.02 or 2%, got {text!r}") \
            from None  # fmt: skip
    return value


def _list(values) -> str:
    return ",".join(f"{v:g}" for v in values)


#: each protocol's own flags: (flag, dest, type, help with its unit and range, default)
def _protocol_flags() -> dict[str, list[tuple]]:
    from natmetric.scenes.rheo.api import DEFAULTS as D

    return {
        "flow-curve": [("--rates", "rates", _floats, "shear rates, 1/tau0, each > 0, "
                        "comma-separated", _list(D["flow-curve"]["rates"]))],
        "startup": [("--rate", "rate", float, "shear rate, 1/tau0, > 0", D["startup"]["rate"]),
                    ("--t-end", "t_end", float, "end time, tau0, > 0",
                     "until steady: 400 + 30 (sigma_Y/S)/rate")],
        "creep": [("--stress", "stress", float, "imposed sigma_xz/S, in [0, 1)",
                   D["creep"]["stress"]),
                  ("--t-end", "t_end", float, "end time, tau0, > 0", D["creep"]["t_end"])],
        "relax": [("--rate", "rate", float, "shear rate before cessation, 1/tau0, > 0",
                   D["relax"]["rate"]),
                  ("--t-flow", "t_flow", float, "time of steady shear, tau0, > 0",
                   "until steady: 400 + 30 (sigma_Y/S)/rate"),
                  ("--t-after", "t_after", float, "time after cessation, tau0, > 0",
                   D["relax"]["t_after"])],
        "step": [("--strain", "strain", float, "the strain step, finite", D["step"]["strain"]),
                 ("--t-end", "t_end", float, "end time, tau0, > 0", D["step"]["t_end"])],
        "saos": [("--omegas", "omegas", _floats, "angular frequencies, 1/tau0, each > 0, "
                  "comma-separated", _list(D["saos"]["omegas"])),
                 ("--amplitude", "amplitude", float, "strain amplitude, > 0",
                  "a tenth of the yield amplitude (1e-3 without yield)")],
        "laos": [("--amplitudes", "amplitudes", _floats, "strain amplitudes, each > 0, "
                  "comma-separated", _list(D["laos"]["amplitudes"])),
                 ("--omega", "omega", float, "angular frequency, 1/tau0, > 0",
                  D["laos"]["omega"])],
    }  # fmt: skip


#: a library parameter name -> the protocol's flag dest, where they differ
ALIASES = {"flow-curve": {"rate": "rates"}, "saos": {"omega": "omegas"},
           "laos": {"amplitude": "amplitudes"}}  # fmt: skip
DOC = {"flow-curve": "steady shear stress against the rate, beside the closed form of (*3)",
       "startup": "stress growth at a constant rate: the overshoot, then the flow curve",
       "creep": "the strain under an imposed shear stress",
       "relax": "relaxation after steady shear: the residual stress, the memory",
       "step": "a strain step, then no rate: a solid below yield",
       "saos": "a frequency sweep at a small amplitude: G', G''",
       "laos": "an amplitude sweep: G', G'', I3/I1, the crossover and the flow point"}  # fmt: skip


def _material(args):
    """(Material or None, sigma_Y/S) from --fit or --yield (not both)."""
    from natmetric.scenes.rheo.api import YIELD

    if not args.fit:
        return None, YIELD if args.yield_ is None else args.yield_
    if args.yield_ is not None:
        raise NatmetricInputError("--yield and --fit both give sigma_Y/S: give one (the fit's "
                                  "is sigma_Y/S of its material)")  # fmt: skip
    from natmetric.scenes.rheo.fit import read_fit

    m = read_fit(args.fit).material
    return m, m.yield_


def _lissajous_path(plot: str):
    """Where ``rheo laos --plot FILE`` draws its Lissajous-Bowditch curves, beside FILE."""
    from pathlib import Path

    path = Path(plot)
    return path.with_name(f"{path.stem}_lissajous{path.suffix}")


#: the attributes of a Dataset's file that its JSON leaves out (they describe the file)
FILE_ONLY = ("Conventions", "title", "references", "units_note")


def _json_of(ds) -> dict:
    """A protocol's Dataset as JSON: its attributes, its results (0-d variables) as
    numbers (null where not known) and its curves as lists."""
    from natmetric.studies.dataset import results_of

    out = {k: v for k, v in results_of(ds).items() if k not in FILE_ONLY}
    for name in (*ds.coords, *ds.data_vars):
        if ds[name].ndim:
            out[name] = [float(v) for v in ds[name].values]
    return out


#: the data set of a fit that a protocol's figure draws: (kind, axis) by protocol
DRAWS = {"flow-curve": ("flow-curve", "shear_rate"), "saos": ("oscillation", "angular_frequency"),
         "laos": ("oscillation", "strain_amplitude")}  # fmt: skip


def _fit_data(fit_path: str, protocol: str, omega: float | None = None,
              tau0: float = 1.0) -> list:
    """The data sets of a fit file that the protocol's figure draws (its own kind), read
    from where the fit was made or beside the fit file; a file no longer there is said
    in a warning and left out, and so is an amplitude sweep measured at another
    frequency than the run's ``omega`` (1/tau0, tau0 in s): its moduli are not the run's."""
    from pathlib import Path

    import numpy as np

    from natmetric.scenes.rheo.data import read_any
    from natmetric.scenes.rheo.fit import read_fit

    if protocol not in DRAWS:
        return []
    kind, axis = DRAWS[protocol]
    out = []
    for source in read_fit(fit_path).sources:
        path = Path(source)
        if not path.exists() and (Path(fit_path).parent / source).exists():
            path = Path(fit_path).parent / source
        try:
            sets = read_any(path)
        except NatmetricInputError as exc:
            LOG.warning("the fit's data %s are not drawn: %s", source, exc)
            continue
        for d in (d for d in sets if d.kind == kind and d.axis == axis):
            measured = d.columns.get("angular_frequency")
            if omega is not None and measured is not None and len(measured):
                at, run_at = float(np.median(measured)), omega / tau0
                if abs(at - run_at) > 0.05 * run_at:
                    LOG.warning("the fit's data %s are not drawn: measured at %.4g rad/s, "
                                "the run at %.4g rad/s (--omega %.4g runs at theirs)",
                                source, at, run_at, at * tau0)  # fmt: skip
                    continue
            out.append(d)
    return out


def cmd_rheo(args: argparse.Namespace) -> int:
    from natmetric.scenes.rheo import api, figures
    from natmetric.scenes.rheo import flow as f
    from natmetric.studies.dataset import check_distinct, check_output

    lissajous = _lissajous_path(args.plot) if args.plot and args.protocol == "laos" else None
    check_distinct({"--plot": args.plot, "the Lissajous figure": lissajous, "--save": args.save})
    if args.plot:
        plot_target(args.plot)
    if lissajous:
        plot_target(lissajous)
    if args.save:
        check_output(args.save, (".nc",), "--save")
    material, y = _material(args)
    p = args.protocol
    kw = {"yield_": None if material else y, "material": material}
    extra = None
    if p == "flow-curve":
        ds, draw = api.flow_curve(args.rates, **kw), figures.flow_curve
    elif p == "startup":
        ds, draw = api.startup(args.rate, t_end=args.t_end, **kw), figures.time_series
    elif p == "creep":
        ds, draw = api.creep(args.stress, t_end=args.t_end, **kw), figures.time_series
    elif p == "relax":
        ds = api.relax(args.rate, t_flow=args.t_flow, t_after=args.t_after, **kw)
        draw = figures.time_series
    elif p == "step":
        ds, draw = api.step(args.strain, t_end=args.t_end, **kw), figures.time_series
    elif p == "saos":
        ds, draw = api.saos(args.omegas, amplitude=args.amplitude, **kw), figures.moduli
    else:
        ds, draw = api.laos(args.amplitudes, omega=args.omega, **kw), figures.moduli
        ya = float(ds["yield_amplitude"])
        extra = [f.oscillation(a, args.omega, y)[1] for a in (0.5 * ya, 2 * ya, 8 * ya)]
    if args.plot:
        omega = args.omega if p == "laos" else None
        data = _fit_data(args.fit, p, omega, material.tau0) if material is not None else []
        save(draw(ds, data=data) if data else draw(ds), args.plot)
        if extra:
            save(figures.lissajous(extra), lissajous)
            LOG.info("wrote %s", lissajous)
    if args.save:
        from natmetric.studies.dataset import to_netcdf

        LOG.info("wrote %s", to_netcdf(ds, args.save))
    if args.json:
        print(json_text(_json_of(ds)))
    else:
        from natmetric.studies.dataset import results_of

        for k, v in results_of(ds).items():
            if k not in FILE_ONLY:
                print(f"{k:>24}: {v}")
    return 0


def _bounds(items) -> dict[str, tuple[float, float]]:
    bounds = {}
    for item in items or []:
        name, _, rng = item.partition("=")
        lo, _, hi = rng.partition(":")
        try:
            bounds[name.strip()] = (float(lo), float(hi))
        except ValueError:
            raise NatmetricInputError(f"--bound expects NAME=LOW:HIGH, got {item!r}") from None
        if name.strip() not in ("S", "sigma_Y", "eta_p") or not 0 < float(lo) < float(hi):
            raise NatmetricInputError(
                f"--bound {item}: NAME is S, sigma_Y or eta_p and 0 < LOW < HIGH (SI units)"
            )
    return bounds


def _print_fit(summary: dict) -> None:
    from natmetric.studies.units import HELD

    units = summary["units"]
    for name, value in summary["parameters"].items():
        unc, status = summary["uncertainties"][name], summary["status"][name]
        tail = f"+- {unc:.3g} {units[name]}" if status == "identified" else HELD[status]
        print(f"{name:>8} = {value:.5g} {units[name]} {tail}")
    if summary["uncertainties_hold"]:
        print(
            f"(the uncertainties hold {', '.join(summary['uncertainties_hold'])} at "
            f"{'its value' if len(summary['uncertainties_hold']) == 1 else 'their values'})"
        )
    d = summary["derived"]
    print(
        f"steady flow starts at {d['steady_yield_stress_Pa']:.4g} Pa (the flow curve's "
        f"yield stress), tau0 = {d['tau0_s']:.3g} s"
    )
    print("correlation (S, sigma_Y, eta_p):")
    for row in summary["correlation"]["matrix"]:
        print("   " + " ".join(" ---  " if v is None else f"{v:+.3f}" for v in row))
    for src, c in summary["diagnostics"]["sets"].items():
        noise = (f"{100 * c['noise']:.2g} % ({c['noise_source']})" if c["noise"] is not None
                 else c["noise_source"])  # fmt: skip
        runs = ", ".join(f"{col} {s['runs']} runs ({s['expected_runs']:.1f} expected, "
                         f"p = {s['runs_p']:.2g}), lag-1 {s['lag1']:+.2f}"
                         for col, s in c["structure"].items())  # fmt: skip
        print(f"residual rms {100 * c['rms']:.3g} % against a noise of {noise} in {src}: {runs}")
    print(f"verdict: {summary['diagnostics']['verdict']}")
    for flag in summary["diagnostics"]["flags"]:
        print(f"  flagged: {flag}")
    rows = summary.get("comparison") or []
    if rows:
        print("models on the same data, ranked by AIC (lower is better; tied within 2):")
        print(f"  {'model':<46} {'k':>2} {'rms':>7} {'AIC':>9} {'BIC':>9} {'dAIC':>7}")
        for row in rows:
            print(
                f"  {row['model']:<46} {row['k']:>2} {100 * row['rms']:>6.2f}% "
                f"{row['aic']:>9.2f} {row['bic']:>9.2f} {row['delta_aic']:>7.2f}"
            )
            parts = []
            for p, v in row["parameters"].items():
                u = row["uncertainties"][p]
                unit = "" if row["units"][p] == "1" else f" {row['units'][p]}"
                parts.append(f"{p} = {v:.4g}" + (f" +- {u:.2g}" if u is not None else "") + unit)
            print("      " + ", ".join(parts))
        print(f"ranking: {summary['ranking']}")


def cmd_fit(args: argparse.Namespace) -> int:
    from natmetric.scenes.rheo.fit import fit
    from natmetric.studies.dataset import check_distinct

    check_distinct({**{f"the data file {d}": d for d in args.data}, "--plot": args.plot})
    if args.plot:
        plot_target(args.plot)
    result = fit(*args.data, bounds=_bounds(args.bound), noise=args.noise)
    summary = result.summary()
    if args.plot:
        from natmetric.scenes.rheo import figures

        save(figures.fit_curves(result), args.plot)
        LOG.info("wrote %s", args.plot)
    if args.json:
        print(json_text(summary, indent=1))
    else:
        _print_fit(summary)
    if not result.converged:
        return 1
    return 0 if result.diagnostics.good else POOR_FIT


def _quiet(parser: argparse.ArgumentParser) -> None:
    """-q / -v on a protocol's parser, leaving the rheo command's own when not given."""
    group = parser.add_mutually_exclusive_group()
    group.add_argument("-q", "--quiet", action="count", default=argparse.SUPPRESS,
                       help="print only the results and warnings (no progress)")  # fmt: skip
    group.add_argument("-v", "--verbose", action="count", default=argparse.SUPPRESS,
                       help="say more about what is done")  # fmt: skip


def add_commands(sub) -> None:
    """Add ``rheo`` and ``fit`` to the command line's subparsers."""
    rh = sub.add_parser(
        "rheo", help="the standard rheometric protocols on the model",
        description="The standard rheometric protocols on homogeneous 3-D simple shear, in "
        "the units of section IV D (stress S, time tau0). Each protocol takes its own "
        "flags: natmetric rheo PROTOCOL --help.")  # fmt: skip
    protocols = rh.add_subparsers(dest="protocol", required=True, metavar="PROTOCOL")
    for name, flags in _protocol_flags().items():
        p = protocols.add_parser(name, help=DOC[name], description=f"natmetric rheo {name}: "
                                 f"{DOC[name]}.")  # fmt: skip
        for flag, dest, kind, text, default in flags:
            shown = default if isinstance(default, str) else f"{default:g}"
            value = None if isinstance(default, str) else default  # the library's default
            p.add_argument(flag, dest=dest, type=kind, default=value,
                           help=f"{text} (default {shown})")  # fmt: skip
        p.add_argument("--yield", dest="yield_", type=float, default=None, metavar="YIELD",
                       help="sigma_Y/S, in [0, 1) (default 0.3; not with --fit)")  # fmt: skip
        p.add_argument("--fit", metavar="FIT.json",
                       help="a fit's material (natmetric fit --json): its sigma_Y/S, the "
                            "results in SI units too, and its data in the figure (default: "
                            "model units only; not with --yield)")  # fmt: skip
        p.add_argument("--json", action="store_true", help="print one JSON object")
        p.add_argument("--save", metavar="FILE.nc",
                       help="write the Dataset as NetCDF with CF-1.10 metadata (an "
                            "existing FILE is replaced whole; default: no file)")  # fmt: skip
        p.add_argument("--plot", metavar="FILE",
                       help="draw the protocol's figure to FILE, PNG (default: none)")
        _quiet(p)
        p.set_defaults(func=cmd_rheo, command=f"rheo {name}", command_parser=p,
                       flag_aliases=ALIASES.get(name, {}))  # fmt: skip

    fi = sub.add_parser(
        "fit",
        help="fit S, sigma_Y and eta_p to rheometer data, beside the standard models",
        description="Fit S, sigma_Y and eta_p to rheometer data (natmetric's CSV files or "
        "an instrument's tab- or semicolon-separated export), say whether the model "
        "describes the data, and rank it with Bingham, Herschel-Bulkley, Casson and the "
        "elastic, perfectly plastic element by AIC.",
        epilog=f"Exit status: 0 a good fit; {POOR_FIT} a poor one (systematic residuals, "
        "residuals above the noise, or a parameter held by a bound or the model's "
        "ceiling; the output says which); 1 the optimizer did not converge; 2 bad input.",
    )
    fi.add_argument("data", nargs="+", help="data files: CSV with 'name [unit]' headers, or "
                                            "an instrument's export")  # fmt: skip
    fi.add_argument("--bound", action="append", metavar="NAME=LOW:HIGH",
                    help="bounds of S, sigma_Y or eta_p in SI units, 0 < LOW < HIGH "
                         "(repeatable; default 1e-3:1e12)")  # fmt: skip
    fi.add_argument("--noise", type=_level, metavar="LEVEL",
                    help="the data's relative noise, in (0, 1) or as a percentage: 0.02 or 2%% "
                         "(default: estimated from replicates or a smooth fit)")  # fmt: skip
    fi.add_argument("--plot", metavar="FILE", help="draw the data, every model's curves and "
                                                   "the residuals to FILE, PNG (default: "
                                                   "none)")  # fmt: skip
    fi.add_argument("--json", action="store_true", help="print the fit file (JSON)")
    fi.set_defaults(func=cmd_fit)

