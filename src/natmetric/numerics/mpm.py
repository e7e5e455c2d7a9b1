"""The material point method on a 2-D label space: MLS-MPM with APIC transfers.

A template (see :mod:`natmetric.numerics`): each generated 2-D module carries
a copy of everything below the marker, compiled against its own point law
(``point_rates``: the rates of the natural left tensor b at a material point
for a velocity gradient L, from (d7) with K of (r3) and nu(Eps) of (*3)),
its ``deviatoric_stress`` (e6), ``stored_energy`` and ``body_force``.

Particles carry the labels (their positions at t = 0), the position, the
velocity, the affine velocity field C (APIC, Jiang et al. 2015; the
moving-least-squares form of Hu et al. 2018), b, the volume ratio J and the
total deformation gradient F (for the largest strain reached).  A fixed
Cartesian grid of spacing dx, with GHOST nodes beyond each side, carries mass
and momentum during a step:

* P2G: m_i += w m_p; (m v)_i += w (m_p v_p + (m_p C_p - dt V_p (4/dx^2) tau_p)(x_i - x_p))
  with the Kirchhoff stress tau_p = dev(S b_p) + J_p (kappa (J_p - 1) + zeta_b tr C_p) 1:
  the paper's incompressible paste (det g = 1, (k6b)) made weakly compressible by
  a bulk modulus kappa >> S and a bulk viscosity zeta_b that damps the pressure
  waves; each of the two threads scatters into its own grid, summed after;
* grid: v_i = (m v)_i / m_i + dt f(t) G (the schedule's factor f scales the body
  force, the only forcing of a 2-D scene); the rows lie at z = (j + 1/2) dx, so that
  the wall z = 0 lies midway between the first row and the ghost row below it (a wall
  on a row of nodes would hand that row's share of the paste, the weight within dx/2
  of the wall, to the wall directly: the first cell's material points then carry the
  shear stress of z = dx/2 and the paste stops up to half a cell above its yield
  thickness); what the particles put on the ghost rows below the wall is folded onto
  their mirror rows above as the image flow's (mass as it is, a component held by a
  value condition reflected about the wall's value, one with no normal gradient as it
  is), so that the stress divergence at the rows next to the wall sees a stress
  extended across it, not cut off (cut off, the first rows' shear stress is 8-9 %
  high, and stays so as the grid is refined); then the linear condition on U or W and
  its normal derivative, with the ghost rows the odd image about the wall's value: the
  B-spline field then takes the wall's value and slope at z = 0 exactly, whatever the
  rows above hold (W = 0 there keeps the paste off the wall), and its curvature over
  the first cell is the rows' own; the wall's traction on U under a value condition is
  then the first cell's points' shear stress, each weighted by its share of the
  quadrature (the transfers' own: conf[7] = 0), or, with conf[7] = 1, their mean (a
  Shepard normalisation of that quadrature): on each node column the wall's traction,
  which folded is sum wx V tau_xz 4 r (1.5 - r)^2 / dx over the first cell's points (r =
  z/dx + 1/2, wx their B-spline weight on the column), is divided by Q, the same sum of
  wx V J 4 r (1.5 - r)^2 over the cell's area dx^2 (1 on the lattice of points), Q
  floored at 1/2 (at the paste's ends, where it falls to zero with the paste; between
  1/2 and 1 there the mean holds up to half a cell's stress more than the sum), because
  points crowd toward the wall where a front lays its paste on it (Q up to 2 in a
  column) and would hand the wall that much more than the paste's stress, a deposit then
  stopping that much above its yield thickness (the energy budget counts the wall's
  slip dissipation so rescaled, not the work of the rescaling itself); points below the
  wall (z < 0, off the grid's first cell) are not rescaled; the symmetry line x =
  0 (the other half as a mirror image, folded the same way, on a column of nodes) and
  periodicity in x;
* a supply at the upstream end: the node columns upstream of a gate held at the inflow's
  velocity profile (U = u(z), W = 0; the odd image below the wall as any), brought up
  from rest over a ramp time, so that the paste there, a reservoir, is sheared at the
  steady layer's rates and leaves it at its flux; the run takes the reservoir's paste
  away when the supply is cut (natmetric.studies.plane.Inflow);
* G2P: v_p, C_p and x_p from the grid, and the velocity gradient L_p = sum v_i
  grad w_ip of the B-splines (exact for a quadratic velocity field; APIC's C_p is
  not, and gives the two rows of points in a cell shear rates that differ by
  3 u'' dx/16: an odd-even pattern of +-0.5 % in alpha); then the law: b_p by the
  midpoint rule with the isochoric part of L_p frozen over the step,
  renormalised to det b = 1 (the volume change is J's alone), and
  J_p *= det(1 + dt L_p), replaced by its cell's volume-weighted mean (J-bar: no
  particle-scale volumetric noise), the cells spanning from a row (column) of nodes to
  the next: the first spans the wall's ghost row and the first row.  (Cells centred on
  the rows instead leave a pattern of two cells' wavelength in the residual alpha near
  the wall, +-0.007 at 90 cells on the slope's layer.)

The step is dt = cfl dx / (c + max|v|) with c = sqrt(kappa + tr b) the fastest
wave.  A run stops cleanly with a status, never with NaN: non-finite, or
unresolved (where and why in ``report``: J left [1 - j_tol, 1 + j_tol], so
that the paste is no longer nearly incompressible; or a particle left the
grid).  The energy budget integrates the work of the body force, the plastic
dissipation, the bulk viscosity's and the wall's dissipation; what is left of
the balance is the transfers' own numerical dissipation and the work of the image
flow folded in at the wall, which it does not count (so the residual is small but not
of one sign).  The wall's work is the work of its shear stress at its own velocity
(``wall_power``): zero at a wall at rest without slip, the slip's dissipation at a
slipping one.
"""

from __future__ import annotations

import math

import numpy as np

from natmetric.jit import njit, prange
from natmetric.numerics.kernel_interface import (
    body_force,
    deviatoric_stress,
    point_rates,
    stored_energy,
)
from natmetric.numerics.problem import NON_FINITE, OK, UNRESOLVED
from natmetric.numerics.schedules import schedule

# --- copied into generated modules below this line ---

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
