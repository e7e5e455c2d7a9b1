"""Simple shear (the argument before (*3)): derived from the general law, integrated to steady."""

import json
import math

import pytest
import sympy as sp

from natmetric import NatmetricInputError
from natmetric.cli import main
from natmetric.scenes.shear.flow import bingham_table, run_shear
from natmetric.scenes.shear.model import SHEAR_RATE, derive_system


def test_derived_rates_are_the_slope_ones_with_a_uniform_shear_rate():
    s = derive_system()
    alpha, sigma = s.fields
    nu = sp.Symbol("nu", nonnegative=True)
    assert sp.simplify(s.rates[sigma] - (SHEAR_RATE * sp.exp(-alpha) - nu * sigma)) == 0
    eps = sp.exp(alpha) * sigma**2 + 2 * (sp.cosh(alpha) - 1)
    assert sp.simplify((s.eps - eps).rewrite(sp.exp)) == 0
    assert s.momentum_residual == sp.zeros(2, 1)  # uniform stress: (d1) holds


def test_maxwell_limit_matches_the_exact_steady_state():
    # yield 0: nu = 1, steady e^-alpha Gamma = sigma~ and e^-2alpha = 1 - sigma~^2, so
    # sigma~ = Gamma / sqrt(1 + Gamma^2) (an independent closed form)
    for rate in (0.1, 1.0, 3.0):
        r = run_shear(rate, 0.0)
        assert r.steady
        assert math.isclose(r.sigma, rate / math.sqrt(1 + rate**2), rel_tol=1e-9)


def test_bingham_reading_holds_at_small_stress_and_fails_at_large():
    small = run_shear(0.01, 0.05)
    assert small.steady and abs(small.bingham_deviation) < 0.01
    # S sqrt(Eps) = sigma_Y + eta_p * rate to the same accuracy
    assert math.isclose(math.sqrt(small.eps), 0.05 + 0.01, rel_tol=0.01)
    table = bingham_table(0.05, rates=(0.01, 0.1, 0.3, 1.0))
    devs = [abs(r.bingham_deviation) for r in table]
    assert devs == sorted(devs) and devs[-1] > 0.05  # grows with the stress


def test_shear_cli_and_bad_input(capsys):
    assert main(["shear", "--rate", "0.1", "--yield", "0.1", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["steady"] and data["sigma"] > 0.1
    assert main(["shear", "--rate", "0", "--yield", "0.1"]) == 2
    with pytest.raises(NatmetricInputError, match="yield_"):
        run_shear(0.1, 1.2)


def test_imposed_stress_gives_zero_rate_below_yield():
    from natmetric.scenes.shear.flow import run_stress

    for s in (0.0, 0.1, 0.29):
        r = run_stress(s, 0.3)
        assert r.steady and r.shear_rate == 0.0 and r.alpha == 0.0


def test_imposed_stress_and_imposed_rate_agree_above_yield():
    from natmetric.scenes.shear.flow import run_stress

    by_rate = run_shear(0.2, 0.3)
    by_stress = run_stress(by_rate.sigma, 0.3)
    assert by_stress.steady
    assert math.isclose(by_stress.shear_rate, 0.2, rel_tol=1e-6)
    # Bingham's law in the model's own variables: nu(Eps) sqrt(Eps) = sqrt(Eps) - sigma_Y/S
    assert math.isclose(by_stress.bingham_rate, math.sqrt(by_stress.eps) - 0.3, rel_tol=1e-9)
