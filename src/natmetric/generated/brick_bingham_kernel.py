"""Generated kernel for the brick_bingham scene -- do not edit by hand.

Regenerate with `natmetric codegen`; `natmetric codegen --check` fails when this
file is stale.  Source: natmetric.scenes.brick.bingham_spec.
Symbolic input sha256: ebdeac5306b16350cd467c9993fd7ed78ab79295b56591bf718048afa9867c8e
Generator version: 2

Duran's brick with the Bingham-like element, (h1)-(h3): fields x, v, x_nat, theta;
m = G = k = 1; nu(T) = (kappa/mu) max(0, 1 - T_Y/|T|) written as a branch.
"""

import math

import numpy

from natmetric.jit import njit

NAME = 'brick_bingham'
FIELDS = ('x', 'v', 'x_nat', 'theta')
PARAMS = ('tilt_rate', 'kappa', 'mu', 'T_Y')
INITIAL = (0.0, 0.0, 0.0, 0.0)
SOURCE_SHA256 = 'ebdeac5306b16350cd467c9993fd7ed78ab79295b56591bf718048afa9867c8e'


@njit
def rates(x, v, x_nat, theta, d_x, d_v, d_x_nat, d_theta, tilt_rate, kappa, mu, T_Y):
    """Time derivatives of the fields at one point (compiled)."""
    T = kappa*(x - x_nat)
    nu = ((0) if (T_Y >= abs(T)) else (kappa*(-T_Y/abs(T) + 1)/mu))
    r_x = v
    r_v = -T - x + math.sin(theta)
    r_x_nat = nu*(x - x_nat)
    r_theta = tilt_rate
    return r_x, r_v, r_x_nat, r_theta


@njit
def rates_into(q, dq, p, out):
    """rates() on arrays: fields q, their d/dzeta dq, parameters p; writes out."""
    r = rates(q[0], q[1], q[2], q[3], dq[0], dq[1], dq[2], dq[3], p[0], p[1], p[2], p[3])
    out[0] = r[0]
    out[1] = r[1]
    out[2] = r[2]
    out[3] = r[3]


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


def aux_numpy(x, v, x_nat, theta, tilt_rate, kappa, mu, T_Y):
    """The auxiliary quantities (e.g. Eps, nu) on numpy arrays, as a dict."""
    T = kappa*(x - x_nat)
    nu = numpy.select([numpy.greater_equal(T_Y, abs(T)),True], [0,kappa*(-T_Y/abs(T) + 1)/mu], default=numpy.nan)
    return {'T': T, 'nu': nu}


def rates_numpy(x, v, x_nat, theta, d_x, d_v, d_x_nat, d_theta, tilt_rate, kappa, mu, T_Y):
    """The same on numpy arrays: the plain reference for the compiled kernel."""
    T = kappa*(x - x_nat)
    nu = numpy.select([numpy.greater_equal(T_Y, abs(T)),True], [0,kappa*(-T_Y/abs(T) + 1)/mu], default=numpy.nan)
    r_x = v
    r_v = -T - x + numpy.sin(theta)
    r_x_nat = nu*(x - x_nat)
    r_theta = tilt_rate
    return r_x, r_v, r_x_nat, r_theta
