"""Flags that do nothing together are refused, on every command: a table over the parser.

Every optional flag of every command (each rheometer protocol a command of its own)
is either listed in ALWAYS (it does something whatever else is given) or has a row in
IDLE: a command line where it would do nothing, which must exit 2 with one line
naming it and write nothing.  A new flag that is in neither fails the coverage test,
and a declared rule that no row exercises fails too.  The help of every command says
each flag's default (or that it is required) and, for a number, its range.
"""

import argparse
import json
from pathlib import Path

import pytest

from natmetric.cli import main
from natmetric.cli.main import build_parser
from natmetric.studies.flags import rules_of, typed_flags

ROOT = Path(__file__).parent.parent.parent
EX = str(ROOT / "examples")

#: flags that act whatever else is given, by command
ALWAYS = {
    "verify": {"--list"},
    "codegen": set(),
    "derive": set(),
    "run": {"--set", "--t-end", "--json", "--save", "--fit"},
    "brick": {"--variant", "--json", "--plot"},
    "crack": {"--history", "--yield", "--dry-rate", "--strength", "--dry-until", "--json",
              "--plot"},
    "crack-map": {"--dry-rate", "--strength", "--history", "--h", "--out", "--resume",
                  "--overwrite",
                  "--scheduler", "--plot", "--quick"},
    "predict": {"--history", "--thickness", "--density", "--duration", "--samples",
                "--accept-unidentified", "--json"},
    "fit": {"--bound", "--noise", "--plot", "--json"},
    "shear": {"--yield", "--table", "--plot", "--json"},
    "slope": {"--h", "--forcing", "--yield", "--t-star", "--t-end", "--cells", "--accuracy",
              "--cfl", "--omega", "--json", "--plot", "--save", "--fit"},
    "sweep": {"--preset", "--out", "--resume", "--overwrite", "--parquet", "--scheduler",
              "--full-runs"},
    "convergence": {"--json", "--sample"},
    "bench": {"--json", "--quick"},
    "paper": {"--out", "--quick", "--jobs"},
    "slope3d": {"--h", "--t-star", "--t-end", "--cells", "--accuracy", "--cfl", "--omega",
                "--table", "--json"},
    "couette": {"--h", "--speed", "--yield", "--t-end", "--cells", "--json"},
    "slump": {"--kappa", "--slip", "--t-end", "--cells", "--samples", "--fit", "--out",
              "--figure", "--json"},
    "incline": {"--angle", "--kappa", "--slip", "--t-end", "--cells", "--samples", "--reach",
                "--fit", "--out", "--json"},
    "layer2d": {"--t-star", "--kappa", "--t-end", "--cells", "--columns", "--fit", "--json"},
    "deposit": {"--history", "--h", "--length", "--gravity", "--angle", "--yield", "--kappa",
                "--slip", "--t-end", "--t-cut", "--cells", "--samples", "--reach", "--json",
                "--plot", "--save", "--wall-traction"},
    "deposit-table": {"--out", "--cells", "--t-end", "--resume", "--overwrite", "--scheduler",
                      "--quick", "--history"},
}  # fmt: skip
for _protocol, _own in {"flow-curve": {"--rates"}, "startup": {"--rate", "--t-end"},
                        "creep": {"--stress", "--t-end"},
                        "relax": {"--rate", "--t-flow", "--t-after"},
                        "step": {"--strain", "--t-end"}, "saos": {"--omegas"},
                        "laos": {"--amplitudes", "--omega"}}.items():  # fmt: skip
    ALWAYS[f"rheo {_protocol}"] = {*_own, "--json", "--save", "--plot"}
ALWAYS["rheo saos"].add("--amplitude")

CRACK = ["crack", "--dry-rate", "0.01", "--strength", "0.3"]
FIT = "{fit}"
PRED = ["predict", FIT, "--thickness", "0.01", "--density", "1500", "--duration", "1"]
MAP = ["crack-map", "--dry-rate", "0.01", "--strength", "0.3", "--out", "{tmp}/m.csv"]
SL = ["slope", "--h", "1", "--forcing", "0.6", "--yield", "0.3"]
#: (command, flag, argv, words of the one-line error): the flag does nothing there
IDLE = [
    *[("slump", flag, ["slump", "--fit", FIT, flag, "1"], f"{flag} does nothing with --fit")
      for flag in ("--h", "--width", "--gravity", "--yield")],
    *[("slump", flag, ["slump", flag, "1"], f"{flag} does nothing without --fit")
      for flag in ("--density", "--height-m", "--half-width-m")],
    *[("incline", flag, ["incline", "--fit", FIT, flag, "1"], f"{flag} does nothing with --fit")
      for flag in ("--h", "--length", "--gravity", "--yield")],
    *[("incline", flag, ["incline", flag, "1"], f"{flag} does nothing without --fit")
      for flag in ("--density", "--thickness-m", "--length-m")],
    *[("layer2d", flag, ["layer2d", "--fit", FIT, flag, "1"], f"{flag} does nothing with --fit")
      for flag in ("--h", "--forcing", "--yield")],
    *[("layer2d", flag, ["layer2d", flag, "1"], f"{flag} does nothing without --fit")
      for flag in ("--density", "--thickness-m", "--angle")],
    ("verify", "--topic", ["verify", "--list", "--topic", "slope"],
     "--topic does nothing with --list"),
    ("verify", "--latex", ["verify", "--brief", "--latex"], "--latex does nothing with --brief"),
    ("verify", "--brief", ["verify", "--list", "--brief"], "--brief does nothing with --list"),
    ("verify", "--jobs", ["verify", "--list", "--jobs", "2"], "--jobs does nothing with --list"),
    ("codegen", "--check", ["codegen", "slope", "--check"], "--check applies to the built-in"),
    ("codegen", "--out", ["codegen", "--out", "{tmp}"], "--out needs a SCENE"),
    ("derive", "--json", ["derive", "slope", "--json", "--latex"], "two formats: give one"),
    ("derive", "--latex", ["derive", "shear", "--latex", "--json"], "two formats: give one"),
    ("run", "--cfl", ["run", f"{EX}/planar_extension.py:scene", "--cfl", "5"],
     "--cfl does nothing for a homogeneous scene"),
    ("run", "--cells", ["run", "shear", "--cells", "20"], "--cells does nothing for a homogeneous"),
    ("run", "--density", ["run", "shear", "--fit", FIT, "--density", "1500"],
     "--density does nothing without --save"),
    ("brick", "--tilt-rate", ["brick", "--variant", "coulomb", "--tilt-rate", "0.01"],
     "--tilt-rate does nothing with --variant coulomb"),
    ("brick", "--mu-s", ["brick", "--variant", "bingham", "--mu-s", "0.4"],
     "--mu-s does nothing with --variant bingham"),
    ("brick", "--T-Y", ["brick", "--variant", "unified", "--T-Y", "0.3"],
     "--T-Y does nothing with --variant coulomb or unified"),
    *[("crack", flag, [*CRACK, "--history", "rest", flag, value],
       f"{flag} does nothing with --history rest")
      for flag, value in (("--h", "3"), ("--forcing", "0.6"), ("--t-star", "50"),
                          ("--t-end", "100"), ("--cells", "20"), ("--accuracy", "0.05"),
                          ("--cfl", "0.5"), ("--omega", "0.3"), ("--along", "y"))],
    ("crack", "--omega", [*CRACK, "--omega", "0.3"], "--omega does nothing with --history slope"),
    ("crack", "--along", [*CRACK, "--history", "shake", "--omega", "0.3", "--along", "x"],
     "--along does nothing with --history shake"),
    ("crack-map", "--omega", [*MAP, "--omega", "2"], "--omega does nothing with --history slope"),
    ("crack-map", "--jobs", [*MAP, "--scheduler", "tcp://127.0.0.1:1", "--jobs", "2"],
     "--jobs does nothing with --scheduler"),
    ("deposit", "--dry-rate", ["deposit", "--dry-rate", "0.01"],
     "--dry-rate does nothing without --strength"),
    ("deposit", "--strength", ["deposit", "--strength", "0.08"],
     "--strength does nothing without --dry-rate"),
    ("deposit", "--t-cut", ["deposit", "--t-cut", "50"],
     "--t-cut does nothing with --history release"),
    ("deposit", "--slip", ["deposit", "--history", "supply-cut", "--slip", "0.1"],
     "--slip does nothing with --history supply-cut"),
    ("deposit-table", "--jobs", ["deposit-table", "--out", "{tmp}/t.csv", "--scheduler",
                                 "tcp://127.0.0.1:1", "--jobs", "2"],
     "--jobs does nothing with --scheduler"),
    ("predict", "--angle", [*PRED, "--history", "shake", "--amplitude", "0.005", "--frequency",
                            "4", "--angle", "10"],
     "--angle applies to the slope or supply-cut history"),
    ("predict", "--amplitude", [*PRED, "--history", "slope", "--angle", "10", "--amplitude",
                                "0.005"], "--amplitude applies to the shake history"),
    ("predict", "--frequency", [*PRED, "--history", "slope", "--angle", "10", "--frequency",
                                "4"], "--frequency applies to the shake history"),
    ("predict", "--dry-rate", [*PRED, "--history", "slope", "--angle", "10", "--dry-rate",
                               "0.1"], "--strength"),
    ("predict", "--strength", [*PRED, "--history", "slope", "--angle", "10", "--strength",
                               "30"], "--dry-rate"),
    *[(f"rheo {p}", flag, ["rheo", p, "--yield", "0.2", "--fit", FIT], "give one")
      for p in ("flow-curve", "startup", "creep", "relax", "step", "saos", "laos")
      for flag in ("--yield", "--fit")],
    ("shear", "--rate", ["shear", "--table", "--rate", "0.1"], "without --rate"),
    ("shear", "--stress", ["shear", "--stress", "0.5", "--rate", "0.1"], "without --rate"),
    ("slope", "--history-every", [*SL, "--history-every", "1"],
     "--history-every does nothing without --save"),
    ("slope", "--density", [*SL, "--density", "1500"], "--density does nothing without --save"),
    ("sweep", "--accuracy", ["sweep", "{tmp}/c45.csv", "--accuracy", "0.01", "--out",
                             "{tmp}/o.csv"], "--accuracy does nothing for"),
    ("sweep", "--jobs", ["sweep", "--preset", "paper-quick", "--out", "{tmp}/o.csv",
                         "--scheduler", "tcp://127.0.0.1:1", "--jobs", "2"],
     "--jobs does nothing with --scheduler"),
    ("convergence", "--plot", ["convergence", "--sample", "--plot", "{tmp}/c.png"],
     "--plot does nothing with --sample"),
    ("slope3d", "--forcing", ["slope3d", "--table", "--forcing", "0.6"],
     "--forcing does nothing with --table"),
    ("slope3d", "--yield", ["slope3d", "--table", "--yield", "0.3"],
     "--yield does nothing with --table"),
    ("slope3d", "--plot", ["slope3d", "--forcing", "0.6", "--yield", "0.3", "--plot",
                           "{tmp}/x.png"], "--plot does nothing without --table"),
]  # fmt: skip


def _commands() -> dict[str, argparse.ArgumentParser]:
    """Every command the parser has, by name (a rheometer protocol is ``rheo NAME``)."""
    out = {}

    def walk(parser, name):
        for a in parser._actions:
            if isinstance(a, argparse._SubParsersAction):
                for n, sp in a.choices.items():
                    walk(sp, f"{name} {n}".strip())
                return
        out[name] = parser

    walk(build_parser(), "")
    return out


def _options(parser) -> dict[str, argparse.Action]:
    return {max(a.option_strings, key=len): a for a in parser._actions if a.option_strings
            and not isinstance(a, argparse._HelpAction | argparse._VersionAction)
            and a.dest not in ("quiet", "verbose")}  # fmt: skip


def test_every_flag_of_every_command_is_in_the_table():
    commands = _commands()
    assert set(commands) == set(ALWAYS), "a command is missing from ALWAYS"
    for name, parser in commands.items():
        idle = {flag for cmd, flag, _, _ in IDLE if cmd == name}
        missing = set(_options(parser)) - ALWAYS[name] - idle
        assert not missing, f"{name}: {sorted(missing)} neither always act nor have an idle row"
        unknown = (ALWAYS[name] | idle) - set(_options(parser))
        assert not unknown, f"{name}: the table names flags it has not: {sorted(unknown)}"


def test_every_declared_rule_is_exercised_by_a_row():
    for name, parser in _commands().items():
        rows = {flag for cmd, flag, _, _ in IDLE if cmd == name}
        for rule in rules_of(parser):
            assert set(rule.flags) <= rows, f"{name}: {rule.why} has no row for every flag"


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("flags")
    fit = tmp / "fit.json"
    fit.write_text(json.dumps({"parameters": {"S": 100.0, "sigma_Y": 30.0, "eta_p": 1.0},
                               "uncertainties": {"S": 1.0, "sigma_Y": 1.0, "eta_p": 0.01}}))
    (tmp / "c45.csv").write_text("h,forcing,yield,t_star,t_end,cells\n1,0.2,0.3,5,10,45\n")
    return tmp


@pytest.mark.parametrize("command,flag,argv,words", IDLE,
                         ids=[f"{c} {f} {i}" for i, (c, f, _, _) in enumerate(IDLE)])
def test_a_flag_that_does_nothing_is_refused_in_one_line(command, flag, argv, words, files,
                                                         tmp_path, capsys, monkeypatch):
    work = tmp_path
    monkeypatch.chdir(work)
    args = [a.format(tmp=work, fit=files / "fit.json") for a in argv]
    (work / "c45.csv").write_text((files / "c45.csv").read_text())
    before = set(work.iterdir())
    code = main(args)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2, err
    assert len(err) == 1 and words in err[0] and "Traceback" not in err[0], err
    assert set(work.iterdir()) == before  # nothing written


@pytest.mark.slow
def test_the_same_flags_do_something_where_they_apply(tmp_path, capsys):
    """The rule looks at the situation: --history-every shapes a saved file, --cfl steers
    a column, --mu-s the unified brick."""
    assert main([*SL, "--t-star", "5", "--t-end", "10", "--save", str(tmp_path / "a.nc"),
                 "--history-every", "1", "--json", "-q"]) == 0
    assert main(["run", "slope", "--set", "h=1", "--set", "t_star=5", "--set", "t_end=10",
                 "--cfl", "0.5", "--json", "-q"]) == 0
    assert main(["brick", "--variant", "unified", "--mu-s", "0.4", "--json", "-q"]) == 0
    capsys.readouterr()


def test_typed_flags_reads_abbreviations_and_equals_signs():
    parser = _commands()["crack"]
    typed = typed_flags(parser, ["crack", "--hist=rest", "--forc", "0.6", "--h", "-2", "-q"])
    assert typed == {"--history", "--forcing", "--h", "--quiet"}


def test_every_flag_says_its_default_and_its_range():
    for name, parser in _commands().items():
        for flag, a in _options(parser).items():
            if isinstance(a, argparse._StoreTrueAction | argparse._CountAction):
                continue
            text = a.help or ""
            assert "default" in text or "required" in text, f"{name} {flag}: {text!r}"
            if a.type in (float, int):
                assert any(w in text for w in ("> ", ">= ", "in [", "in (", "finite")), (
                    f"{name} {flag}: no range in {text!r}")
