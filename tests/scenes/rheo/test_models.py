"""natmetric.scenes.rheo.models: the standard models, each recovering its own parameters."""

import numpy as np
import pytest

from natmetric.scenes.rheo.data import Data
from natmetric.scenes.rheo.models import FLOW_MODELS, OSCILLATION_MODELS, epp_moduli, fit_standard

RATES = np.logspace(-2, 2, 20)
TRUE = {"Bingham": (12.0, 0.8), "Herschel-Bulkley": (30.0, 5.0, 0.5), "Casson": (8.0, 0.3)}


def test_the_elastic_perfectly_plastic_moduli_are_those_of_a_spring_and_a_slider(spring_slider):
    for r in (0.5, 1.0, 1.5, 3.11, 8.0):
        g1, g2 = epp_moduli(1.0, 1.0, np.array([r]))
        ref = spring_slider(r)
        assert g1[0] == pytest.approx(ref.real, abs=2e-4) and g2[0] == pytest.approx(
            ref.imag, abs=2e-4
        )


@pytest.mark.parametrize("model", FLOW_MODELS, ids=lambda m: m.name)
def test_each_flow_model_recovers_its_own_parameters(model):
    d = Data("flow-curve", model.name, {"shear_rate": RATES})
    true = np.array(TRUE[model.name])
    d.columns["stress"] = model.curve(true, d)["stress"] * (1 + 0.001 * np.sin(7 * RATES))
    got = fit_standard(model, [d])
    for name, value in zip(model.parameters, true, strict=True):
        assert got.parameters[name] == pytest.approx(value, rel=0.02), name
        assert got.uncertainties[name] is not None


def test_the_elastic_perfectly_plastic_element_recovers_its_parameters():
    model = OSCILLATION_MODELS[0]
    amp = np.logspace(-2, 1, 16)
    d = Data("oscillation", "as", {"strain_amplitude": amp, "angular_frequency": np.ones(16)})
    g1, g2 = epp_moduli(250.0, 0.05, amp)
    d.columns["G'"], d.columns["G''"] = g1, g2
    got = fit_standard(model, [d])
    assert got.parameters["G"] == pytest.approx(250.0, rel=1e-6)
    assert got.parameters["gamma_y"] == pytest.approx(0.05, rel=1e-6)
