"""Generated kernel for the slope scene -- do not edit by hand.

Regenerate with `natmetric codegen`; `natmetric codegen --check` fails when this
file is stale.  Source: natmetric.scenes.slope.kernel_spec.
Symbolic input sha256: 3a11cf42323ab755995d4cf7058232c086e2caa602094f4369a36984e2a01f09
Generator version: 2

(eqs:1D) of the paper: d_t alpha (*a), d_t sigma~ (*s), d_t U (*u), with Eps (Eps)
and nu(Eps) (*3), nondimensional (S = rho = eta_p = 1, section IV D).
Arguments: the fields, their d/dzeta, body_force = (rho G_x H/S)/(H/l0),
yield_stress = sigma_Y/S.
"""

import math

import numpy

from natmetric.jit import njit

NAME = 'slope'
FIELDS = ('alpha', 'sigma', 'U')
PARAMS = ('body_force', 'yield_stress')
INITIAL = (0.0, 0.0, 0.0)
SOURCE_SHA256 = '3a11cf42323ab755995d4cf7058232c086e2caa602094f4369a36984e2a01f09'


@njit
def rates(alpha, sigma, U, d_alpha, d_sigma, d_U, body_force, yield_stress):
    """Time derivatives of the fields at one point (compiled)."""
    em = math.expm1(alpha)
    eps = em**2/(em + 1) + sigma**2*(em + 1)
    nu = ((0) if (eps <= yield_stress**2) else (1 - yield_stress/math.sqrt(eps)))
    r_alpha = -nu*(2*em - eps)/(eps + 2)
    r_sigma = d_U/(em + 1) - nu*sigma
    r_U = body_force + d_sigma
    return r_alpha, r_sigma, r_U


@njit
def rates_into(q, dq, p, out):
    """rates() on arrays: fields q, their d/dzeta dq, parameters p; writes out."""
    r = rates(q[0], q[1], q[2], dq[0], dq[1], dq[2], p[0], p[1])
    out[0] = r[0]
    out[1] = r[1]
    out[2] = r[2]


@njit
def interior(q, half, new, dz, dt, p):
    """Richtmyer's half step at the midpoints and full step at the interior
    nodes, fields unrolled (natmetric.solver closes the boundary nodes)."""
    nn = q.shape[1]
    q_alpha, h_alpha, n_alpha = q[0], half[0], new[0]
    q_sigma, h_sigma, n_sigma = q[1], half[1], new[1]
    q_U, h_U, n_U = q[2], half[2], new[2]
    for j in range(nn - 1):
        m_alpha = 0.5 * (q_alpha[j] + q_alpha[j + 1])
        m_sigma = 0.5 * (q_sigma[j] + q_sigma[j + 1])
        m_U = 0.5 * (q_U[j] + q_U[j + 1])
        r = rates(m_alpha, m_sigma, m_U, (q_alpha[j + 1] - q_alpha[j]) / dz, (q_sigma[j + 1] - q_sigma[j]) / dz, (q_U[j + 1] - q_U[j]) / dz, p[0], p[1])
        h_alpha[j] = m_alpha + 0.5 * dt * r[0]
        h_sigma[j] = m_sigma + 0.5 * dt * r[1]
        h_U[j] = m_U + 0.5 * dt * r[2]
    for j in range(1, nn - 1):
        m_alpha = 0.5 * (h_alpha[j - 1] + h_alpha[j])
        m_sigma = 0.5 * (h_sigma[j - 1] + h_sigma[j])
        m_U = 0.5 * (h_U[j - 1] + h_U[j])
        r = rates(m_alpha, m_sigma, m_U, (h_alpha[j] - h_alpha[j - 1]) / dz, (h_sigma[j] - h_sigma[j - 1]) / dz, (h_U[j] - h_U[j - 1]) / dz, p[0], p[1])
        n_alpha[j] = q_alpha[j] + dt * r[0]
        n_sigma[j] = q_sigma[j] + dt * r[1]
        n_U[j] = q_U[j] + dt * r[2]


@njit
def wave_speed(q, p):
    """Largest |eigenvalue| of d(rates)/d(d_fields) at a node (CFL check)."""
    alpha = q[0]
    em = math.expm1(alpha)
    return abs(math.sqrt(1/(em + 1)))


BUDGET = ('work', 'dissipation', 'kinetic', 'elastic')
BUDGET_KINDS = ('rate', 'rate', 'state', 'state')


@njit
def budget_into(q, p, out):
    """Energy densities at a node, in the order of BUDGET."""
    alpha = q[0]
    sigma = q[1]
    U = q[2]
    body_force = p[0]
    yield_stress = p[1]
    em = math.expm1(alpha)
    eps = em**2/(em + 1) + sigma**2*(em + 1)
    nu = ((0) if (eps <= yield_stress**2) else (1 - yield_stress/math.sqrt(eps)))
    out[0] = U*body_force
    out[1] = (1/2)*eps*nu*(eps + 4)/(eps + 2)
    out[2] = (1/2)*U**2
    out[3] = (1/2)*eps


def aux_numpy(alpha, sigma, U, body_force, yield_stress):
    """The auxiliary quantities (e.g. Eps, nu) on numpy arrays, as a dict."""
    em = numpy.expm1(alpha)
    eps = em**2/(em + 1) + sigma**2*(em + 1)
    nu = numpy.select([numpy.less_equal(eps, yield_stress**2),True], [0,1 - yield_stress/numpy.sqrt(eps)], default=numpy.nan)
    return {'em': em, 'eps': eps, 'nu': nu}


def rates_numpy(alpha, sigma, U, d_alpha, d_sigma, d_U, body_force, yield_stress):
    """The same on numpy arrays: the plain reference for the compiled kernel."""
    em = numpy.expm1(alpha)
    eps = em**2/(em + 1) + sigma**2*(em + 1)
    nu = numpy.select([numpy.less_equal(eps, yield_stress**2),True], [0,1 - yield_stress/numpy.sqrt(eps)], default=numpy.nan)
    r_alpha = -nu*(2*em - eps)/(eps + 2)
    r_sigma = d_U/(em + 1) - nu*sigma
    r_U = body_force + d_sigma
    return r_alpha, r_sigma, r_U
