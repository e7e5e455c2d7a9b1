"""natmetric.scenes.rheo.cli: one subcommand per protocol with its own flags, and fit's
exit status."""

from pathlib import Path

import pytest

from natmetric.cli import main
from natmetric.cli.main import build_parser

ROOT = Path(__file__).parents[3]


def _help(args, capsys) -> str:
    assert main([*args, "--help"]) == 0
    return capsys.readouterr().out


def test_each_protocol_has_its_own_help_with_its_flags_defaults_and_ranges(capsys):
    general = _help(["rheo"], capsys)
    fc = _help(["rheo", "flow-curve"], capsys)
    assert fc != general and "--rates" in fc and "--stress" not in fc and "--amplitudes" not in fc
    assert "(default 0.001,0.00316228," in " ".join(fc.split())
    creep = _help(["rheo", "creep"], capsys)
    assert "--stress" in creep and "in [0, 1)" in creep and "(default 0.4)" in creep
    assert "--rate " not in creep


@pytest.mark.parametrize(
    "args",
    [
        ["rheo", "creep", "--rate", "2"],
        ["rheo", "saos", "--amplitudes", "0.1,0.2"],
        ["rheo", "startup", "--omega", "1"],
    ],
)
def test_a_flag_the_protocol_does_not_take_is_refused_by_name(args, capsys):
    assert main(args) == 2
    assert f"unrecognized arguments: {args[2]}" in capsys.readouterr().err


def test_yield_beside_a_fit_is_refused_not_dropped(tmp_path, capsys):
    path = tmp_path / "fit.json"
    path.write_text(
        '{"parameters": {"S": 100.0, "sigma_Y": 30.0, "eta_p": 1.0}, '
        '"uncertainties": {"S": 0.2, "sigma_Y": 0.07, "eta_p": 0.007}}'
    )
    assert main(["rheo", "flow-curve", "--fit", str(path), "--yield", "0.3"]) == 2
    assert "--yield and --fit both give sigma_Y/S" in capsys.readouterr().err


def test_a_protocols_errors_say_its_flags_and_its_name(capsys):
    assert main(["rheo", "creep", "--stress", "1.5", "-q"]) == 2
    err = capsys.readouterr().err
    assert "natmetric rheo creep: error: --stress (sigma_xz/S) must be in [0, 1)" in err
    assert main(["rheo", "laos", "--amplitudes", "-1"]) == 2
    assert "--amplitudes must be > 0" in capsys.readouterr().err


def test_quiet_and_verbose_on_every_protocol():
    rheo = build_parser()._subparsers._group_actions[0].choices["rheo"]
    for name, sub in rheo._subparsers._group_actions[0].choices.items():
        flags = {f for a in sub._actions for f in a.option_strings}
        assert {"-q", "--quiet", "-v", "--verbose"} <= flags, name


def test_a_protocol_runs_with_its_defaults(capsys):
    assert main(["rheo", "step", "--json", "-q"]) == 0
    assert '"protocol": "step-strain"' in capsys.readouterr().out


def test_the_fit_command_says_what_its_exit_status_means(capsys):
    assert "Exit status: 0 a good fit; 3 a poor one" in " ".join(_help(["fit"], capsys).split())


def test_the_fit_command_draws_every_models_curves_and_residuals(hb_csv, tmp_path):
    out = tmp_path / "fit.png"
    assert main(["fit", str(hb_csv), "--plot", str(out), "-q"]) == 3
    assert out.stat().st_size > 10_000


def test_predict_from_a_fit_at_the_ceiling_refuses_unless_accepted_then_says_what_depends(
    hb_fit, tmp_path, capsys
):
    path = tmp_path / "hb.json"
    path.write_text(hb_fit.to_json())
    args = ["predict", str(path), "--history", "slope", "--angle", "30", "--thickness",
            "0.004", "--density", "1500", "--duration", "1", "--samples", "3"]  # fmt: skip
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "sigma_Y is at the model's ceiling" in err and "--accept-unidentified" in err
    assert main([*args, "--accept-unidentified"]) == 0
    said = capsys.readouterr()
    assert "drawn log-uniform" in said.out
    assert "these conclusions depend on parameters the data do not determine: " in said.err


def test_laos_draws_a_fits_amplitude_sweep_only_at_its_own_frequency(tmp_path, caplog):
    """The worked example's amplitude sweep is measured at 10 rad/s: a LAOS run at
    omega = 1/tau0 (99 rad/s for its material) does not draw it beside its moduli (it
    says why and which --omega would), and the run at 10 rad/s does."""
    import json

    from natmetric.scenes.rheo.cli import _fit_data

    sweep = "examples/rheometer/sweep.csv"
    path = tmp_path / "fit.json"
    tau0 = 0.0101
    path.write_text(json.dumps({
        "parameters": {"S": 100.0, "sigma_Y": 30.0, "eta_p": 100.0 * tau0},
        "uncertainties": {"S": 0.2, "sigma_Y": 0.07, "eta_p": 0.007},
        "data": [str(ROOT / sweep)]}))  # fmt: skip
    assert _fit_data(str(path), "laos", 1.0, tau0) == []
    assert "not drawn: measured at 10 rad/s, the run at 99.01 rad/s (--omega 0.101" in caplog.text
    drawn = _fit_data(str(path), "laos", 10 * tau0, tau0)
    assert [d.source for d in drawn] == [str(ROOT / sweep)]
