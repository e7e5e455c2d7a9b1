"""Generated kernel for the slope3d scene -- do not edit by hand.

Regenerate with `natmetric codegen`; `natmetric codegen --check` fails when this
file is stale.  Source: natmetric.scenes.slope3d.kernel_spec.
Symbolic input sha256: 6488cbb5f7bbba953b2f68fce84e1eabb40804dbf123651b36d6a83325ff481c
Generator version: 1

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
