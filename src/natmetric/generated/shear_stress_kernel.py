"""Generated kernel for the shear_stress scene -- do not edit by hand.

Regenerate with `natmetric codegen`; `natmetric codegen --check` fails when this
file is stale.  Source: natmetric.scenes.shear.stress_kernel_spec.
Symbolic input sha256: 5efc7847e8448e52f66f2c46d7ae8c97672c2a8d5686c591ed6d87ead0feee8f
Generator version: 2

Simple shear at an imposed shear stress: d_t alpha from (d7), (r3) with sigma~ held
fixed (the shear rate follows from d_t sigma~ = 0), nondimensional (S = eta_p = 1).
"""

import math

import numpy

from natmetric.jit import njit

NAME = 'shear_stress'
FIELDS = ('alpha',)
PARAMS = ('stress', 'yield_stress')
INITIAL = (0.0,)
SOURCE_SHA256 = '5efc7847e8448e52f66f2c46d7ae8c97672c2a8d5686c591ed6d87ead0feee8f'


@njit
def rates(alpha, d_alpha, stress, yield_stress):
    """Time derivatives of the fields at one point (compiled)."""
    em = math.expm1(alpha)
    eps = em**2/(em + 1) + stress**2*(em + 1)
    nu = ((0) if (eps <= yield_stress**2) else (1 - yield_stress/math.sqrt(eps)))
    r_alpha = -nu*(2*em - eps)/(eps + 2)
    return r_alpha,


@njit
def rates_into(q, dq, p, out):
    """rates() on arrays: fields q, their d/dzeta dq, parameters p; writes out."""
    r = rates(q[0], dq[0], p[0], p[1])
    out[0] = r[0]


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


def aux_numpy(alpha, stress, yield_stress):
    """The auxiliary quantities (e.g. Eps, nu) on numpy arrays, as a dict."""
    em = numpy.expm1(alpha)
    eps = em**2/(em + 1) + stress**2*(em + 1)
    nu = numpy.select([numpy.less_equal(eps, yield_stress**2),True], [0,1 - yield_stress/numpy.sqrt(eps)], default=numpy.nan)
    return {'em': em, 'eps': eps, 'nu': nu}


def rates_numpy(alpha, d_alpha, stress, yield_stress):
    """The same on numpy arrays: the plain reference for the compiled kernel."""
    em = numpy.expm1(alpha)
    eps = em**2/(em + 1) + stress**2*(em + 1)
    nu = numpy.select([numpy.less_equal(eps, yield_stress**2),True], [0,1 - yield_stress/numpy.sqrt(eps)], default=numpy.nan)
    r_alpha = -nu*(2*em - eps)/(eps + 2)
    return r_alpha,
