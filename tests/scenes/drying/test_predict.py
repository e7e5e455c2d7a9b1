"""natmetric.scenes.drying.predict: from a fit file to the memory of an experiment."""

import json

import pytest

from natmetric.cli import main
from natmetric.errors import NatmetricInputError
from natmetric.scenes.drying.predict import Experiment, case_of, predict
from natmetric.studies.units import Material

FIT = {"parameters": {"S": 100.0, "sigma_Y": 30.0, "eta_p": 1.0},
       "uncertainties": {"S": 2.0, "sigma_Y": 0.6, "eta_p": 0.03}, "correlation": None}  # fmt: skip
SHAKE = Experiment("shake", thickness=0.01, density=1500.0, duration=1.0, amplitude=0.005,
                   frequency=4.0, dry_rate=0.1, strength=30.0)  # fmt: skip


def test_the_experiment_in_the_papers_units():
    case, drying = case_of(Material(**FIT["parameters"]), SHAKE)
    l0 = 1.0 / (1500.0 * 100.0) ** 0.5
    assert case.h == pytest.approx(0.01 / l0) and case.t_star == pytest.approx(100.0)
    w = 2 * 3.141592653589793 * 4.0
    assert case.forcing == pytest.approx(1500 * 0.005 * w * w * 0.01 / 100)
    assert case.omega == pytest.approx(w * 0.01) and drying.strength == pytest.approx(0.3)


def test_a_shaken_paste_is_predicted_to_crack_across_the_shaking_with_its_uncertainty():
    r = predict(FIT, SHAKE, n_samples=4)
    p = r["prediction"]
    assert p["crack_normal"] == "x" and p["residual_tension_Pa"] > 0
    assert r["uncertainty"]["samples"] == 4 and sum(r["uncertainty"]["crack_normal"].values()) == 4
    assert r["uncertainty"]["residual_tension_Pa"]["std"] > 0


def test_the_predict_command_runs_end_to_end_from_a_fit_file(tmp_path, capsys):
    path = tmp_path / "fit.json"
    path.write_text(json.dumps(FIT))
    args = ["predict", str(path), "--history", "slope", "--angle", "30", "--thickness", "0.004",
            "--density", "1500", "--duration", "1", "--dry-rate", "0.1", "--strength", "30",
            "--samples", "2", "--json"]  # fmt: skip
    assert main(args) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["prediction"]["regime"] in ("elastic", "unsteady", "steady-yield", "runaway")
    assert main(["predict", str(tmp_path / "no.json"), "--history", "slope", "--angle", "30",
                 "--thickness", "0.004", "--density", "1500", "--duration", "1"]) == 2  # fmt: skip


def test_bad_experiments_are_refused_by_name():
    with pytest.raises(NatmetricInputError, match="angle"):
        Experiment("slope", thickness=0.01, density=1500, duration=1, angle=95)
    with pytest.raises(NatmetricInputError, match="amplitude"):
        Experiment("shake", thickness=0.01, density=1500, duration=1)
    with pytest.raises(NatmetricInputError, match="together"):
        Experiment("slope", thickness=0.01, density=1500, duration=1, angle=10, dry_rate=1.0)


SLOPE = Experiment("slope", thickness=0.004, density=1500.0, duration=1.0, angle=30.0)
CEILING_FIT = {"parameters": {"S": 40.0, "sigma_Y": 39.96, "eta_p": 2.9},
               "uncertainties": {"S": 0.5, "sigma_Y": None, "eta_p": 0.2},
               "status": {"S": "identified", "sigma_Y": "ceiling", "eta_p": "identified"},
               "bounds": {"S": [1e-3, 1e12], "sigma_Y": [1.0, 1e12], "eta_p": [1e-3, 1e12]},
               "correlation": None}  # fmt: skip


def test_a_fit_with_a_parameter_the_data_do_not_determine_is_refused_by_name():
    with pytest.raises(NatmetricInputError, match="sigma_Y is at the model's ceiling") as e:
        predict(CEILING_FIT, SLOPE, n_samples=2)
    assert "accept_unidentified" in e.value.parameters


def test_accepted_it_is_drawn_over_its_range_and_the_conclusions_that_depend_on_it_named():
    r = predict(CEILING_FIT, SLOPE, n_samples=4, accept_unidentified=True)
    assert r["held"] == {"sigma_Y": {"status": "ceiling", "range": [1.0, pytest.approx(39.96)]}}
    wide, fixed = r["uncertainty_with_held"], r["uncertainty"]
    assert wide["samples"] == fixed["samples"] == 4
    assert "regime" in r["depends_on_held"]  # from elastic to runaway as sigma_Y/S varies
    assert set(fixed["regime"]) == {r["prediction"]["regime"]}


def test_the_fit_a_fit_returns_is_what_predict_takes(hb_fit):
    with pytest.raises(NatmetricInputError, match="ceiling"):
        predict(hb_fit, SLOPE, n_samples=1)


def test_a_missing_angle_is_said_to_be_required_not_zero(capsys):
    with pytest.raises(NatmetricInputError, match="angle is required for the slope history"):
        Experiment("slope", thickness=0.01, density=1500, duration=1)
    with pytest.raises(NatmetricInputError,
                       match="angle applies to the slope or supply-cut history"):
        Experiment("shake", thickness=0.01, density=1500, duration=1, amplitude=0.005,
                   frequency=4, angle=10)  # fmt: skip
    args = ["predict", "no.json", "--history", "slope", "--thickness", "0.01", "--density",
            "1500", "--duration", "1"]  # fmt: skip
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "--angle is required for the slope history (degrees, in (0, 90))" in err
    assert "got 0.0" not in err


def _with(**changes) -> dict:
    out = json.loads(json.dumps(FIT))
    for key, value in changes.items():
        where, name = key.split("__")
        out[where][name] = value
    return out


@pytest.mark.parametrize(
    ("fit", "words"),
    [(_with(uncertainties__S=1e300), "the uncertainty of S is 1e+300"),
     (_with(uncertainties__S=float("nan")), "the uncertainty of S is nan"),
     (_with(uncertainties__S=float("inf")), "the uncertainty of S is inf"),
     (_with(uncertainties__S="2.0"), "is '2.0', not a number"),
     ({**FIT, "correlation": [[1, 0], [0, 1]]}, "not a 3 x 3 matrix"),
     ({**FIT, "correlation": [[1, 2, 0], [2, 1, 0], [0, 0, 1]]}, "not a correlation matrix"),
     ({**FIT, "correlation": [[1, 0.9, -0.9], [0.9, 1, 0.9], [-0.9, 0.9, 1]]},
      "positive semi-definite")],
    ids=["1e300", "nan", "inf", "string", "2x2", "entry 2", "not psd"],
)  # fmt: skip
def test_predict_refuses_an_absurd_uncertainty_or_correlation_by_name(
    fit, words, tmp_path, capsys
):
    """An uncertainty of 1e300 looped forever in the rejection sampler; NaN, Inf, a string
    or a malformed correlation gave a LinAlgError or ValueError."""
    path = tmp_path / "fit.json"
    path.write_text(json.dumps(fit))
    argv = ["predict", str(path), "--history", "shake", "--amplitude", "0.005", "--frequency",
            "4", "--thickness", "0.01", "--density", "1500", "--duration", "1"]  # fmt: skip
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and words in err[0], err


def test_predict_bounds_its_samples_and_its_sampler(capsys):
    for n in (-3, 100_000_000):
        with pytest.raises(NatmetricInputError, match=r"n_samples must be an integer in \[0"):
            predict(FIT, SHAKE, n_samples=n)
    # a fit whose draws (almost) never have sigma_Y < S: refused, not looped on
    from natmetric.scenes.drying.predict import samples

    outside = _with(parameters__sigma_Y=150.0)
    with pytest.raises(NatmetricInputError, match=r"0 of 20 materials .*leave the model"):
        samples(outside, 20)


def test_a_slope_experiment_is_driven_by_the_streamwise_gravity_g_sin_theta():
    """On a slope of angle theta the layer is driven by G_x = g sin(theta), the streamwise
    component (the normal one, g cos(theta), only presses it on the substrate): at 30
    degrees, rho G_x H/S = rho g H/(2 S)."""
    slope = Experiment("slope", thickness=0.01, density=1500.0, duration=1.0, angle=30.0)
    case, _ = case_of(Material(**FIT["parameters"]), slope)
    assert case.forcing == pytest.approx(1500 * 9.80665 * 0.5 * 0.01 / 100, rel=1e-6)


def test_a_fed_paste_is_predicted_from_its_2d_deposit_dried_x_by_x(monkeypatch):
    """The supply cut in SI units: the model's layer h = H/l0 at the forcing rho g sin(theta)
    H/S, fed for the shorter of T* and the time it takes to become steady, its deposit's
    tension in Pa and its cracks (a coarse grid here: the conversion and the plumbing)."""
    import functools
    import math

    from natmetric.scenes.drying import deposit
    from natmetric.scenes.drying import predict as module

    monkeypatch.setattr(module, "FED_CELLS", 4)
    monkeypatch.setattr(deposit, "supply_cut",
                        functools.partial(deposit.supply_cut, kappa=200.0, t_end=2000.0))
    l0 = 1.0 / math.sqrt(1500.0 * 100.0)  # eta_p / sqrt(rho S), m
    theta = math.degrees(math.asin(0.6 * 100.0 / (1500.0 * 9.80665 * 5 * l0)))
    exp = Experiment("supply-cut", thickness=5 * l0, density=1500.0, duration=50.0,
                     angle=theta, dry_rate=1.0, strength=60.0)  # fmt: skip
    p = predict(FIT, exp, n_samples=0)["prediction"]
    assert p["h"] == pytest.approx(5.0) and p["forcing"] == pytest.approx(0.6)
    assert p["t_cut"] == pytest.approx(100.0)  # the steady time, shorter than 50 s = 5000 tau0
    assert p["regime"] == "frozen" and p["far_field_resolved"] is False
    assert 0 < p["residual_tension_mean_Pa"] <= p["residual_tension_Pa"] < 100.0
    assert sum(p["crack_normals"].values()) == pytest.approx(1.0)
    assert p["crack_normal"] in p["crack_normals"]
    with pytest.raises(NatmetricInputError, match="amplitude"):
        Experiment("supply-cut", thickness=0.01, density=1500, duration=1, angle=10,
                   amplitude=0.1)  # fmt: skip
