"""Data the rheometer tests share: the worked example (made by the model)."""

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def example() -> list[str]:
    """The worked example's flow curve and amplitude sweep (made by the model)."""
    return [str(ROOT / "examples/rheometer/flow.csv"), str(ROOT / "examples/rheometer/sweep.csv")]


@pytest.fixture(scope="session")
def example_fit(example):
    from natmetric.scenes.rheo.fit import fit

    return fit(*example)


def _spring_slider(r: float, n: int = 4000) -> complex:
    phase = np.linspace(0, 4 * np.pi, 2 * n, endpoint=False)
    strain, stress, plastic = r * np.sin(phase), np.zeros(2 * n), 0.0
    for k, g in enumerate(strain):
        plastic = min(max(plastic, g - 1.0), g + 1.0)
        stress[k] = g - plastic
    w = np.exp(-1j * phase[n:])
    return np.sum(stress[n:] * w) / np.sum(strain[n:] * w)


@pytest.fixture(scope="session")
def spring_slider() -> Callable[[float], complex]:
    """G*(r) of a spring (G = 1) in series with a slider yielding at strain 1, driven at
    the strain amplitude r: an independent step-by-step computation of the elastic,
    perfectly plastic element."""
    return _spring_slider
