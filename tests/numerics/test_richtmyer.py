"""natmetric.numerics.richtmyer (as copied into the slope kernel): the runtime Courant check
and the forcing schedules."""

import math

import numpy as np
import pytest

from natmetric.generated import slope_kernel as k
from natmetric.numerics.problem import CFL_EXCEEDED, OK, STATUS, ColumnProblem, ColumnRecord


def _run(alpha: float, cfl: float = 0.95, cells: int = 40, steps: int = 64):
    """A column at rest with a uniform alpha: wave speed e^(-alpha/2) (the kernel's)."""
    dz = 1.0 / cells
    q = np.zeros((3, cells + 1))
    q[0] = alpha
    p = np.array([0.0, 0.3])
    problem = ColumnProblem(dz, cfl * dz, p, p, 0, np.array([math.inf, 0.0]), 1e6)
    none = np.zeros(0, dtype=np.int64)
    rec = ColumnRecord(1, 0, np.zeros((2, steps + 1)), none, np.zeros((0, 3, cells + 1)), none,
                       np.zeros(0))  # fmt: skip
    return k.integrate_column(q, problem, 0, steps, rec), q


def test_a_state_whose_waves_outrun_the_grid_stops_with_cfl_exceeded():
    """alpha = -0.5: the wave speed is e^0.25 = 1.28, so the Courant number is 1.22 at
    CFL 0.95; the run stops before its first step, every value finite."""
    assert k.wave_speed(np.array([-0.5, 0.0, 0.0]), np.zeros(2)) == pytest.approx(math.exp(0.25))
    (status, done), q = _run(-0.5)
    assert STATUS[status] == "cfl-exceeded" and status == CFL_EXCEEDED and done == 0
    assert np.isfinite(q).all()


def test_a_state_just_inside_the_limit_runs():
    """alpha = 2 log(0.96): wave speed 1/0.96, Courant number 0.95/0.96 < 1."""
    (status, done), _ = _run(2 * math.log(0.96))
    assert status == OK and done == 64


def test_the_schedules_switch_at_their_time():
    s = np.array([2.0, 3.0])
    assert [k.schedule(0, t, s) for t in (0.0, 1.999, 2.0)] == [1.0, 1.0, 0.0]
    assert k.schedule(1, 0.5, s) == math.sin(1.5) and k.schedule(1, 2.5, s) == 0.0
    assert math.isnan(k.schedule(7, 0.5, s))
