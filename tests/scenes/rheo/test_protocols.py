"""natmetric.scenes.rheo.flow: each protocol against a closed form or an independent run."""

import math

import numpy as np
import pytest

from natmetric.errors import NatmetricInputError
from natmetric.scenes.rheo import flow as f
from natmetric.studies.dataset import results_of

Y = 0.3


def test_the_flow_curve_is_the_closed_form_of_star3():
    ds = f.flow_curve([0.003, 0.03, 0.3, 3.0], Y)
    assert ds["steady"].values.all()
    assert np.abs(ds["sigma"].values / ds["sigma_closed_form"].values - 1).max() < 1e-9
    # the closed form is (*3) in steady 3-D shear: K^3 + K s^2 = 1, rate = nu(Eps) s / K
    s = ds["sigma_closed_form"].values[2]
    rate, _, K = f.steady_state(s, Y)
    assert K**3 + K * s * s == pytest.approx(1.0) and rate == pytest.approx(0.3)
    eps = 3 * K + 2 * s * s / K - 3
    assert rate == pytest.approx((1 - Y / math.sqrt(eps)) * s / K)


def test_the_yield_stress_is_where_eps_reaches_sigma_y_squared():
    sy = f.shear_yield_stress(Y)
    K = f.steady_state(sy, 0.0)[2]
    assert 3 * K + 2 * sy * sy / K - 3 == pytest.approx(Y**2, rel=1e-12)
    assert f.steady_state(0.99 * sy, Y)[0] == 0.0 < f.steady_state(1.01 * sy, Y)[0]


def test_startup_overshoots_and_tends_to_the_flow_curve():
    ds = f.startup(0.1, Y)
    a = results_of(ds)
    assert a["overshoot_stress"] > a["steady_stress"] > f.shear_yield_stress(Y)
    assert a["steady_stress"] == pytest.approx(a["closed_form_stress"], rel=1e-10)
    assert 0 < a["overshoot_strain"] < 1
    fast = results_of(f.startup(1.0, Y))
    assert fast["overshoot_stress"] > a["overshoot_stress"]  # higher at a higher rate


def test_creep_below_yield_is_a_solid_and_above_flows_at_the_flow_curves_rate():
    below = f.creep(0.25, Y)
    assert np.array_equal(below["strain"].values, np.full(below.sizes["time"], 0.25))
    assert (below["rate"].values == 0).all()
    above = f.creep(0.4, Y)
    r = results_of(above)
    assert r["final_rate"] == pytest.approx(r["closed_form_rate"], rel=1e-9)
    assert above["strain"].values[-1] > 10


def test_a_strain_step_below_yield_does_not_relax_at_all():
    ds = f.step_strain(0.2, Y)
    assert (ds["sigma"].values == 0.2).all()  # a solid: not a digit moves
    big = f.step_strain(0.6, Y)
    assert results_of(big)["final_stress"] == pytest.approx(results_of(big)["closed_form_residual"],
                                                      rel=1e-8)  # fmt: skip


def test_after_steady_flow_the_stress_relaxes_to_the_closed_form_residual():
    """The memory: at Eps = (sigma_Y/S)^2 the relaxation stops with a residual stress."""
    ds = f.relaxation(0.1, Y)
    a = results_of(ds)
    assert a["residual_stress"] == pytest.approx(a["closed_form_residual"], rel=1e-8)
    assert 0 < a["residual_stress"] < a["stress_at_cessation"] and a["residual_n1"] > 0


def test_below_yield_the_response_is_purely_elastic():
    """G' = S and G'' = 0 to round-off at any frequency (the model has no viscosity
    below yield)."""
    ds = f.saos([0.01, 0.1, 1.0, 10.0], Y)
    assert np.abs(ds["G_storage"].values - 1).max() < 1e-12
    assert np.abs(ds["G_loss"].values).max() < 1e-12


def test_laos_departs_from_linear_exactly_at_the_yield_amplitude_and_crosses_over_later():
    ya = f.shear_yield_stress(Y)
    below, _ = f.oscillation(0.95 * ya, 0.1, Y)
    above, _ = f.oscillation(1.05 * ya, 0.1, Y)
    assert abs(below["G_loss"]) < 1e-12 and above["G_loss"] > 1e-3
    assert below["I3_I1"] < 1e-12 < above["I3_I1"]
    ds = f.laos(np.logspace(-1, 1, 21), 0.1, Y)
    cross = results_of(ds)["crossover_amplitude"]
    assert 2.5 * ya < cross < 3.5 * ya  # measured: 2.93 times the yield amplitude


def test_bad_protocol_input_names_the_parameter():
    for call, name in ((lambda: f.startup(-1, Y), "rate"), (lambda: f.creep(1.5, Y), "stress"),
                       (lambda: f.laos([0.1], -1.0, Y), "omega"),
                       (lambda: f.flow_curve([0.1], 1.2), "yield_"),
                       (lambda: f.Material(S=1, sigma_Y=2, eta_p=1), "sigma_Y")):  # fmt: skip
        with pytest.raises(NatmetricInputError, match=name):
            call()


def test_the_si_variables_follow_the_material():
    m = f.Material(S=1000.0, sigma_Y=300.0, eta_p=10.0)
    ds = f.flow_curve([0.1], m.yield_, m)
    assert ds["sigma_Pa"].values[0] == pytest.approx(1000 * ds["sigma"].values[0])
    assert ds["shear_rate_per_s"].values[0] == pytest.approx(0.1 / m.tau0)
    assert ds["sigma_Pa"].attrs["units"] == "Pa"


def test_slow_laos_crosses_over_where_an_elastic_perfectly_plastic_solid_does(spring_slider):
    """At omega tau0 = 0.01 the model is quasi-static: its crossover, in units of the
    yield amplitude, is the elastic-perfectly-plastic one (3.11) within 5 %."""
    from scipy.optimize import brentq

    # G' = G'' of the element driven quasi-statically
    epp = brentq(lambda r: spring_slider(r).real - spring_slider(r).imag, 1.5, 6.0)
    assert epp == pytest.approx(3.11, abs=0.01)
    ya = f.shear_yield_stress(Y)
    ds = f.laos(np.linspace(2.9, 3.4, 6) * ya, 0.01, Y)
    assert results_of(ds)["crossover_amplitude"] / ya == pytest.approx(epp, rel=0.05)
    # the flow point: at the crossover the stress amplitude is the yield stress, as a
    # rheologist reads it (0.04 % measured; 23 % above at omega tau0 = 0.1, the viscous part)
    assert results_of(ds)["crossover_stress"] == pytest.approx(Y, rel=0.005)


def test_a_fast_startup_is_integrated_and_an_impossible_one_refused(capsys):
    """rheo startup --rate 1e300 gave a ZeroDivisionError, and a run that blew up reported
    0.0 for its stresses.  The step now follows the rate (rate dt <= 0.05): at 1000/tau0
    the steady stress is the closed form; 1e300 is refused by name."""
    from natmetric.cli import main

    ds = f.startup(1000.0, Y)
    assert ds.attrs["status"] == "ok"
    assert results_of(ds)["steady_stress"] == pytest.approx(f.steady_stress(1000.0, Y),
                                                            rel=1e-9)  # fmt: skip
    assert main(["rheo", "startup", "--rate", "1e300"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--rate = 1e+300" in err[0]


def test_a_rheo_run_that_blows_up_reports_null_not_zero(capsys, monkeypatch):
    import json

    from natmetric.cli import main

    monkeypatch.setattr(f, "MAX_STRAIN_STEP", 100.0)  # a step too long for the rate
    assert main(["rheo", "startup", "--rate", "1000", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "non-finite"
    assert out["overshoot_stress"] is None and out["steady_stress"] is None
    assert "none" not in out.values()


def test_i3_over_i1_is_the_third_harmonic_of_the_stress_by_fft():
    """Above yield the stress is odd in the strain: the third harmonic is the first
    nonlinear one.  Its ratio to the first, from numpy's FFT of the last cycle the
    oscillation returns, is the I3/I1 it reports (the second harmonic is ~0)."""
    numbers, ds = f.oscillation(2.0, 0.5, Y)
    sigma = ds["sigma"].values[:-1]  # one whole period, the endpoint dropped
    spectrum = np.abs(np.fft.rfft(sigma))
    assert spectrum[2] < 1e-6 * spectrum[1]
    assert numbers["I3_I1"] > 0.05
    assert numbers["I3_I1"] == pytest.approx(spectrum[3] / spectrum[1], rel=1e-3)


def test_the_steady_n1_closed_form_is_the_integrated_flow_curves():
    """N1 = 2 s^2/K of steady 3-D shear (b_xx = K + 2 s^2/K, b_zz = K), against the N1 the
    integrated startup reaches at the same rate."""
    ds = f.flow_curve([0.03, 0.3, 3.0], Y)
    for s, n1 in zip(ds["sigma"].values, ds["n1"].values, strict=True):
        assert f.steady_state(float(s), Y)[1] == pytest.approx(float(n1), rel=1e-6)
