"""Generated kernel for the shear scene -- do not edit by hand.

Regenerate with `natmetric codegen`; `natmetric codegen --check` fails when this
file is stale.  Source: natmetric.scenes.shear.kernel_spec.
Symbolic input sha256: 5b05669733092cb81c6f094a571497782db474004c0baa979817c55c1f78fc19
Generator version: 2

Simple shear r = (xi + gamma(t) zeta, zeta) at a constant shear rate: d_t alpha and
d_t sigma~ from (d7), (r3), (e6), nondimensional (S = eta_p = 1).
"""

import math

import numpy

from natmetric.jit import njit

NAME = 'shear'
FIELDS = ('alpha', 'sigma')
PARAMS = ('shear_rate', 'yield_stress')
INITIAL = (0.0, 0.0)
SOURCE_SHA256 = '5b05669733092cb81c6f094a571497782db474004c0baa979817c55c1f78fc19'


@njit
def rates(alpha, sigma, d_alpha, d_sigma, shear_rate, yield_stress):
    """Time derivatives of the fields at one point (compiled)."""
    em = math.expm1(alpha)
    eps = em**2/(em + 1) + sigma**2*(em + 1)
    nu = ((0) if (eps <= yield_stress**2) else (1 - yield_stress/math.sqrt(eps)))
    r_alpha = -nu*(2*em - eps)/(eps + 2)
    r_sigma = -nu*sigma + shear_rate/(em + 1)
    return r_alpha, r_sigma


@njit
def rates_into(q, dq, p, out):
    """rates() on arrays: fields q, their d/dzeta dq, parameters p; writes out."""
    r = rates(q[0], q[1], dq[0], dq[1], p[0], p[1])
    out[0] = r[0]
    out[1] = r[1]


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


def aux_numpy(alpha, sigma, shear_rate, yield_stress):
    """The auxiliary quantities (e.g. Eps, nu) on numpy arrays, as a dict."""
    em = numpy.expm1(alpha)
    eps = em**2/(em + 1) + sigma**2*(em + 1)
    nu = numpy.select([numpy.less_equal(eps, yield_stress**2),True], [0,1 - yield_stress/numpy.sqrt(eps)], default=numpy.nan)
    return {'em': em, 'eps': eps, 'nu': nu}


def rates_numpy(alpha, sigma, d_alpha, d_sigma, shear_rate, yield_stress):
    """The same on numpy arrays: the plain reference for the compiled kernel."""
    em = numpy.expm1(alpha)
    eps = em**2/(em + 1) + sigma**2*(em + 1)
    nu = numpy.select([numpy.less_equal(eps, yield_stress**2),True], [0,1 - yield_stress/numpy.sqrt(eps)], default=numpy.nan)
    r_alpha = -nu*(2*em - eps)/(eps + 2)
    r_sigma = -nu*sigma + shear_rate/(em + 1)
    return r_alpha, r_sigma
