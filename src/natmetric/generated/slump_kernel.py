"""Generated kernel for the slump scene -- do not edit by hand.

Regenerate with `natmetric codegen`; `natmetric codegen --check` fails when this
file is stale.
Source: natmetric.studies.entries.declared_entry.<locals>.spec.
Symbolic input sha256: 649157113a9eebe4976c25a15cecba1c0bd32389b46a195e457fe4ae40b5638b
Generator version: 5

The declared 2-D scene slump, on its label space (xi, zeta), integrated by
the material point method (natmetric.numerics.mpm).  At a material point with
velocity gradient L: d_t b = L b + b L^T + nu (K 1 - b), K (r3), Eps = tr b - 2
(e5), nu(Eps) by the scene's law; the stress is dev(S b) of (e6) and the
pressure is the bulk modulus's; nondimensional (S = rho = eta_p = 1, section
IV D).
locality: d_t b at a point depends on b and L only: derived, F absent
point law: the velocity gradient L is free of Fxx(t), Fxz(t), Fzx(t), Fzz(t): numeric
point law: (d7) for b = F g_nat^-1 F^T: d_t b = L b + b L^T + nu (K 1 - b): numeric (3 points, 40 digits, seed 2024)
point law: (r3) K = n_d / tr(b^-1): numeric (3 points, 40 digits, seed 2024)
point law: (e5) Eps = tr b - n_d: numeric (3 points, 40 digits, seed 2024)
stress: F P F^T (d6) + sigma (e6) is isotropic: exact (cancel)
momentum (d1): rho D_t v = div sigma + rho G (the Piola identity): solved in its weak form
xi = 0: a mirror line (the other half's image): declared
free surface P^ij n_j = 0 (BC.TensorP): the weak form's natural condition
"""

import functools  # noqa: F401 (numpy's Max/Min prints use it)
import math

import numpy
import numpy as np

from natmetric.jit import njit, prange

NAME = 'slump'
FIELDS = ('bxx', 'bzz', 'bxz')
PARAMS = ('drive_factor', 'lxx', 'lxz', 'lzx', 'lzz', 'h', 'width', 'gravity', 'yield_', 'kappa', 'slip', 't_end')
INITIAL = (1.0, 1.0, 0.0)
SOURCE_SHA256 = '649157113a9eebe4976c25a15cecba1c0bd32389b46a195e457fe4ae40b5638b'


@njit(cache=True)
def rates(bxx, bzz, bxz, d_bxx, d_bzz, d_bxz, drive_factor, lxx, lxz, lzx, lzz, h, width, gravity, yield_, kappa, slip, t_end):
    """Time derivatives of the fields at one point (compiled)."""
    det_b = bxx*bzz - bxz**2
    tr_adj_b = bxx + bzz
    K = 2*math.sqrt(det_b)/tr_adj_b
    eps = bxx + bzz - 2
    nu = ((0) if (eps <= yield_**2) else (1 - yield_/math.sqrt(eps)))
    _x0 = bxx*drive_factor
    _x1 = bxz*drive_factor
    _x2 = 2*_x1
    _x3 = bzz*drive_factor
    r_bxx = 2*_x0*lxx + _x2*lxz + nu*(K - bxx)
    r_bzz = _x2*lzx + 2*_x3*lzz + nu*(K - bzz)
    r_bxz = _x0*lzx + _x1*lxx + _x1*lzz + _x3*lxz - bxz*nu
    return r_bxx, r_bzz, r_bxz


@njit(cache=True)
def rates_into(q, dq, p, out):
    """rates() on arrays: fields q, their d/dzeta dq, parameters p; writes out."""
    r = rates(q[0], q[1], q[2], dq[0], dq[1], dq[2], p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10], p[11])
    out[0] = r[0]
    out[1] = r[1]
    out[2] = r[2]


@njit(cache=True)
def point_rates(bxx, bzz, bxz, lxx, lxz, lzx, lzz, p):
    """d_t b at a material point with velocity gradient L; p: the scene's
    parameters (PARAMS after drive_factor and L)."""
    return rates(bxx, bzz, bxz, 0.0, 0.0, 0.0, 1.0, lxx, lxz, lzx, lzz, p[0], p[1], p[2], p[3], p[4], p[5], p[6])


@njit(cache=True)
def deviatoric_stress(bxx, bzz, bxz):
    """The deviatoric Cauchy stress (s_xx, s_xz, s_zz) of (e6)."""
    return (1/2)*bxx - 1/2*bzz, bxz, -1/2*bxx + (1/2)*bzz


@njit(cache=True)
def stored_energy(bxx, bzz, bxz):
    """The elastic energy per unit volume, E = S Eps / 2 (e5)."""
    return (1/2)*bxx + (1/2)*bzz - 1


@njit(cache=True)
def body_force(p):
    """The body force per unit volume (G_x, G_z) (rho = 1)."""
    gravity = p[2]
    return 0.0, float(-gravity)


SYMMETRY = True
PERIODIC = False


def wall_conditions(p):
    """The walls at zeta = 0: (component, kind, a, c, e) of a f + c f' + e = 0
    (natmetric.declaration.plane.Wall), from the scene's parameters p."""
    slip = p[5]
    return ((0, 1, 1.0, float(-slip), 0.0), (1, 1, 1.0, 0.0, 0.0), )


@njit(cache=True)
def wave_speed(q, p):
    """Largest |eigenvalue| of d(rates)/d(d_fields) at a node (CFL check)."""
    return 0


BUDGET = ()
BUDGET_KINDS = ()


@njit(cache=True)
def budget_into(q, p, out):
    """Energy densities at a node, in the order of BUDGET."""
    return


def aux_numpy(bxx, bzz, bxz, drive_factor, lxx, lxz, lzx, lzz, h, width, gravity, yield_, kappa, slip, t_end):
    """The auxiliary quantities (e.g. Eps, nu) on numpy arrays, as a dict."""
    det_b = bxx*bzz - bxz**2
    tr_adj_b = bxx + bzz
    K = 2*numpy.sqrt(det_b)/tr_adj_b
    eps = bxx + bzz - 2
    nu = numpy.select([numpy.less_equal(eps, yield_**2),True], [0,1 - yield_/numpy.sqrt(eps)], default=numpy.nan)
    return {'det_b': det_b, 'tr_adj_b': tr_adj_b, 'K': K, 'eps': eps, 'nu': nu}


def rates_numpy(bxx, bzz, bxz, d_bxx, d_bzz, d_bxz, drive_factor, lxx, lxz, lzx, lzz, h, width, gravity, yield_, kappa, slip, t_end):
    """The same on numpy arrays: the plain reference for the compiled kernel."""
    det_b = bxx*bzz - bxz**2
    tr_adj_b = bxx + bzz
    K = 2*numpy.sqrt(det_b)/tr_adj_b
    eps = bxx + bzz - 2
    nu = numpy.select([numpy.less_equal(eps, yield_**2),True], [0,1 - yield_/numpy.sqrt(eps)], default=numpy.nan)
    _x0 = bxx*drive_factor
    _x1 = bxz*drive_factor
    _x2 = 2*_x1
    _x3 = bzz*drive_factor
    r_bxx = 2*_x0*lxx + _x2*lxz + nu*(K - bxx)
    r_bzz = _x2*lzx + 2*_x3*lzz + nu*(K - bzz)
    r_bxz = _x0*lzx + _x1*lxx + _x1*lzz + _x3*lxz - bxz*nu
    return r_bxx, r_bzz, r_bxz


def observables_numpy(bxx, bzz, bxz, drive_factor, lxx, lxz, lzx, lzz, h, width, gravity, yield_, kappa, slip, t_end):
    """The scene's observables on numpy arrays of the fields, as a dict."""
    _o0 = bxx + bzz - 2
    _o1 = bxz
    _o2 = (1/2)*bxx - 1/2*bzz
    return {'strain_energy': _o0 + 0 * bxx, 'shear': _o1 + 0 * bxx, 'normal': _o2 + 0 * bxx}


def left_tensor_numpy(bxx, bzz, bxz, drive_factor, lxx, lxz, lzx, lzz, h, width, gravity, yield_, kappa, slip, t_end):
    """The natural left tensor b on numpy arrays of the fields: its components
    b_xx, b_yy, ... then b_xy, ..., as a tuple (each state must keep b positive
    definite)."""
    _b0 = bxx + 0 * bxx
    _b1 = bzz + 0 * bxx
    _b2 = bxz + 0 * bxx
    return (_b0, _b1, _b2,)


# --- the integrator (natmetric.numerics templates) ---

OK = 0
NON_FINITE = 1
RUNAWAY = 2
CFL_EXCEEDED = 3
CFL_LIMIT = 1.0
CHECK_EVERY = 8
UNRESOLVED = 4

#: step: on for t < s[0] (the slope's switch-off at T*); sine: sin(s[1] t) for
#: t < s[0], 0 after (a layer shaken at angular frequency s[1]); formula: a scene's
#: own f(t) for t < s[0], with its parameters from s[2] on.
SCHEDULES = ("step", "sine", "formula")


@njit(cache=True)
def formula_schedule(t, s):
    """A scene's own f(t), generated from its declaration (NaN for a scene without one)."""
    return math.nan  # the formula schedule


@njit(cache=True)
def schedule(kind, t, s):
    """The forcing factor f(t) of SCHEDULES[kind] with parameters s."""
    if kind == 0:
        return 1.0 if t < s[0] else 0.0
    if kind == 1:
        return math.sin(s[1] * t) if t < s[0] else 0.0
    if kind == 2:
        return formula_schedule(t, s) if t < s[0] else 0.0
    return math.nan


#: grid nodes beyond each side of the domain (the quadratic B-spline's reach, plus one)
GHOST = 2
#: why a run was unresolved (report[1]): J out of range, a particle off the grid
J_OUT, OFF_GRID = 1, 2
#: the particles, the grid and the record are natmetric.numerics.problem's PlaneParticles,
#: PlaneGrid and PlaneRecord; a wall's kind: 0 free, 1 a value condition
#: a f + c f' + e = 0, 2 f' = 0


@njit(cache=True, inline="always")
def _weights(f):
    """The quadratic B-spline weights of the three nodes around a particle at offset f."""
    return 0.5 * (1.5 - f) ** 2, 0.75 - (f - 1.0) ** 2, 0.5 * (f - 0.5) ** 2


@njit(cache=True, inline="always")
def _slopes(f):
    """The derivatives of :func:`_weights` with respect to the particle's position, in
    cells: the B-spline gradient, exact for a quadratic field of the nodes."""
    return f - 1.5, 2.0 * (1.0 - f), f - 0.5


@njit(cache=True)
def _stencil(x, z, x_lo, inv):
    """The grid nodes around a particle at (x, z): the lower-left node's indices, the
    offsets from it (in cells) and the weights of the three nodes along each axis."""
    gx = (x - x_lo) * inv + GHOST
    gz = z * inv + GHOST - 0.5  # rows at z = (j - GHOST + 1/2) dx: the wall midway between
    bx = int(gx - 0.5)
    bz = int(gz - 0.5)
    fx = gx - bx
    fz = gz - bz
    return bx, bz, fx, fz, _weights(fx), _weights(fz)


@njit(cache=True, inline="always")
def _column(ii, periodic, nxper):
    """The grid column that node column ``ii`` stands for: itself, or its image within the
    period when the scene is periodic in x."""
    if periodic:
        return (ii - GHOST) % nxper + GHOST
    return ii


@njit(cache=True, parallel=True)
def p2g(P, G, dt):
    """Scatter the particles' mass, momentum and stress to the grid (one grid per thread)."""
    xp, vp, Cp, q, Jp, mp, Vp = P.x, P.v, P.C, P.q, P.J, P.m, P.V
    grid, held, geom, conf = G.nodes, G.held, G.geom, G.conf
    n = xp.shape[0]
    dx, x_lo, kappa, zeta_b = geom[0], geom[1], geom[2], geom[3]
    periodic, nxper, nchunk = conf[0], conf[1], conf[5]
    inv = 1.0 / dx
    grid[:] = 0.0
    held[:] = 0.0
    size = (n + nchunk - 1) // nchunk
    for c in prange(nchunk):
        g = grid[c]
        hc = held[c]
        for p in range(c * size, min(n, (c + 1) * size)):
            bx, bz, fx, fz, wx, wz = _stencil(xp[p, 0], xp[p, 1], x_lo, inv)
            sxx, sxz, szz = deviatoric_stress(q[p, 0], q[p, 1], q[p, 2])
            J = Jp[p]
            trL = Cp[p, 0] + Cp[p, 3]  # APIC's divergence: the one the grid's work sees
            sv = J * (kappa * (J - 1.0) + zeta_b * trL)
            k = -dt * Vp[p] * 4.0 * inv * inv
            m = mp[p]
            a11 = k * (sxx + sv) + m * Cp[p, 0]
            a12 = k * sxz + m * Cp[p, 1]
            a21 = k * sxz + m * Cp[p, 2]
            a22 = k * (szz + sv) + m * Cp[p, 3]
            for di in range(3):
                ii = _column(bx + di, periodic, nxper)
                ox = (di - fx) * dx
                for dj in range(3):
                    jj = bz + dj
                    oz = (dj - fz) * dx
                    w = wx[di] * wz[dj]
                    g[ii, jj, 0] += w * (m * vp[p, 0] + a11 * ox + a12 * oz)
                    g[ii, jj, 1] += w * (m * vp[p, 1] + a21 * ox + a22 * oz)
                    g[ii, jj, 2] += w * m
                    if jj == GHOST - 1:  # the ghost row: its shear moment, the wall's traction
                        hc[ii, 0] += w * k * sxz * oz
                        hc[ii, 1] -= 8.0 * w * Vp[p] * J * oz * inv * inv * inv
    for c in range(1, nchunk):
        grid[0] += grid[c]
        held[0] += held[c]


@njit(cache=True)
def _wall_value(kind, cond, v1, dx):
    """The wall's value under a f + c f' + e = 0 (``cond`` = a, c, e) with the first row
    at dx/2 holding v1: the value and the inward slope 2 (v1 - f(0))/dx at z = 0 of the
    B-spline field whose ghost row below is the odd image about the wall's value."""
    a, c, e = cond[0], cond[1], cond[2]
    if kind != 1:
        return v1
    return -(2.0 * c * v1 / dx + e) / (a - 2.0 * c / dx)


@njit(cache=True, inline="always")
def _ghosts(kind, wall, v1, v2):
    """The two ghost rows below the wall, at -dx/2 and -3 dx/2, from the rows at dx/2 and
    3 dx/2: the odd image about the wall's value under a value condition, so that the
    B-spline field takes the wall's value and slope at z = 0 exactly (the weights there
    are 1/2 on the first row and on the ghost row, none on the others), whatever the
    rows above hold; the even image (no normal gradient) otherwise."""
    if kind != 1:
        return v1, v2
    return 2.0 * wall - v1, 2.0 * wall - v2


@njit(cache=True, inline="always")
def _wall_scale(q):
    """The mean traction's factor on a node column whose first cell holds the wall
    quadrature ``q``: 1/q, q floored at 1/2 (the paste's ends)."""
    return 1.0 / max(q, 0.5)


@njit(cache=True)
def grid_update(G, dt, gx, gz, t):
    """Grid velocities from momentum, the body force and the boundaries at the time t;
    G.wall keeps the wall's values.  A supply (conf[6] > 0) holds the first conf[6] node
    columns at the velocity (f G.drive[row], 0), f = min(1, t / geom[8]) rising from
    rest over geom[8] (at once where that is 0), the wall's conditions then applied to
    them as to any."""
    gv, geom, conf, walls, last = G.velocity, G.geom, G.conf, G.walls, G.wall
    g = G.nodes[0]
    dx = geom[0]
    nx, nz = g.shape[0], g.shape[1]
    held = G.held[0]
    if conf[4]:  # the symmetry line x = 0: the ghost columns' matter is the mirror image's
        for k in range(1, GHOST + 1):
            for j in range(nz):
                g[GHOST + k, j, 0] -= g[GHOST - k, j, 0]
                g[GHOST + k, j, 1] += g[GHOST - k, j, 1]
                g[GHOST + k, j, 2] += g[GHOST - k, j, 2]
            held[GHOST + k, 0] -= held[GHOST - k, 0]  # the wall's share of it too
            held[GHOST + k, 1] += held[GHOST - k, 1]
    if conf[2] == 1 and conf[7] == 1:  # U's traction the first cell's mean shear stress
        for i in range(nx):
            if held[i, 1] > 0.0:
                # the real rows took the moment's other half: the fold carries the scaling
                f = _wall_scale(held[i, 1])
                g[i, GHOST - 1, 0] -= 2.0 * held[i, 0] * (1.0 - f)
    for comp in range(2):  # the wall z = 0: the ghost rows' matter is the image flow's
        kind = conf[2 + comp]
        if kind == 0:
            continue
        for i in range(nx):
            for k in range(1, GHOST + 1):  # the row at -(k - 1/2) dx onto (k - 1/2) dx
                if kind == 1:  # the image moves as 2 f_wall - f: odd about the wall value
                    g[i, GHOST + k - 1, comp] += (2.0 * last[i, comp] * g[i, GHOST - k, 2]
                                                  - g[i, GHOST - k, comp])  # fmt: skip
                else:  # no normal gradient: the image moves as the paste does
                    g[i, GHOST + k - 1, comp] += g[i, GHOST - k, comp]
    if conf[2] != 0 or conf[3] != 0:
        for i in range(nx):
            for k in range(1, GHOST + 1):
                g[i, GHOST + k - 1, 2] += g[i, GHOST - k, 2]
    for i in range(nx):
        for j in range(nz):
            m = g[i, j, 2]
            if m <= 0.0:
                gv[i, j, 0] = 0.0
                gv[i, j, 1] = 0.0
            else:
                gv[i, j, 0] = g[i, j, 0] / m + dt * gx
                gv[i, j, 1] = g[i, j, 1] / m + dt * gz
    if conf[6] > 0:  # a supply's reservoir: its node columns move at the inflow's profile
        drive = G.drive
        ramp = geom[8]
        f = min(1.0, t / ramp) if ramp > 0.0 else 1.0
        for i in range(min(conf[6], nx)):
            for j in range(nz):
                gv[i, j, 0] = f * drive[j]
                gv[i, j, 1] = 0.0
    if conf[4]:
        for j in range(nz):
            gv[GHOST, j, 0] = 0.0
            for k in range(1, GHOST + 1):
                gv[GHOST - k, j, 0] = -gv[GHOST + k, j, 0]
                gv[GHOST - k, j, 1] = gv[GHOST + k, j, 1]
    for i in range(nx):
        for comp in range(2):
            kind = conf[2 + comp]
            if kind == 0:
                continue
            v1, v2 = gv[i, GHOST, comp], gv[i, GHOST + 1, comp]
            wall = _wall_value(kind, walls[comp], v1, dx)
            last[i, comp] = wall
            # the ghost rows a point next to the wall reads (one at z < -dx/2 is off the grid)
            gv[i, GHOST - 1, comp], gv[i, GHOST - 2, comp] = _ghosts(kind, wall, v1, v2)


@njit(cache=True)
def _law(b0, b1, b2, l11, l12, l21, l22, dt, pars):
    """b = (b_xx, b_zz, b_xz) over dt: the midpoint rule of the point law with the
    isochoric velocity gradient frozen, then det b = 1 restored; returns the new b and
    the energy the relaxation released (the stress power less the stored energy's rise)."""
    h = 0.5 * (l11 + l22)
    m11, m22 = l11 - h, l22 - h
    sxx, sxz, szz = deviatoric_stress(b0, b1, b2)
    power = sxx * m11 + sxz * (l12 + l21) + szz * m22
    r0, r1, r2 = point_rates(b0, b1, b2, m11, l12, l21, m22, pars)
    r0, r1, r2 = point_rates(b0 + 0.5 * dt * r0, b1 + 0.5 * dt * r1, b2 + 0.5 * dt * r2,
                             m11, l12, l21, m22, pars)  # fmt: skip
    n0, n1, n2 = b0 + dt * r0, b1 + dt * r1, b2 + dt * r2
    d = n0 * n1 - n2 * n2
    if d > 0.0:
        s = 1.0 / math.sqrt(d)
        n0, n1, n2 = n0 * s, n1 * s, n2 * s
    return n0, n1, n2, dt * power - (stored_energy(n0, n1, n2) - stored_energy(b0, b1, b2))


@njit(cache=True, parallel=True)
def g2p(P, G, dt, pars, released, report):
    """Gather velocities and velocity gradients, move the particles, update the law."""
    xp, vp, Cp, q, Jp, Fp, Vp = P.x, P.v, P.C, P.q, P.J, P.F, P.V
    gv, geom, conf = G.velocity, G.geom, G.conf
    n = xp.shape[0]
    dx, x_lo, j_tol, z_hi, x_hi = geom[0], geom[1], geom[5], geom[6], geom[7]
    periodic, nxper = conf[0], conf[1]
    inv = 1.0 / dx
    span = nxper * dx
    for p in prange(n):
        bx, bz, fx, fz, wx, wz = _stencil(xp[p, 0], xp[p, 1], x_lo, inv)
        sx, sz = _slopes(fx), _slopes(fz)
        ux = uz = 0.0
        c11 = c12 = c21 = c22 = 0.0
        l11 = l12 = l21 = l22 = 0.0
        for di in range(3):
            ii = _column(bx + di, periodic, nxper)
            ox = (di - fx) * dx
            for dj in range(3):
                jj = bz + dj
                oz = (dj - fz) * dx
                w = wx[di] * wz[dj]
                vx = gv[ii, jj, 0]
                vz = gv[ii, jj, 1]
                ux += w * vx
                uz += w * vz
                c11 += w * vx * ox
                c12 += w * vx * oz
                c21 += w * vz * ox
                c22 += w * vz * oz
                gx = sx[di] * wz[dj]
                gz = wx[di] * sz[dj]
                l11 += vx * gx
                l12 += vx * gz
                l21 += vz * gx
                l22 += vz * gz
        l11, l12, l21, l22 = l11 * inv, l12 * inv, l21 * inv, l22 * inv
        k = 4.0 * inv * inv
        c11, c12, c21, c22 = k * c11, k * c12, k * c21, k * c22
        vp[p, 0], vp[p, 1] = ux, uz
        Cp[p, 0], Cp[p, 1], Cp[p, 2], Cp[p, 3] = c11, c12, c21, c22
        xp[p, 0] += dt * ux
        xp[p, 1] += dt * uz
        if periodic:
            if xp[p, 0] < x_lo:
                xp[p, 0] += span
            elif xp[p, 0] >= x_lo + span:
                xp[p, 0] -= span
        q[p, 0], q[p, 1], q[p, 2], de = _law(q[p, 0], q[p, 1], q[p, 2], l11, l12, l21, l22,
                                             dt, pars)  # fmt: skip
        released[p] = Vp[p] * de
        f11, f12, f21, f22 = 1.0 + dt * l11, dt * l12, dt * l21, 1.0 + dt * l22
        Jp[p] *= f11 * f22 - f12 * f21
        a, b, c, d = Fp[p, 0], Fp[p, 1], Fp[p, 2], Fp[p, 3]
        Fp[p, 0], Fp[p, 1] = f11 * a + f12 * c, f11 * b + f12 * d
        Fp[p, 2], Fp[p, 3] = f21 * a + f22 * c, f21 * b + f22 * d
        off = xp[p, 1] < -0.5 * dx or xp[p, 1] > z_hi or (
            not periodic and (xp[p, 0] < x_lo - 0.5 * dx or xp[p, 0] > x_hi))
        if off:
            report[p] = OFF_GRID
        elif abs(Jp[p] - 1.0) > j_tol:
            report[p] = J_OUT


@njit(cache=True, inline="always")
def _cell(x, z, x_lo, inv):
    """The J-bar cell of a particle at (x, z): from one column (row) of nodes to the next."""
    return int((x - x_lo) * inv) + GHOST, int(z * inv + 0.5) + GHOST


@njit(cache=True)
def jbar(P, G):
    """J_p <- the volume-weighted mean J of the particles of its grid cell (F-bar): the
    cell between two columns and two rows of nodes (the rows at (j + 1/2) dx)."""
    xp, Jp, Vp, acc, geom = P.x, P.J, P.V, G.cells, G.geom
    acc[:] = 0.0
    inv = 1.0 / geom[0]
    x_lo = geom[1]
    for p in range(xp.shape[0]):
        i, j = _cell(xp[p, 0], xp[p, 1], x_lo, inv)
        acc[i, j, 0] += Vp[p] * Jp[p]
        acc[i, j, 1] += Vp[p]
    for p in range(xp.shape[0]):
        i, j = _cell(xp[p, 0], xp[p, 1], x_lo, inv)
        Jp[p] = acc[i, j, 0] / acc[i, j, 1]


@njit(cache=True)
def wall_power(P, G):
    """The power the wall takes out of the paste: its shear stress times its own velocity,
    sigma_xz U_wall, over its length, from the row of points within dx/2 of it (their area
    over dx/2 is the length they cover, and their Kirchhoff stress over J the Cauchy
    stress, so that V J sigma = V_0 tau); zero at a wall at rest without slip.  The
    stress is that of the row at about dx/4 (first order in dx); a W condition does no
    work (W = 0 at every wall the declarations allow).  Under the wall's mean traction
    (conf[7] = 1) each node column's share is scaled as its traction is (_wall_scale of
    G.held of the step)."""
    xp, q, Vp = P.x, P.q, P.V
    geom, conf, last, held = G.geom, G.conf, G.wall, G.held[0]
    if conf[2] != 1:
        return 0.0
    dx, x_lo = geom[0], geom[1]
    periodic, nxper, mean = conf[0], conf[1], conf[7] == 1
    inv = 1.0 / dx
    power = 0.0
    for p in range(xp.shape[0]):
        if xp[p, 1] >= 0.5 * dx:
            continue
        bx, _, _, _, wx, _ = _stencil(xp[p, 0], xp[p, 1], x_lo, inv)
        u = 0.0
        for di in range(3):
            ii = _column(bx + di, periodic, nxper)
            if mean:
                u += wx[di] * last[ii, 0] * _wall_scale(held[ii, 1])
            else:
                u += wx[di] * last[ii, 0]
        sxz = deviatoric_stress(q[p, 0], q[p, 1], q[p, 2])[1]
        power += sxz * u * Vp[p] * 2.0 * inv
    return power


@njit(cache=True)
def advance_plane(P, G, R, t_stop, max_steps):
    """Steps until the time R.clock[0] reaches t_stop (or max_steps) -> (status, steps).

    R.clock = [t, dt of the last step]; R.budget += [work of the body force, plastic
    dissipation, bulk viscosity's dissipation, the wall's], R.budget[4] the largest
    speed of any particle at any step; R.report = [the first unresolved particle, its
    reason] (-1 when resolved).
    """
    xp, vp, Cp, q, Jp, mp, Vp = P.x, P.v, P.C, P.q, P.J, P.m, P.V
    geom = G.geom
    clock, budget, report, released, flags = R.clock, R.budget, R.report, R.released, R.flags
    kind, sched, pars = R.kind, R.sched, R.p
    n = xp.shape[0]
    dx, kappa, zeta_b, cfl = geom[0], geom[2], geom[3], geom[4]
    flags[:] = np.int64(0)
    t = clock[0]
    steps = 0
    while t < t_stop and steps < max_steps:
        c2 = 0.0
        vmax = 0.0
        for p in range(n):
            c2 = max(c2, q[p, 0] + q[p, 1])
            vmax = max(vmax, math.sqrt(vp[p, 0] ** 2 + vp[p, 1] ** 2))
        budget[4] = max(budget[4], vmax)
        dt = cfl * dx / (math.sqrt(kappa + c2) + vmax)
        if t + dt > t_stop:
            dt = t_stop - t
        f = schedule(kind, t + 0.5 * dt, sched)
        gx, gz = body_force(pars)
        gx, gz = f * gx, f * gz
        p2g(P, G, dt)
        grid_update(G, dt, gx, gz, t + 0.5 * dt)
        g2p(P, G, dt, pars, released, flags)
        jbar(P, G)
        work = 0.0
        bulk = 0.0
        plastic = 0.0
        bad = False
        for p in range(n):
            work += mp[p] * (gx * vp[p, 0] + gz * vp[p, 1])
            trL = Cp[p, 0] + Cp[p, 3]
            bulk += zeta_b * trL * trL * Vp[p] * Jp[p]
            plastic += released[p]
            if not (math.isfinite(xp[p, 0]) and math.isfinite(xp[p, 1])
                    and math.isfinite(q[p, 0] + q[p, 1] + q[p, 2])):  # fmt: skip
                bad = True
        t += dt
        steps += 1
        clock[0], clock[1] = t, dt
        if bad:
            return NON_FINITE, steps
        budget[0] += dt * work
        budget[1] += plastic
        budget[2] += dt * bulk
        budget[3] += dt * wall_power(P, G)
        for p in range(n):
            if flags[p] != 0:
                report[0], report[1] = p, flags[p]
                return UNRESOLVED, steps
    return OK, steps
