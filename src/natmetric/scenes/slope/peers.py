"""Independent implementations of the slope's Richtmyer scheme: the benchmark's peers.

natmetric's solver runs the *generated* kernel through the generic column
integrator (natmetric.numerics.richtmyer).  To measure what that generality costs, and to
check it, the same problem is solved here five more ways (the first four with the same scheme
on the same grid):

* :func:`hand_integrate`: the slope's (eqs:1D) written by hand into one numba
  loop (one expm1 and one sqrt per point per half step), the speed to match;
* :func:`numpy_integrate`: the scheme vectorized with numpy on the generated
  ``rates_numpy`` (the plain reference);
* :func:`numpy_batch_integrate`: the same vectorized over a batch of cases too,
  which is what a numpy user writes for a sweep;
* :func:`mol_integrate`: the method of lines, the same second-order differences
  in zeta (central inside, one-sided at the ends) integrated in time by scipy's
  ``solve_ivp`` (DOP853), an independent time integrator;
* :func:`pyclaw_integrate`: PyClaw's wave-propagation method (clawpack, the
  ``bench`` extra) on cells, the sources split off: a different scheme a user
  of hyperbolic solvers would pick.

They solve for q[field, node] = (alpha, sigma~, U) with (BC1) U = 0 at
the wall and (BC2) sigma~ = 0 at the surface, the body force for t < t_off and
the yield stress; they only integrate (no observables, no checks).
"""

from __future__ import annotations

import math

import numpy as np

from natmetric.jit import njit


@njit
def _rates(m, d, p):
    """(*a), (*s), (*u) with Eps (Eps) and nu (*3), written by hand: the fields m =
    (alpha, sigma~, U), their d/dzeta d and p = (body force, sigma_Y/S)."""
    a, s, _ = m
    _, ds, du = d
    f, y = p
    em = math.expm1(a)
    e1 = em + 1.0
    eps = em * em / e1 + s * s * e1
    nu = 0.0 if eps <= y * y else 1.0 - y / math.sqrt(eps)
    return -nu * (2.0 * em - eps) / (eps + 2.0), du / e1 - nu * s, f + ds


@njit
def _one_sided(v, side, dz):
    if side == 0:
        return (-3.0 * v[0] + 4.0 * v[1] - v[2]) / (2.0 * dz)
    m = v.shape[0] - 1
    return (3.0 * v[m] - 4.0 * v[m - 1] + v[m - 2]) / (2.0 * dz)


@njit
def hand_integrate(q, dz, dt, n_steps, physics):
    """Richtmyer steps on q in place, exactly the scheme of natmetric.numerics.richtmyer;
    ``physics`` = (body force, sigma_Y/S, the switch-off time)."""
    force, yield_, t_off = physics
    a, s, u = q[0], q[1], q[2]
    nn = a.shape[0]
    ha, hs, hu = np.empty(nn - 1), np.empty(nn - 1), np.empty(nn - 1)
    na, ns, nu_ = np.empty(nn), np.empty(nn), np.empty(nn)
    u[0] = 0.0
    s[nn - 1] = 0.0
    for n in range(n_steps):
        f = force if (n + 0.5) * dt < t_off else 0.0
        for j in range(nn - 1):
            ma, ms, mu = 0.5 * (a[j] + a[j + 1]), 0.5 * (s[j] + s[j + 1]), 0.5 * (u[j] + u[j + 1])
            ra, rs, ru = _rates(
                (ma, ms, mu),
                ((a[j + 1] - a[j]) / dz, (s[j + 1] - s[j]) / dz, (u[j + 1] - u[j]) / dz),
                (f, yield_),
            )  # fmt: skip
            ha[j], hs[j], hu[j] = ma + 0.5 * dt * ra, ms + 0.5 * dt * rs, mu + 0.5 * dt * ru
        for j in range(1, nn - 1):
            ra, rs, ru = _rates(
                (0.5 * (ha[j - 1] + ha[j]), 0.5 * (hs[j - 1] + hs[j]), 0.5 * (hu[j - 1] + hu[j])),
                ((ha[j] - ha[j - 1]) / dz, (hs[j] - hs[j - 1]) / dz, (hu[j] - hu[j - 1]) / dz),
                (f, yield_),
            )  # fmt: skip
            na[j], ns[j], nu_[j] = a[j] + dt * ra, s[j] + dt * rs, u[j] + dt * ru
        for side in range(2):
            j = 0 if side == 0 else nn - 1
            hj = 0 if side == 0 else nn - 2
            sign = 1.0 if side == 0 else -1.0
            ra, rs, ru = _rates(
                (a[j], s[j], u[j]),
                (_one_sided(a, side, dz), _one_sided(s, side, dz), _one_sided(u, side, dz)),
                (f, yield_),
            )  # fmt: skip
            ta, ts, tu = a[j] + 0.5 * dt * ra, s[j] + 0.5 * dt * rs, u[j] + 0.5 * dt * ru
            if side == 0:
                tu = 0.0
            else:
                ts = 0.0
            ra, rs, ru = _rates(
                (0.5 * (ta + ha[hj]), 0.5 * (ts + hs[hj]), 0.5 * (tu + hu[hj])),
                (
                    sign * (ha[hj] - ta) / (0.5 * dz),
                    sign * (hs[hj] - ts) / (0.5 * dz),
                    sign * (hu[hj] - tu) / (0.5 * dz),
                ),
                (f, yield_),
            )  # fmt: skip
            na[j], ns[j], nu_[j] = a[j] + dt * ra, s[j] + dt * rs, u[j] + dt * ru
        nu_[0] = 0.0
        ns[nn - 1] = 0.0
        a[:] = na
        s[:] = ns
        u[:] = nu_
    return q


def _np_one_sided(q: np.ndarray, side: int, dz: float) -> np.ndarray:
    if side == 0:
        return (-3.0 * q[..., 0] + 4.0 * q[..., 1] - q[..., 2]) / (2.0 * dz)
    return (3.0 * q[..., -1] - 4.0 * q[..., -2] + q[..., -3]) / (2.0 * dz)


def numpy_integrate(q, dz, dt, n_steps, physics, rates_numpy=None):
    """The Richtmyer scheme of natmetric.numerics.richtmyer vectorized over the nodes with numpy,
    on the generated ``rates_numpy`` (the reference the compiled kernel must match);
    ``physics`` = (body force, sigma_Y/S, the switch-off time)."""
    force, yield_, t_off = physics
    batch = q[:, None, :].copy()
    numpy_batch_integrate(batch, dz, dt, n_steps, (np.array([force]), np.array([yield_]), t_off),
                          rates_numpy)  # fmt: skip
    q[:] = batch[:, 0, :]
    return q


def numpy_batch_integrate(q, dz, dt, n_steps, physics, rates_numpy=None):
    """:func:`numpy_integrate` vectorized over a batch of cases as well, as a numpy user
    writes a sweep: q[field, case, node] on one grid, ``physics`` = (body force[case],
    sigma_Y/S[case], the switch-off time)."""
    force, yield_, t_off = physics
    force, yield_ = np.asarray(force, dtype=float), np.asarray(yield_, dtype=float)
    if rates_numpy is None:
        from natmetric.generated.slope_kernel import rates_numpy

    def r(m, d, f):
        # m, d: [field, case, node] (interior) or [field, case] (a boundary node)
        shape = (-1,) + (1,) * (m.ndim - 2)
        with np.errstate(divide="ignore", invalid="ignore"):
            out = rates_numpy(*m, *d, f.reshape(shape), yield_.reshape(shape))
        return np.array([np.broadcast_to(v, m.shape[1:]) for v in out])

    q[2, :, 0] = 0.0
    q[1, :, -1] = 0.0
    for n in range(n_steps):
        f = force if (n + 0.5) * dt < t_off else np.zeros_like(force)
        mid = 0.5 * (q[..., 1:] + q[..., :-1])
        half = mid + 0.5 * dt * r(mid, (q[..., 1:] - q[..., :-1]) / dz, f)
        new = q.copy()
        new[..., 1:-1] += dt * r(
            0.5 * (half[..., 1:] + half[..., :-1]), (half[..., 1:] - half[..., :-1]) / dz, f
        )
        for side, hj, sign, fixed in ((0, 0, 1.0, 2), (1, -1, -1.0, 1)):
            j = 0 if side == 0 else -1
            qt = q[..., j] + 0.5 * dt * r(q[..., j], _np_one_sided(q, side, dz), f)
            qt[fixed] = 0.0
            mid_b = 0.5 * (qt + half[..., hj])
            grad_b = sign * (half[..., hj] - qt) / (0.5 * dz)
            new[..., j] = q[..., j] + dt * r(mid_b, grad_b, f)
        new[2, :, 0] = 0.0
        new[1, :, -1] = 0.0
        q[:] = new
    return q


def mol_integrate(q, dz, t_end, physics, rtol, atol=None):
    """The method of lines: second-order differences in zeta (central inside,
    one-sided at the ends, as the scheme's boundary predictor), (BC1)/(BC2) held by
    zero rates, DOP853 in time at tolerance ``rtol``.  Returns (q at t_end, number of
    right-hand-side evaluations); ``physics`` = (body force, sigma_Y/S, switch-off time)."""
    from scipy.integrate import solve_ivp

    force, yield_, t_off = physics

    from natmetric.generated.slope_kernel import rates_numpy

    nf, nn = q.shape
    q = q.copy()
    q[2, 0] = 0.0
    q[1, -1] = 0.0

    def rhs(t, y):
        u = y.reshape(nf, nn)
        d = np.empty_like(u)
        d[:, 1:-1] = (u[:, 2:] - u[:, :-2]) / (2.0 * dz)
        d[:, 0] = _np_one_sided(u, 0, dz)
        d[:, -1] = _np_one_sided(u, 1, dz)
        with np.errstate(divide="ignore", invalid="ignore"):
            out = np.array(rates_numpy(*u, *d, force if t < t_off else 0.0, yield_))
        out[2, 0] = 0.0
        out[1, -1] = 0.0
        return out.ravel()

    sol = solve_ivp(
        rhs, (0.0, t_end), q.ravel(), method="DOP853", rtol=rtol, atol=atol or rtol * 1e-2,
        t_eval=[t_end],
    )  # fmt: skip
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    return sol.y[:, -1].reshape(nf, nn), int(sol.nfev)


def pyclaw_integrate(cells: int, h: float, t_end: float, physics, cfl: float = 0.9):
    """The slope with PyClaw (clawpack, the ``bench`` extra): the wave-propagation
    method of LeVeque on cells, with the source terms split off (Strang).

    The hyperbolic part of (eqs:1D) is linear acoustics in a medium whose modulus
    the state sets: with p = -sigma~ and u = U, p_t + K u_zeta = 0 and u_t + p_zeta = 0,
    K = e^-alpha (so the sound speed and the impedance are e^(-alpha/2), updated
    from alpha before every step) -- clawpack's ``acoustics_variable_1D`` Riemann
    solver with the MC limiter.  The source step integrates the rest of (*a), (*s)
    and (*u) (the relaxation -nu sigma~, d_t alpha and the body force; the generated
    ``rates_numpy`` with the gradients set to 0) by the midpoint rule.  (BC1) U = 0
    is a reflecting wall; (BC2) sigma~ = 0 is a free end (p of the ghost cells the
    negative of the interior's).  Returns (q[field, cell] = (alpha, sigma~, U) at the
    cell centres, steps); ``physics`` = (body force, sigma_Y/S, switch-off time)."""
    from clawpack import pyclaw, riemann

    from natmetric.generated.slope_kernel import rates_numpy

    force, yield_, t_off = physics
    solver = pyclaw.ClawSolver1D(riemann.acoustics_variable_1D)
    solver.limiters = pyclaw.limiters.tvd.MC
    solver.bc_lower[0] = pyclaw.BC.wall  # U = 0 at the wall (BC1)
    solver.bc_upper[0] = pyclaw.BC.custom  # sigma~ = 0 at the free surface (BC2)
    solver.aux_bc_lower[0] = pyclaw.BC.extrap
    solver.aux_bc_upper[0] = pyclaw.BC.extrap

    def free_surface(state, dim, t, qbc, auxbc, num_ghost):
        for k in range(num_ghost):
            qbc[0, -num_ghost + k] = -qbc[0, -num_ghost - 1 - k]
            qbc[1, -num_ghost + k] = qbc[1, -num_ghost - 1 - k]

    solver.user_bc_upper = free_surface
    domain = pyclaw.Domain(pyclaw.Dimension(0.0, h, cells, name="zeta"))
    state = pyclaw.State(domain, 2, 2)
    state.q[:] = 0.0
    alpha = np.zeros(cells)

    def set_medium(solver, state):
        speed = np.exp(-0.5 * alpha)
        state.aux[0, :] = speed  # impedance rho c, rho = 1
        state.aux[1, :] = speed

    def source(solver, state, dt):
        f = force if state.t < t_off else 0.0
        zero = np.zeros(cells)

        def rates(a, s, u):
            with np.errstate(divide="ignore", invalid="ignore"):
                ra, rs, ru = rates_numpy(a, s, u, zero, zero, zero, f, yield_)
            return ra, rs, np.broadcast_to(ru, a.shape)

        a, s, u = alpha, -state.q[0], state.q[1]
        ra, rs, ru = rates(a, s, u)
        ra, rs, ru = rates(a + 0.5 * dt * ra, s + 0.5 * dt * rs, u + 0.5 * dt * ru)
        alpha[:] = a + dt * ra
        state.q[0, :] = -(s + dt * rs)
        state.q[1, :] = u + dt * ru

    set_medium(solver, state)
    solver.before_step = set_medium
    solver.step_source = source
    solver.source_split = 2
    dz = h / cells
    n_steps = max(1, math.ceil(t_end / (cfl * dz) - 1e-9))
    solver.dt_variable = False
    solver.dt_initial = t_end / n_steps
    solver.max_steps = n_steps + 10
    solution = pyclaw.Solution(state, domain)
    solver.setup(solution)
    solver.dt = t_end / n_steps  # setup() resets it
    solver.evolve_to_time(solution, t_end)
    q = np.vstack([alpha, -state.q[0], state.q[1]])
    return q, n_steps
