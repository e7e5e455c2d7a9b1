"""Flags that apply together: a command refuses a flag that would do nothing.

A command declares, next to its flags, the situations in which some of them do
nothing (:class:`Idle`: ``--forcing`` with ``--history rest``, ``--density``
without ``--save``); the command line finds the flags typed (:func:`typed_flags`)
and, before the command runs, :func:`refuse_idle` refuses any typed flag that would
do nothing there, in one line naming it and why.  The rules are plain data on the
command's parser (:func:`declare`), so a test can list every command's rules.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

from natmetric.errors import NatmetricInputError


@dataclass(frozen=True)
class Idle:
    """Flags that do nothing in a situation.

    ``flags`` as typed (long forms, ``"--omega"``); ``when(args)`` is True in the
    situation; ``why`` says it for the error, completing "FLAG does nothing ..."
    (``"with --history rest: the layer never flowed"``)."""

    flags: tuple[str, ...]
    when: Callable[[argparse.Namespace], bool]
    why: str


def declare(parser: argparse.ArgumentParser, *rules: Idle) -> None:
    """Attach the rules to a command's parser (checked by :func:`refuse_idle`)."""
    known = {s for a in parser._actions for s in a.option_strings}
    for rule in rules:
        unknown = [f for f in rule.flags if f not in known]
        if unknown:
            raise ValueError(f"{parser.prog}: no flag {', '.join(unknown)}")
    parser.set_defaults(idle_rules=(*(parser.get_default("idle_rules") or ()), *rules))


def rules_of(parser: argparse.ArgumentParser) -> tuple[Idle, ...]:
    """The rules declared on a command's parser."""
    return tuple(parser.get_default("idle_rules") or ())


def typed_flags(parser: argparse.ArgumentParser, argv: Sequence[str]) -> frozenset[str]:
    """The flags typed on the command line for ``parser`` (each by its longest option
    string; an unambiguous abbreviation, as argparse allows, counts as its flag)."""
    longest = {}
    for action in parser._actions:
        for s in action.option_strings:
            longest[s] = max(action.option_strings, key=len)
    out = set()
    for token in argv:
        if not token.startswith("-") or token == "--" or token[1:2].isdigit():
            continue
        name = token.split("=", 1)[0]
        if name in longest:
            out.add(longest[name])
            continue
        matches = {longest[s] for s in longest if s.startswith("--") and s.startswith(name)}
        if name.startswith("--") and len(matches) == 1:
            out |= matches
    return frozenset(out)


def refuse_idle(args: argparse.Namespace, typed: Iterable[str]) -> None:
    """A :class:`NatmetricInputError` for the first typed flag that does nothing here."""
    typed = set(typed)
    for rule in getattr(args, "idle_rules", ()) or ():
        hit = [f for f in rule.flags if f in typed]
        if hit and rule.when(args):
            raise NatmetricInputError(f"{hit[0]} does nothing {rule.why}")


def refuse_empty(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """A :class:`NatmetricInputError` for the first option given an empty text
    (``--save ""``): no natmetric option means anything by it, and a file named "" would
    otherwise be silently not written."""
    for action in parser._actions:
        if not action.option_strings:
            continue
        value = getattr(args, action.dest, None)
        values = value if isinstance(value, list | tuple) else [value]
        if any(isinstance(v, str) and not v.strip() for v in values):
            raise NatmetricInputError(f"{max(action.option_strings, key=len)}: an empty "
                                      "value; give one or leave the option out")  # fmt: skip


def given(args: argparse.Namespace, flag: str) -> bool:
    """Whether ``flag`` was typed (the command line records them as ``args.typed``)."""
    return flag in (getattr(args, "typed", None) or ())


def param_arguments(parser: argparse.ArgumentParser, params, names: Iterable[str]) -> None:
    """One ``--NAME`` option (underscores as dashes) per parameter of ``names``, a float
    with the parameter's default and description; ``yield`` is read into ``yield_``."""
    for name in names:
        p = params[name]
        parser.add_argument(f"--{name.replace('_', '-')}",
                            dest="yield_" if name == "yield" else name, type=float,
                            default=p.default, help=p.describe())  # fmt: skip


def print_summary(summary: dict, as_json: bool) -> int:
    """Print a run's summary, one JSON object (``as_json``) or one ``key: value`` line each;
    the exit code: 0 for a run that ended ``ok``, 3 for one that did not (its summary
    says why)."""
    import json

    if as_json:
        print(json.dumps(summary))
    else:
        width = max(map(len, summary), default=0)
        for key, value in summary.items():
            print(f"{key:>{width}}: {value}")
    return 0 if summary.get("status") == "ok" else 3


def metres_arguments(parser: argparse.ArgumentParser, lengths: dict[str, tuple[str, str]],
                     body: str, params=None,
                     replaced: tuple[str, ...] = ("--gravity", "--yield")) -> None:  # fmt: skip
    """``--fit``, ``--density`` and one ``--STEM-m`` per length of a body given in metres.

    ``lengths`` maps each model length parameter to (its flag's stem, what it is): for the
    slump {"h": ("height", "the block's height H0"), ...}.  With ``--fit`` the model's
    lengths and the ``replaced`` flags (``--gravity`` and ``--yield``) come from the metres
    and the fit's material, so typing them is refused, and so are the metres without a fit
    (:func:`metres_inputs` converts, and checks what it gives against ``params``, the
    scene's parameters)."""
    flags = [f"--{stem}-m" for stem, _ in lengths.values()]
    parser.add_argument("--fit", metavar="FIT.json", default=None,
                        help=f"a fit's material (natmetric fit --json): the {body} is then "
                             f"given in metres ({', '.join(flags)}) with --density, and the "
                             "results are in SI units too (default: model units)")  # fmt: skip
    parser.add_argument("--density", type=float, default=None,
                        help="the paste's density, kg/m^3, > 0 (with --fit; default: none)")
    for stem, what in lengths.values():
        parser.add_argument(f"--{stem}-m", type=float, default=None,
                            help=f"{what} in metres, > 0 (with --fit; default: none)")
    model = [f"--{p.replace('_', '-')}" for p in lengths]
    declare(parser, Idle((*model, *replaced), lambda a: a.fit is not None,
                         f"with --fit: the {body} is given in metres ({', '.join(flags)}) "
                         "and the material is the fit's"),
            Idle(("--density", *flags), lambda a: a.fit is None,
                 "without --fit: metres convert with a fit's material"))  # fmt: skip
    parser.set_defaults(metres=(lengths, body, params or {}))


def metres_inputs(args: argparse.Namespace, also: tuple[str, ...] = ()):
    """The body in metres of a fit's material (the flags of :func:`metres_arguments`),
    converted into the model's lengths, ``gravity`` and ``yield_`` on ``args``:
    (material, density), or (None, None) in model units.  ``also`` names further
    options (``args`` attributes) a body in metres needs, listed with the missing ones."""
    if args.fit is None:  # (metres without a fit are refused as idle flags)
        return None, None
    from natmetric.studies.units import body_in_model_units, read_material

    lengths, body, params = args.metres
    metres = {f"{stem.replace('-', '_')}_m": param for param, (stem, _) in lengths.items()}
    missing = [f"--{d[:-2].replace('_', '-')}-m" for d in metres if getattr(args, d) is None]
    missing += [f"--{a.replace('_', '-')}" for a in also if getattr(args, a) is None]
    if args.density is None:
        missing.insert(0, "--density")
    if missing:
        raise NatmetricInputError(f"a {body} in metres with --fit also needs "
                                  f"{', '.join(missing)}", ("density", *metres, *also))  # fmt: skip
    material = read_material(args.fit).material
    given = {d: (param, getattr(args, d)) for d, param in metres.items()}
    for k, v in body_in_model_units(material, args.density, given).items():
        name = "yield" if k == "yield_" else k
        if name in params:
            try:
                params[name].check(name, v)
            except NatmetricInputError as err:
                raise NatmetricInputError(
                    f"the {body} in metres, with the fit's material, is outside the model's "
                    f"range: {err} (set by --density and the --*-m lengths)",
                    ("density", *metres)) from None
        setattr(args, k, v)
    return material, args.density
