"""Generated kernel for the slope3d scene -- do not edit by hand.

Regenerate with `natmetric codegen`; `natmetric codegen --check` fails when this
file is stale.  Source: natmetric.scenes.slope3d.kernel_spec.
Symbolic input sha256: 6488cbb5f7bbba953b2f68fce84e1eabb40804dbf123651b36d6a83325ff481c
Generator version: 2

The 3-D slope r = (xi + X(zeta, t), eta, zeta) with the five-parameter det-1
natural metric, in the natural left tensor b = F g_nat^-1 F^T (sigma = S (b - 1)
- p' 1, (e6)) and U: d_t b = L b + b L^T + nu (K 1 - b), K = 3/tr(b^-1) (r3),
Eps = tr b - 3 (e5), nu(Eps) (*3); d_t U = d_zeta b_xz + body_force.
Nondimensional (S = rho = eta_p = 1, section IV D); body_force = (rho G_x H/S)/(H/l0),
yield_stress = sigma_Y/S.
"""

import math

import numpy

from natmetric.jit import njit

NAME = 'slope3d'
FIELDS = ('bxx', 'byy', 'bzz', 'bxy', 'bxz', 'byz', 'U')
PARAMS = ('body_force', 'yield_stress')
INITIAL = (1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0)
SOURCE_SHA256 = '6488cbb5f7bbba953b2f68fce84e1eabb40804dbf123651b36d6a83325ff481c'


@njit
def rates(bxx, byy, bzz, bxy, bxz, byz, U, d_bxx, d_byy, d_bzz, d_bxy, d_bxz, d_byz, d_U, body_force, yield_stress):
    """Time derivatives of the fields at one point (compiled)."""
    det_b = bxx*(byy*bzz - byz**2) - bxy*(bxy*bzz - bxz*byz) + bxz*(bxy*byz - bxz*byy)
    tr_adj_b = bxx*byy + bxx*bzz - bxy**2 - bxz**2 + byy*bzz - byz**2
    K = 3*det_b**(2/3)/tr_adj_b
    eps = bxx + byy + bzz - 3
    nu = ((0) if (eps <= yield_stress**2) else (1 - yield_stress/math.sqrt(eps)))
    r_bxx = 2*bxz*d_U + nu*(K - bxx)
    r_byy = nu*(K - byy)
    r_bzz = nu*(K - bzz)
    r_bxy = -bxy*nu + byz*d_U
    r_bxz = -bxz*nu + bzz*d_U
    r_byz = -byz*nu
    r_U = body_force + d_bxz
    return r_bxx, r_byy, r_bzz, r_bxy, r_bxz, r_byz, r_U


@njit
def rates_into(q, dq, p, out):
    """rates() on arrays: fields q, their d/dzeta dq, parameters p; writes out."""
    r = rates(q[0], q[1], q[2], q[3], q[4], q[5], q[6], dq[0], dq[1], dq[2], dq[3], dq[4], dq[5], dq[6], p[0], p[1])
    out[0] = r[0]
    out[1] = r[1]
    out[2] = r[2]
    out[3] = r[3]
    out[4] = r[4]
    out[5] = r[5]
    out[6] = r[6]


@njit
def interior(q, half, new, dz, dt, p):
    """Richtmyer's half step at the midpoints and full step at the interior
    nodes, fields unrolled (natmetric.solver closes the boundary nodes)."""
    nn = q.shape[1]
    q_bxx, h_bxx, n_bxx = q[0], half[0], new[0]
    q_byy, h_byy, n_byy = q[1], half[1], new[1]
    q_bzz, h_bzz, n_bzz = q[2], half[2], new[2]
    q_bxy, h_bxy, n_bxy = q[3], half[3], new[3]
    q_bxz, h_bxz, n_bxz = q[4], half[4], new[4]
    q_byz, h_byz, n_byz = q[5], half[5], new[5]
    q_U, h_U, n_U = q[6], half[6], new[6]
    for j in range(nn - 1):
        m_bxx = 0.5 * (q_bxx[j] + q_bxx[j + 1])
        m_byy = 0.5 * (q_byy[j] + q_byy[j + 1])
        m_bzz = 0.5 * (q_bzz[j] + q_bzz[j + 1])
        m_bxy = 0.5 * (q_bxy[j] + q_bxy[j + 1])
        m_bxz = 0.5 * (q_bxz[j] + q_bxz[j + 1])
        m_byz = 0.5 * (q_byz[j] + q_byz[j + 1])
        m_U = 0.5 * (q_U[j] + q_U[j + 1])
        r = rates(m_bxx, m_byy, m_bzz, m_bxy, m_bxz, m_byz, m_U, (q_bxx[j + 1] - q_bxx[j]) / dz, (q_byy[j + 1] - q_byy[j]) / dz, (q_bzz[j + 1] - q_bzz[j]) / dz, (q_bxy[j + 1] - q_bxy[j]) / dz, (q_bxz[j + 1] - q_bxz[j]) / dz, (q_byz[j + 1] - q_byz[j]) / dz, (q_U[j + 1] - q_U[j]) / dz, p[0], p[1])
        h_bxx[j] = m_bxx + 0.5 * dt * r[0]
        h_byy[j] = m_byy + 0.5 * dt * r[1]
        h_bzz[j] = m_bzz + 0.5 * dt * r[2]
        h_bxy[j] = m_bxy + 0.5 * dt * r[3]
        h_bxz[j] = m_bxz + 0.5 * dt * r[4]
        h_byz[j] = m_byz + 0.5 * dt * r[5]
        h_U[j] = m_U + 0.5 * dt * r[6]
    for j in range(1, nn - 1):
        m_bxx = 0.5 * (h_bxx[j - 1] + h_bxx[j])
        m_byy = 0.5 * (h_byy[j - 1] + h_byy[j])
        m_bzz = 0.5 * (h_bzz[j - 1] + h_bzz[j])
        m_bxy = 0.5 * (h_bxy[j - 1] + h_bxy[j])
        m_bxz = 0.5 * (h_bxz[j - 1] + h_bxz[j])
        m_byz = 0.5 * (h_byz[j - 1] + h_byz[j])
        m_U = 0.5 * (h_U[j - 1] + h_U[j])
        r = rates(m_bxx, m_byy, m_bzz, m_bxy, m_bxz, m_byz, m_U, (h_bxx[j] - h_bxx[j - 1]) / dz, (h_byy[j] - h_byy[j - 1]) / dz, (h_bzz[j] - h_bzz[j - 1]) / dz, (h_bxy[j] - h_bxy[j - 1]) / dz, (h_bxz[j] - h_bxz[j - 1]) / dz, (h_byz[j] - h_byz[j - 1]) / dz, (h_U[j] - h_U[j - 1]) / dz, p[0], p[1])
        n_bxx[j] = q_bxx[j] + dt * r[0]
        n_byy[j] = q_byy[j] + dt * r[1]
        n_bzz[j] = q_bzz[j] + dt * r[2]
        n_bxy[j] = q_bxy[j] + dt * r[3]
        n_bxz[j] = q_bxz[j] + dt * r[4]
        n_byz[j] = q_byz[j] + dt * r[5]
        n_U[j] = q_U[j] + dt * r[6]


@njit
def wave_speed(q, p):
    """Largest |eigenvalue| of d(rates)/d(d_fields) at a node (CFL check)."""
    bzz = q[2]
    return abs(math.sqrt(bzz))


BUDGET = ('work', 'dissipation', 'kinetic', 'elastic')
BUDGET_KINDS = ('rate', 'rate', 'state', 'state')


@njit
def budget_into(q, p, out):
    """Energy densities at a node, in the order of BUDGET."""
    bxx = q[0]
    byy = q[1]
    bzz = q[2]
    bxy = q[3]
    bxz = q[4]
    byz = q[5]
    U = q[6]
    body_force = p[0]
    yield_stress = p[1]
    det_b = bxx*(byy*bzz - byz**2) - bxy*(bxy*bzz - bxz*byz) + bxz*(bxy*byz - bxz*byy)
    tr_adj_b = bxx*byy + bxx*bzz - bxy**2 - bxz**2 + byy*bzz - byz**2
    K = 3*det_b**(2/3)/tr_adj_b
    eps = bxx + byy + bzz - 3
    nu = ((0) if (eps <= yield_stress**2) else (1 - yield_stress/math.sqrt(eps)))
    out[0] = U*body_force
    out[1] = (1/2)*nu*(-3*K + bxx + byy + bzz)
    out[2] = (1/2)*U**2
    out[3] = (1/2)*eps


def aux_numpy(bxx, byy, bzz, bxy, bxz, byz, U, body_force, yield_stress):
    """The auxiliary quantities (e.g. Eps, nu) on numpy arrays, as a dict."""
    det_b = bxx*(byy*bzz - byz**2) - bxy*(bxy*bzz - bxz*byz) + bxz*(bxy*byz - bxz*byy)
    tr_adj_b = bxx*byy + bxx*bzz - bxy**2 - bxz**2 + byy*bzz - byz**2
    K = 3*det_b**(2/3)/tr_adj_b
    eps = bxx + byy + bzz - 3
    nu = numpy.select([numpy.less_equal(eps, yield_stress**2),True], [0,1 - yield_stress/numpy.sqrt(eps)], default=numpy.nan)
    return {'det_b': det_b, 'tr_adj_b': tr_adj_b, 'K': K, 'eps': eps, 'nu': nu}


def rates_numpy(bxx, byy, bzz, bxy, bxz, byz, U, d_bxx, d_byy, d_bzz, d_bxy, d_bxz, d_byz, d_U, body_force, yield_stress):
    """The same on numpy arrays: the plain reference for the compiled kernel."""
    det_b = bxx*(byy*bzz - byz**2) - bxy*(bxy*bzz - bxz*byz) + bxz*(bxy*byz - bxz*byy)
    tr_adj_b = bxx*byy + bxx*bzz - bxy**2 - bxz**2 + byy*bzz - byz**2
    K = 3*det_b**(2/3)/tr_adj_b
    eps = bxx + byy + bzz - 3
    nu = numpy.select([numpy.less_equal(eps, yield_stress**2),True], [0,1 - yield_stress/numpy.sqrt(eps)], default=numpy.nan)
    r_bxx = 2*bxz*d_U + nu*(K - bxx)
    r_byy = nu*(K - byy)
    r_bzz = nu*(K - bzz)
    r_bxy = -bxy*nu + byz*d_U
    r_bxz = -bxz*nu + bzz*d_U
    r_byz = -byz*nu
    r_U = body_force + d_bxz
    return r_bxx, r_byy, r_bzz, r_bxy, r_bxz, r_byz, r_U
