"""natmetric.scenes.rheo.fit: data with units, and a fit that recovers known parameters."""

import json
from pathlib import Path

import numpy as np
import pytest

from natmetric.cli import main
from natmetric.errors import NatmetricInputError
from natmetric.scenes.rheo.fit import Data, fit, predict_data, read_data, write_data
from natmetric.scenes.rheo.flow import shear_yield_stress
from natmetric.studies.units import Material

TRUE = Material(S=1000.0, sigma_Y=300.0, eta_p=10.0)


def _synthetic(tmp_path, noise=0.01, seed=1):
    rng = np.random.default_rng(seed)
    fc = Data("flow-curve", "fc", {"shear_rate": np.logspace(-1, 3, 12)})
    fc.columns["stress"] = predict_data(TRUE, fc)["stress"] * (1 + noise * rng.standard_normal(12))
    amps = np.logspace(-1.5, 0.7, 12)
    osc = Data("oscillation", "as", {"strain_amplitude": amps,
                                     "angular_frequency": np.full(12, 10.0)})  # fmt: skip
    model = predict_data(TRUE, osc)
    osc.columns["G'"] = model["G'"] * (1 + noise * rng.standard_normal(12))
    osc.columns["G''"] = model["G''"] * (1 + noise * rng.standard_normal(12))
    write_data(tmp_path / "flow.csv", fc.columns)
    write_data(tmp_path / "sweep.csv", osc.columns)
    return tmp_path / "flow.csv", tmp_path / "sweep.csv"


def test_a_joint_fit_recovers_the_parameters_within_3_percent(tmp_path):
    flow, sweep = _synthetic(tmp_path)
    r = fit([read_data(flow), read_data(sweep)])
    for name in ("S", "sigma_Y", "eta_p"):
        assert r.parameters[name] == pytest.approx(getattr(TRUE, name), rel=0.03), name
        assert r.identified[name] and 0 < r.relative_uncertainties[name] < 0.05
    assert all(rms < 0.02 for rms in r.residuals.values())  # the 1 % noise
    assert r.correlation[0][0] == pytest.approx(1.0)


def test_a_flow_curve_that_never_leaves_the_yield_region_cannot_give_s_or_eta_p():
    """It gives the stress at which steady flow starts, S shear_yield_stress(sigma_Y/S); sigma_Y
    itself only with S held (from 300 to 364 Pa over the S the model allows)."""
    rng = np.random.default_rng(3)
    low = Data("flow-curve", "low", {"shear_rate": np.logspace(-3, -1.5, 8)})
    low.columns["stress"] = predict_data(TRUE, low)["stress"] * (1 + 0.01 * rng.standard_normal(8))
    r = fit([low])
    assert r.identified == {"S": False, "sigma_Y": True, "eta_p": False}
    assert r.status == {"S": "unidentified", "sigma_Y": "identified", "eta_p": "unidentified"}
    assert r.uncertainties["S"] is None and 300 * 0.97 < r.parameters["sigma_Y"] < 364
    steady = r.summary()["derived"]["steady_yield_stress_Pa"]
    assert steady == pytest.approx(1000 * shear_yield_stress(0.3), rel=0.01)
    assert r.summary()["uncertainties_hold"] == ["S", "eta_p"] and r.diagnostics.good


@pytest.mark.parametrize(
    ("header", "match"),
    [
        ("shear_rate,stress [Pa]", "'shear_rate' has no unit"),
        ("shear_rate [1/min],stress [Pa]", "unknown unit '1/min'"),
        ("shear_rate [1/s],torque [N m]", "unknown column 'torque'"),
        ("shear_rate [1/s],G' [Pa]", "give shear_rate and stress"),
    ],
)
def test_data_files_name_their_units_or_are_refused(tmp_path, header, match):
    path = tmp_path / "d.csv"
    path.write_text(f"{header}\n1,2\n")
    with pytest.raises(NatmetricInputError, match=match):
        read_data(path)


def test_units_are_converted(tmp_path):
    path = tmp_path / "d.csv"
    path.write_text("strain_amplitude [%],G' [kPa],G'' [kPa],frequency [Hz]\n10,1,0.5,1\n")
    d = read_data(path)
    assert d.columns["strain_amplitude"][0] == pytest.approx(0.1)
    assert d.columns["G'"][0] == 1000.0
    assert d.columns["angular_frequency"][0] == pytest.approx(2 * np.pi)


def test_the_fit_command_writes_the_fit_file_predict_reads(tmp_path, capsys):
    flow, sweep = _synthetic(tmp_path)
    assert main(["fit", str(flow), str(sweep), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["units"] == {"S": "Pa", "sigma_Y": "Pa", "eta_p": "Pa s"}
    assert out["parameters"]["S"] == pytest.approx(1000, rel=0.03)
    assert main(["fit", str(tmp_path / "missing.csv")]) == 2


# --- data the model did not make: a Herschel-Bulkley flow curve ---------------------


def test_herschel_bulkley_data_are_a_misfit_with_systematic_residuals(hb_fit):
    d = hb_fit.diagnostics
    c = next(iter(d.sets.values()))
    assert c.systematic and c.structure["stress"]["runs_p"] < 1e-3 and c.excess
    assert d.misfit and not d.good and not hb_fit.success
    assert d.verdict.startswith("the model does not describe these data (systematic residuals")


def test_sigma_y_at_the_models_ceiling_is_said_so_and_not_unidentified(hb_fit):
    assert hb_fit.status == {"S": "identified", "sigma_Y": "ceiling", "eta_p": "identified"}
    assert hb_fit.parameters["sigma_Y"] == pytest.approx(0.999 * hb_fit.parameters["S"])
    assert any("ceiling" in f for f in hb_fit.diagnostics.flags)
    assert not any("unidentified" in f for f in hb_fit.diagnostics.flags)
    # the stress at which steady flow starts is what a flow curve shows (32 Pa)
    assert hb_fit.summary()["derived"]["steady_yield_stress_Pa"] == pytest.approx(32.0, abs=0.5)


def test_herschel_bulkley_ranks_first_by_aic_with_its_parameters_within_5_percent(hb_fit):
    table = hb_fit.compare()
    assert table["model"].iloc[0] == "Herschel-Bulkley" and table["rank"].iloc[0] == 1
    assert list(table["aic"]) == sorted(table["aic"])
    p = table["parameters"].iloc[0]
    assert p["sigma_y"] == pytest.approx(30, rel=0.05) and p["K"] == pytest.approx(5, rel=0.05)
    assert p["n"] == pytest.approx(0.5, rel=0.05)
    ours = table[table["model"].str.startswith("natmetric")].iloc[0]
    assert ours["delta_aic"] > 10 and "call for Herschel-Bulkley" in hb_fit.summary()["ranking"]


def test_the_fit_command_flags_the_misfit_in_text_json_and_exit_status(hb_csv, capsys):
    assert main(["fit", str(hb_csv), "-q"]) == 3
    out = capsys.readouterr().out
    assert "verdict: the model does not describe these data (systematic residuals" in out
    assert "sigma_Y = 39.9 Pa at the model's ceiling" in out.replace("39.905", "39.9")
    assert "unidentified" not in out
    assert main(["fit", str(hb_csv), "--json", "-q"]) == 3
    obj = json.loads(capsys.readouterr().out)
    assert obj["success"] is False and obj["converged"] is True
    assert obj["diagnostics"]["misfit"] and obj["status"]["sigma_Y"] == "ceiling"


def test_a_fit_held_on_a_bound_says_so_by_name(hb_csv, capsys):
    assert main(["fit", str(hb_csv), "--bound", "sigma_Y=20:35", "-q"]) == 3
    out = capsys.readouterr().out
    assert "sigma_Y = 35 Pa held at its upper bound" in out
    assert "flagged: sigma_Y = 35 Pa is held at its upper bound" in out
    r = fit(str(hb_csv), bounds={"sigma_Y": (20.0, 35.0)})
    assert r.status["sigma_Y"] == "upper-bound" and r.uncertainties["sigma_Y"] is None


def test_bounds_and_noise_out_of_range_are_refused_by_name(hb_csv, capsys):
    with pytest.raises(NatmetricInputError, match="bounds"):
        fit(str(hb_csv), bounds={"sigma_Y": (35.0, 20.0)})
    with pytest.raises(NatmetricInputError, match="noise"):
        fit(str(hb_csv), noise=2.0)
    assert main(["fit", str(hb_csv), "--noise", "200%"]) == 2
    assert "--noise must be a relative level in (0, 1)" in capsys.readouterr().err


def test_a_stated_noise_level_is_the_one_the_residuals_are_measured_against(hb_csv):
    r = fit(str(hb_csv), noise=0.02)
    c = next(iter(r.diagnostics.sets.values()))
    assert c.noise.source == "given" and c.noise.level == 0.02 and c.excess
    # the same misfit at a stated 10 % noise is within the noise, but still systematic
    loose = next(iter(fit(str(hb_csv), noise=0.10).diagnostics.sets.values()))
    assert not loose.excess and loose.systematic


# --- data the model made: the worked example -----------------------------------------


def test_the_worked_example_is_not_flagged_ranks_the_model_first_and_keeps_its_parameters(
    example_fit,
):
    r = example_fit
    assert r.diagnostics.good and not r.diagnostics.flags and r.success
    assert r.status == dict.fromkeys(("S", "sigma_Y", "eta_p"), "identified")
    for name, value, unc in (("S", 99.36, 0.22), ("sigma_Y", 29.79, 0.07), ("eta_p", 1.004,
                                                                          0.007)):  # fmt: skip
        assert f"{r.parameters[name]:.4g}" == f"{value:.4g}", name
        assert f"{r.uncertainties[name]:.1g}" == f"{unc:.1g}", name
    table = r.compare()
    assert table["model"].iloc[0].startswith("natmetric")
    assert table["delta_aic"].iloc[1] > 2


def test_the_worked_examples_fit_starts_from_the_closed_forms_and_integrates_little(
    example, monkeypatch
):
    """The flow curve integrates nothing (closed form), the sweep below yield nothing
    (G' = S, G'' = 0), and repeated points are not integrated twice."""
    from natmetric.scenes.rheo import fit as fit_module

    calls = []
    real = fit_module.harmonics
    monkeypatch.setattr(fit_module, "harmonics", lambda *a, **k: calls.append(a) or real(*a, **k))
    fit_module.moduli.cache_clear()
    r = fit(*example)
    assert f"{r.parameters['S']:.4g}" == "99.36"
    assert 0 < len(calls) <= 120  # 40 evaluations of 12 integrations each before
    assert all(a[0] > a[2] for a in calls)  # every amplitude integrated is above yield


def test_a_flow_curve_alone_integrates_nothing(hb_csv, monkeypatch):
    from natmetric.scenes.rheo import flow

    def refuse(*args, **kwargs):
        raise AssertionError("integrated")

    monkeypatch.setattr(flow, "_run", refuse)
    assert fit(str(hb_csv)).status["sigma_Y"] == "ceiling"


def test_the_fit_says_how_it_progresses(example, caplog):
    import logging

    with caplog.at_level(logging.INFO, logger="natmetric"):
        fit(*example)
    said = [rec.getMessage() for rec in caplog.records]
    assert any(s.startswith("fit: starting from the closed forms") for s in said)
    assert any(s.startswith("fit: done after") for s in said)


def test_below_yield_the_closed_form_moduli_are_the_integrated_ones():
    from natmetric.scenes.rheo.fit import _elastic, moduli
    from natmetric.scenes.rheo.flow import harmonics

    y, w = 0.3, 0.1
    for a in (0.05, 0.2999):
        assert _elastic(a, w, y)
        n = harmonics(a, w, y, cycles=8)
        assert moduli(a, w, y) == (1.0, 0.0)
        assert abs(n["G_storage"] - 1) < 1e-12 and abs(n["G_loss"]) < 1e-12
    assert not _elastic(0.3001, w, y) and harmonics(0.3001, w, y, cycles=8)["G_loss"] > 1e-6


def test_the_fit_file_has_no_nan_or_infinity_and_reads_back_as_the_same_result(hb_fit, tmp_path):
    from natmetric.scenes.rheo.fit import FitResult, read_fit

    text = hb_fit.to_json()

    def refuse(name):
        raise ValueError(name)

    obj = json.loads(text, parse_constant=refuse)
    path = tmp_path / "fit.json"
    path.write_text(text)
    back = read_fit(path)
    assert isinstance(back, FitResult) and back.parameters == obj["parameters"]
    assert back.status == hb_fit.status and back.bounds == hb_fit.bounds
    assert back.compare()["model"].tolist() == hb_fit.compare()["model"].tolist()
    assert back.success is False


def test_a_few_points_without_a_noise_level_are_said_to_be_untestable():
    few = Data("flow-curve", "few", {"shear_rate": np.array([0.1, 1.0, 10.0, 100.0]),
                                     "stress": np.array([30.0, 45.0, 40.0, 60.0])})  # fmt: skip
    r = fit(few)
    assert r.diagnostics.verdict.startswith("too few points to tell whether the model describes")
    assert any("give the noise level" in f for f in r.diagnostics.flags)
    assert fit(few, noise=0.01).diagnostics.misfit
    three = Data("flow-curve", "three", {k: v[:3] for k, v in few.columns.items()})
    assert fit(three, noise=0.01).diagnostics.misfit  # the noise level makes three testable


def test_as_many_points_as_parameters_without_a_noise_level_are_refused():
    """Three points for three parameters fit exactly: the uncertainties came out as 0.0
    and the fit as identified, exit 0.  Now refused by name, unless the noise is given."""
    exact = Data("flow-curve", "exact", {"shear_rate": np.array([0.1, 1.0, 10.0]),
                                         "stress": np.array([30.5, 31.2, 38.0])})  # fmt: skip
    words = r"3 point\(s\) for 3 parameters.*give at least 4, or 3 with the noise level"
    with pytest.raises(NatmetricInputError, match=words):
        fit(exact)


FLOW = Path(__file__).resolve().parents[3] / "examples" / "rheometer" / "flow.csv"


def test_fit_refuses_a_column_header_given_twice(tmp_path, capsys):
    """A repeated header took the last column silently and fitted S = 203 Pa instead of
    101.6 Pa; now it is refused in one line, exit 2."""
    lines = FLOW.read_text().splitlines()
    rows = [f"{ln},{float(ln.split(',')[1]) * 2}" for ln in lines[1:]]
    twice = tmp_path / "twice.csv"
    twice.write_text("\n".join([lines[0] + ",stress [Pa]", *rows]) + "\n")
    assert main(["fit", str(twice), "--json"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "the column stress is given twice" in err[0]


@pytest.mark.parametrize(
    ("rows", "words"),
    [(["1.0,30.0"], "1 point(s) for 3 parameters"),
     (["1.0,30.0", "-2.0,31.0", "3.0,33.0", "4.0,35.0"], "shear_rate must be > 0, got -2"),
     (["1.0,30.0", "2.0,-31.0", "3.0,33.0", "4.0,35.0"], "stress must be > 0, got -31"),
     (["1.0,30.0", "2.0,30.0", "3.0,30.0", "4.0,30.0"], "constant data determine nothing")],
    ids=["one row", "negative rate", "negative stress", "constant"],
)  # fmt: skip
def test_fit_refuses_data_that_determine_nothing_in_one_line(tmp_path, capsys, rows, words):
    path = tmp_path / "d.csv"
    path.write_text("\n".join(["shear_rate [1/s],stress [Pa]", *rows]) + "\n")
    assert main(["fit", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and words in err[0] and "Traceback" not in err[0], err


def test_fit_refuses_a_file_beyond_its_row_bound_at_once(tmp_path, capsys):
    from natmetric.scenes.rheo.data import MAX_ROWS

    path = tmp_path / "big.csv"
    row = "1.0,30.0\n"
    path.write_text("shear_rate [1/s],stress [Pa]\n" + row * (MAX_ROWS + 1))
    assert main(["fit", str(path)]) == 2
    assert f"more than {MAX_ROWS} rows" in capsys.readouterr().err


@pytest.fixture(scope="module")
def noise_pair(tmp_path_factory):
    """Fits of the same synthetic data at 1 % and 2 % noise (the same draws, doubled), and
    of the 1 % data with every stress and modulus ten times larger."""
    out = {}
    for name, noise in (("1%", 0.01), ("2%", 0.02)):
        out[name] = fit(*_synthetic(tmp_path_factory.mktemp(name), noise=noise))
    flow, sweep = _synthetic(tmp_path_factory.mktemp("x10"), noise=0.01)
    scaled = []
    for path in (flow, sweep):
        d = read_data(path)
        cols = {k: (v * 10 if k in ("stress", "G'", "G''") else v) for k, v in d.columns.items()}
        write_data(path, cols)
        scaled.append(path)
    out["x10"] = fit(*scaled)
    return out


def test_the_fit_uncertainties_scale_with_the_noise(noise_pair):
    """cov = s^2 (J^T J)^-1 with s^2 the residuals' variance: doubling the noise doubles the
    standard uncertainties (their variance quadruples)."""
    for p in ("S", "sigma_Y", "eta_p"):
        ratio = noise_pair["2%"].uncertainties[p] / noise_pair["1%"].uncertainties[p]
        assert 1.8 < ratio < 2.2, (p, ratio)


def test_the_fit_uncertainties_are_in_the_parameters_units(noise_pair):
    """Stresses ten times larger: S and sigma_Y and their uncertainties in Pa ten times
    larger, their relative uncertainties unchanged (what is labelled Pa is in Pa)."""
    one, ten = noise_pair["1%"], noise_pair["x10"]
    for p in ("S", "sigma_Y"):
        assert ten.parameters[p] == pytest.approx(10 * one.parameters[p], rel=1e-3)
        assert ten.uncertainties[p] == pytest.approx(10 * one.uncertainties[p], rel=0.02)
        assert ten.uncertainties[p] == pytest.approx(
            ten.parameters[p] * ten.relative_uncertainties[p], rel=1e-12)  # fmt: skip


def _model_flow_curve(noise: float, seed: int = 3) -> Data:
    """A flow curve the model made (S = 100 Pa, sigma_Y = 30 Pa, eta_p = 1 Pa s), with
    relative Gaussian noise."""
    from natmetric.scenes.rheo.flow import steady_stresses

    m = Material(S=100.0, sigma_Y=30.0, eta_p=1.0)
    rates = np.logspace(0, 4, 20)
    s = steady_stresses(rates * m.tau0, m.sigma_Y / m.S) * m.S
    s *= 1 + noise * np.random.default_rng(seed).standard_normal(rates.size)
    return Data("flow-curve", "made", {"shear_rate": rates, "stress": s})


def test_an_outlier_in_data_the_model_made_is_found_by_its_row():
    """One point 15 % off in 1 % data inflated the noise estimate and passed as "residuals
    at the noise level"; now its row is named and the verdict is a misfit."""
    clean = _model_flow_curve(0.01)
    assert not fit(clean).diagnostics.misfit
    rogue = Data("flow-curve", "rogue", {k: v.copy() for k, v in clean.columns.items()})
    rogue.columns["stress"][11] *= 1.15
    d = fit(rogue).diagnostics
    assert d.misfit and "outliers" in d.verdict
    assert d.sets["rogue"].outliers == (("stress", 12),)
    assert any("stress row 12" in f for f in d.flags)


def test_values_no_rheometer_gives_are_refused_before_the_fit():
    """Rates near 1e300 or stresses near 1e-298 made the fit raise from its linear
    algebra; now they are refused by name with the row."""
    made = _model_flow_curve(0.01)
    for column, value in (("shear_rate", 1e298), ("stress", 3e-299), ("stress", 1e300)):
        bad = Data("flow-curve", "bad", {k: v.copy() for k, v in made.columns.items()})
        bad.columns[column][0] = value
        with pytest.raises(NatmetricInputError, match=rf"{column} = .* in data row 1 is outside"):
            fit(bad)


def test_a_utf16_export_is_read_and_one_without_its_mark_refused(tmp_path):
    text = FLOW.read_text()
    marked = tmp_path / "utf16.csv"
    marked.write_text(text, encoding="utf-16")
    assert read_data(marked).columns["stress"].tolist() == read_data(FLOW).columns[
        "stress"].tolist()  # fmt: skip
    bare = tmp_path / "bare.csv"
    bare.write_bytes(text.encode("utf-16-le"))
    with pytest.raises(NatmetricInputError, match=r"NUL bytes.*save it as UTF-8"):
        read_data(bare)


def test_the_steady_stress_of_a_rate_within_rounding_of_yield_is_the_yield_stress():
    """At sigma_Y/S = 4e-8 the rate at the yield stress is 1.9e-9 (rounding), not 0: a
    smaller rate gave brentq a bracket without a sign change (ValueError)."""
    from natmetric.scenes.rheo.flow import steady_stress

    y = 4e-8
    assert steady_stress(1e-12, y) == shear_yield_stress(y)
    assert steady_stress(1e-3, y) > shear_yield_stress(y)


def test_a_fit_past_its_time_budget_stops_unconverged_and_says_so():
    """An amplitude sweep the model is slow on ran for more than 15 minutes; a fit now
    stops at its budget at the best point so far, not converged, and says so."""
    r = fit(FLOW, max_seconds=1e-9)
    assert not r.converged and "time budget" in r.message and "not a fit" in r.message
    assert all(np.isfinite(v) for v in r.parameters.values())
    with pytest.raises(NatmetricInputError, match="max_seconds"):
        fit(FLOW, max_seconds=0)
