"""Generated kernel for the brick_unified scene -- do not edit by hand.

Regenerate with `natmetric codegen`; `natmetric codegen --check` fails when this
file is stale.  Source: natmetric.scenes.brick.unified_spec.
Symbolic input sha256: 6c92aa196f40150b40f3df4023d1577cbe4885613d1fb225be77ac37eea797d3
Generator version: 2

Duran's brick by the unified equation (h4): fields x, v, theta; m = G = k = 1;
nu = c (s0 + (1 - s0) min(1, |v|/v_eps)), s0 = max(0, 1 - mu_s N/|F|).
"""

import math

import numpy

from natmetric.jit import njit

NAME = 'brick_unified'
FIELDS = ('x', 'v', 'theta')
PARAMS = ('tilt_rate', 'c', 'mu_s', 'v_eps')
INITIAL = (0.0, 0.0, 0.0)
SOURCE_SHA256 = '6c92aa196f40150b40f3df4023d1577cbe4885613d1fb225be77ac37eea797d3'


@njit
def rates(x, v, theta, d_x, d_v, d_theta, tilt_rate, c, mu_s, v_eps):
    """Time derivatives of the fields at one point (compiled)."""
    F = -x + math.sin(theta)
    N = math.cos(theta)
    nu = c*((1 - ((0) if (abs(F) <= N*mu_s) else (-N*mu_s/abs(F) + 1)))*((1) if (v_eps <= abs(v)) else (abs(v)/v_eps)) + ((0) if (abs(F) <= N*mu_s) else (-N*mu_s/abs(F) + 1)))
    r_x = v
    r_v = nu*(F/c - v)
    r_theta = tilt_rate
    return r_x, r_v, r_theta


@njit
def rates_into(q, dq, p, out):
    """rates() on arrays: fields q, their d/dzeta dq, parameters p; writes out."""
    r = rates(q[0], q[1], q[2], dq[0], dq[1], dq[2], p[0], p[1], p[2], p[3])
    out[0] = r[0]
    out[1] = r[1]
    out[2] = r[2]


@njit
def wave_speed(q, p):
    """Largest |eigenvalue| of d(rates)/d(d_fields) at a node (CFL check)."""
    return 0


BUDGET = ()
BUDGET_KINDS = ()


@njit
def budget_into(q, p, out):
    """Energy densities at a node, in the order of BUDGET."""
    return


def aux_numpy(x, v, theta, tilt_rate, c, mu_s, v_eps):
    """The auxiliary quantities (e.g. Eps, nu) on numpy arrays, as a dict."""
    F = -x + numpy.sin(theta)
    N = numpy.cos(theta)
    nu = c*((1 - numpy.select([numpy.less_equal(abs(F), N*mu_s),True], [0,-N*mu_s/abs(F) + 1], default=numpy.nan))*numpy.select([numpy.less_equal(v_eps, abs(v)),True], [1,abs(v)/v_eps], default=numpy.nan) + numpy.select([numpy.less_equal(abs(F), N*mu_s),True], [0,-N*mu_s/abs(F) + 1], default=numpy.nan))
    return {'F': F, 'N': N, 'nu': nu}


def rates_numpy(x, v, theta, d_x, d_v, d_theta, tilt_rate, c, mu_s, v_eps):
    """The same on numpy arrays: the plain reference for the compiled kernel."""
    F = -x + numpy.sin(theta)
    N = numpy.cos(theta)
    nu = c*((1 - numpy.select([numpy.less_equal(abs(F), N*mu_s),True], [0,-N*mu_s/abs(F) + 1], default=numpy.nan))*numpy.select([numpy.less_equal(v_eps, abs(v)),True], [1,abs(v)/v_eps], default=numpy.nan) + numpy.select([numpy.less_equal(abs(F), N*mu_s),True], [0,-N*mu_s/abs(F) + 1], default=numpy.nan))
    r_x = v
    r_v = nu*(F/c - v)
    r_theta = tilt_rate
    return r_x, r_v, r_theta
