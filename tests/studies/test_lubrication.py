"""natmetric.studies.lubrication: the shallow-layer theory of the 2-D model's flows, against
the point law's steady shear, the velocity profile it integrates and the arrested shapes
of lubrication theory."""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import root

from natmetric.errors import NatmetricInputError
from natmetric.generated import slump_kernel
from natmetric.scenes.slump.params import PARAMS
from natmetric.studies.lubrication import (
    STRESS_LIMIT,
    ShallowLayer,
    rectangle,
    spread,
)
from natmetric.studies.plane import shear_yield_stress, steady_shear_rate

INCLINE = ShallowLayer(0.30662 * math.sin(0.7854), 0.30662 * math.cos(0.7854), 0.2, 1 / 16)


@pytest.mark.parametrize("rate", [1e-3, 3e-2, 0.3])
def test_the_steady_shear_rate_is_the_generated_point_laws_eq_star3(rate):
    """The steady state of the generated point law (its relaxation (d7) with nu(Eps) of
    (*3)) in simple shear at ``rate`` has the shear stress b_xz whose steady_shear_rate is
    that rate."""
    Y = 0.2
    p = [PARAMS[n].default for n in PARAMS]
    p[list(PARAMS).index("yield")] = Y

    def steady(u):
        bzz, bxz = u
        bxx = (1 + bxz * bxz) / bzz
        r = slump_kernel.rates_numpy(bxx, bzz, bxz, 0, 0, 0, 1.0, 0, rate, 0, 0, *p)
        return np.array(r[1:]) / rate

    s0 = 1.1 * shear_yield_stress(Y)
    bzz, bxz = root(steady, [math.sqrt(1 - s0 * s0), s0], method="hybr", tol=1e-14).x
    assert bzz == pytest.approx(math.sqrt(1 - bxz * bxz), rel=1e-9)
    assert float(steady_shear_rate(bxz, Y)) == pytest.approx(rate, rel=1e-7)
    assert float(steady_shear_rate(0.999 * shear_yield_stress(Y), Y)) == 0.0


@pytest.mark.parametrize("h, drive", [(1.0, 0.25), (0.6, -0.5), (2.0, 0.11)])
def test_the_flux_is_the_integral_of_the_velocity_profile(h, drive):
    """q = int_0^h U dz and U_s = U(h) for U(z) = lambda r(tau_w) + int_0^z r(|G|(h - z'))
    dz', integrated afresh by quadrature (not the flux's table); its sign is G's."""
    lay = INCLINE

    def rate(z):
        return float(steady_shear_rate(abs(drive) * (h - z), lay.yield_))

    def u(z):
        return lay.slip * rate(0.0) + quad(rate, 0.0, z, limit=200)[0]

    q, surface = lay.flux(h, drive)
    assert abs(drive) * h > lay.yield_stress  # each case flows
    assert float(q) == pytest.approx(math.copysign(quad(u, 0.0, h, limit=200)[0], drive),
                                     rel=1e-5)  # fmt: skip
    assert float(surface) == pytest.approx(math.copysign(u(h), drive), rel=1e-5)
    still, _ = lay.flux(0.9 * lay.yield_stress / abs(drive), drive)
    assert float(still) == 0.0  # below yield the layer is at rest


@pytest.mark.parametrize("h", [1.0, 2.5])
def test_the_steady_profile_is_the_flow_curve_integrated_from_the_wall(h):
    """u(z) of ShallowLayer.profile against the same quadrature afresh: its value at each
    height, U_s at the top, the flux its integral, and a plug above the yield height."""
    lay = ShallowLayer(g_x=INCLINE.g_x, g_z=INCLINE.g_z, yield_=INCLINE.yield_, slip=0.05)

    def rate(z):
        return float(steady_shear_rate(lay.g_x * (h - z), lay.yield_))

    zs = np.linspace(0.0, h, 9)
    u = lay.profile(h, zs)
    expected = [lay.slip * rate(0.0) + quad(rate, 0.0, z, limit=200)[0] for z in zs]
    assert u == pytest.approx(expected, rel=1e-5, abs=1e-12)
    q, surface = lay.flux(h, lay.g_x)
    assert u[-1] == pytest.approx(float(surface), rel=1e-9)
    assert quad(lambda z: float(lay.profile(h, np.array([z]))[0]), 0.0, h,
                limit=200)[0] == pytest.approx(float(q), rel=1e-5)  # fmt: skip
    plug = zs > h - lay.yield_stress / lay.g_x
    assert u[plug] == pytest.approx(u[-1], rel=1e-12)
    assert lay.profile(h, np.array([-1.0, 2 * h])) == pytest.approx([u[0], u[-1]])  # clipped


def kinematic_speed(layer: ShallowLayer, h: float, d: float) -> float:
    """dq/dh of a uniform layer on the incline (h_x = 0), forward by ``d``."""
    return float((layer.flux(h + d, layer.g_x)[0] - layer.flux(h, layer.g_x)[0]) / d)


def test_the_kinematic_speed_just_above_H_f_is_the_slips_alone():
    """dq/dh at H_f+ is H_f lambda G_x r'(tau_Y): the sheared layer's own flux is of second
    order in h - H_f."""
    lay = INCLINE
    h_f = lay.yield_stress / lay.g_x
    d = 1e-6
    slope = float(steady_shear_rate(lay.yield_stress + d, lay.yield_)) / d
    expected = h_f * lay.slip * lay.g_x * slope
    assert kinematic_speed(lay, h_f * (1 + 1e-9), 1e-7 * h_f) == pytest.approx(expected, rel=5e-3)
    no_slip = ShallowLayer(lay.g_x, lay.g_z, lay.yield_, 0.0)
    for excess in (1e-4, 1e-2):  # without slip: dq/dh = rho G_x H_f r'(tau_Y) (h - H_f)
        sheared = h_f * excess
        assert kinematic_speed(no_slip, h_f + sheared, 1e-4 * sheared) == pytest.approx(
            lay.g_x * h_f * slope * sheared, rel=2e-2)


def test_a_layer_on_an_incline_drains_to_H_f_keeping_its_area():
    """A 40 l0 layer at 1.10 H_f: its middle third stops at H_f (never below it) and its
    uniform part's surface rides at the uniform layer's speed until the drainage
    reaches it."""
    lay = INCLINE
    h_f = lay.yield_stress / lay.g_x
    x, h0 = rectangle(40.0, 1.0, 0.125, 20.0)
    times = np.array([50.0, 4000.0])
    run = spread(lay, x, h0, times, tracers=(20.0, 40 / 3, 80 / 3))
    assert run.status == "ok" and run.area_drift < 1e-12
    _, speed = lay.flux(1.0, lay.g_x)
    assert run.tracers[0, 0] - 20.0 == pytest.approx(50.0 * float(speed), rel=1e-6)
    middle = run.mean_between(1, *run.tracers[1, 1:])
    assert middle / h_f - 1 == pytest.approx(0.0, abs=1e-3)
    inside = (x > run.tracers[1, 1]) & (x < run.tracers[1, 2])
    assert run.h[1][inside].min() >= h_f * (1 - 1e-9)


def test_a_block_on_a_horizontal_wall_stops_at_the_arrested_profile():
    """With gravity normal to the wall alone the layer stops where rho g h |h_x| = tau_Y:
    h^2 = 2 (tau_Y / rho g)(x_f - |x|) for its area (Matson & Hogg 2007), h_max to 0.3 %
    and x_f to the cell."""
    lay = ShallowLayer(0.0, 0.4, 0.1, 0.0)
    dx = 0.04
    x = np.arange(-4.0, 4.0, dx) + dx / 2
    h0 = 1.2 * np.clip(1 - (x / 2) ** 2, 0.0, None)
    run = spread(lay, x, h0, np.array([1000.0]))
    b = lay.yield_stress / 0.4
    x_f = (h0.sum() * dx / (4 / 3 * math.sqrt(2 * b))) ** (2 / 3)
    h = run.h[-1]
    assert run.status == "ok" and run.area_drift < 1e-12
    assert h.max() == pytest.approx(math.sqrt(2 * b * x_f), rel=3e-3)
    assert x[h > 1e-6].max() == pytest.approx(x_f, abs=2 * dx)
    assert np.allclose(h, h[::-1], atol=1e-12)  # as symmetric as it started


def test_without_normal_gravity_the_flux_is_upwinded_and_stays_positive():
    """With G_z = 0 nothing diffuses: the centred flux alone would oscillate and drive the
    thickness below zero within 50 tau0; the hybrid scheme upwinds it there."""
    lay = ShallowLayer(INCLINE.g_x, 0.0, 0.2, 1 / 16)
    x, h0 = rectangle(40.0, 1.0, 0.125, 20.0)
    run = spread(lay, x, h0, np.array([45.24, 400.0]))
    assert run.status == "ok" and run.h[-1].min() >= 0 and run.area_drift < 1e-12
    assert run.h[-1].max() <= 1.0 + 1e-12  # upwinded: no overshoot


def test_a_flow_the_theory_cannot_hold_is_unresolved_and_bad_input_refused():
    """A wall stress passing STRESS_LIMIT, or paste reaching the end of the grid, stops
    the run as unresolved, saying when, where and why, with no NaN in the samples it
    reached; malformed grids, layers and times are refused."""
    lay = ShallowLayer(1.0, 0.5, 0.1, 0.0)  # rho G_x h = 1 S at h = 1: it runs away
    x, h0 = rectangle(4.0, 1.0, 0.1, 4.0)
    run = spread(lay, x, h0, np.array([1.0]))
    assert run.status == "unresolved" and run.reached == 0 and run.unresolved["time"] == 0
    assert run.max_wall_stress > STRESS_LIMIT and "wall stress" in run.unresolved["why"]
    short = spread(INCLINE, *rectangle(8.0, 1.0, 0.125, 0.75), np.array([10.0, 2000.0]))
    assert short.status == "unresolved" and short.reached == 1
    assert "end of the grid" in short.unresolved["why"] and short.unresolved["x"] > 8
    assert np.all(np.isfinite(short.h[0])) and 0 < short.unresolved["time"] < 2000
    x = np.arange(-3.0, 3.0, 0.02) + 0.01
    with pytest.raises(NatmetricInputError, match="evenly spaced"):
        spread(lay, np.array([0.0, 1.0, 3.0]), np.array([0.0, 1.0, 0.0]), [1.0])
    with pytest.raises(NatmetricInputError, match="h0"):
        spread(lay, x, -np.ones_like(x), [1.0])
    with pytest.raises(NatmetricInputError, match="end cells dry"):
        spread(lay, x, np.ones_like(x), [1.0])
    with pytest.raises(NatmetricInputError, match="times"):
        spread(lay, *rectangle(1.0, 0.1, 0.02, 1.0), [2.0, 1.0])
    with pytest.raises(NatmetricInputError, match="tracers"):
        spread(lay, *rectangle(1.0, 0.1, 0.02, 1.0), [1.0], tracers=(50.0,))
    with pytest.raises(NatmetricInputError, match="yield"):
        ShallowLayer(0.1, 0.1, 0.0)
