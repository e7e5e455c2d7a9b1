"""Two-step Lax-Wendroff (Richtmyer) for a column of fields q(zeta, t) on 0 <= zeta <= H.

The scheme works on any generated kernel ``rates_into(q, dq, p, out)`` giving
d_t q as a function of q and d q / d zeta (the generated modules in
natmetric.generated); it never sees the equations themselves.  On nodes
zeta_j = j dz, j = 0..N:

* half step, at midpoints j + 1/2 (j = 0..N-1):
  q_{j+1/2} = (q_j + q_{j+1})/2 + dt/2 R((q_j + q_{j+1})/2, (q_{j+1} - q_j)/dz);
* full step, interior nodes: q_j <- q_j + dt R((q_{j-1/2} + q_{j+1/2})/2,
  (q_{j+1/2} - q_{j-1/2})/dz).

Boundary nodes (the documented treatment): the half-cell next to each end is
used in place of the missing midpoint.  A predictor
q~_b = q_b + dt/2 R(q_b, D q_b) with the second-order one-sided difference D,
then q_b <- q_b + dt R((q~_b + q_{b+-1/2})/2, +-(q_{b+-1/2} - q~_b)/(dz/2)).
Dirichlet conditions (for the slope: U = 0 at zeta = 0 (BC1), sigma~ = 0 at
zeta = H (BC2)) are imposed on the predictor and after every step; the other
fields at the ends follow from the kernel.  Tested by the steady state (z1),
(z3) and by resolution convergence.

Stops cleanly, never returning NaN: a non-finite value, a field beyond
``limit`` (runaway) or a local Courant number above 1 ends the run with a
status code (checked every CHECK_EVERY steps and at the end).  A run can be
continued: ``n0`` is the number of steps already done, so that the forcing
schedule sees the right time (the sweep integrates in chunks and stops a case
once its observables have settled).
"""

from __future__ import annotations

import math

import numpy as np

from natmetric.jit import njit

OK, NON_FINITE, RUNAWAY, CFL_EXCEEDED = 0, 1, 2, 3
STATUS = {OK: "ok", NON_FINITE: "non-finite", RUNAWAY: "runaway", CFL_EXCEEDED: "cfl-exceeded"}

#: Richtmyer's scheme is stable for Courant numbers up to 1.
CFL_LIMIT = 1.0
#: Steps between the checks for non-finite values, runaway and the Courant number
#: (each costs as much as a third of a step; an instability or a NaN that starts
#: between two checks is caught at the next, a few steps later, before any output).
CHECK_EVERY = 8


@njit
def step_schedule(t, s):
    """Forcing on (factor 1) for t < s[0], off (0) after: the slope's switch-off at T*."""
    return 1.0 if t < s[0] else 0.0


@njit
def sine_schedule(t, s):
    """sin(s[1] t) for t < s[0], 0 after: a layer shaken at angular frequency s[1]."""
    return math.sin(s[1] * t) if t < s[0] else 0.0


def make_integrator(rates_into, wave_speed, budget_into, schedule=step_schedule, interior=None):
    """Compile an integrator for one generated kernel.

    ``wave_speed(q, p)`` is the largest characteristic speed at a node (for the
    Courant check); ``budget_into(q, p, out)`` gives energy densities at a
    node; ``schedule(t, s)`` is the forcing factor f(t): each step uses the
    parameters p_off + f(t_mid) (p_on - p_off) at its midpoint time;
    ``interior(q, half, new, dz, dt, p)``, the generated modules' unrolled
    midpoint and interior stages (without it, a loop over the fields calling
    ``rates_into`` does the same, about half as fast).  Returns
    ``integrate(q, dz, dt, n0, n_steps, p_on, p_off, s,
    lo_field, lo_value, hi_field, hi_value, sample_every, watch, history,
    snap_steps, snaps, limit, kinds, budget) -> (status, steps_done)``, which
    updates ``q[field, node]`` in place, records the max over nodes of field
    ``watch`` in ``history[0]`` and its value at node 0 in ``history[1]`` (and, if
    history has more rows, field f at the last node in ``history[2 + f]``) at
    every step that is a multiple of ``sample_every`` (column step // sample_every),
    copies q into ``snaps[k]`` at step ``snap_steps[k]`` and updates ``budget``: the depth
    integral (trapezoid) of each density, integrated in time (trapezoid) and
    added where ``kinds`` is 1 ("rate"), taken at the last step where it is 0
    ("state"); an empty ``budget`` skips the energy densities.  Steps count
    from n0 (sample and snapshot steps too): the forcing at step n is taken at
    time (n0 + n + 1/2) dt.
    """

    @njit
    def depth_integrals(q, p, dz, out, tmp):
        nb = out.shape[0]
        for b in range(nb):
            out[b] = 0.0
        nn = q.shape[1]
        for j in range(nn):
            budget_into(q[:, j], p, tmp)
            w = 0.5 if j == 0 or j == nn - 1 else 1.0
            for b in range(nb):
                out[b] += w * dz * tmp[b]

    @njit
    def one_sided(q, j, side, dz, out):
        nf = q.shape[0]
        for f in range(nf):
            if side == 0:
                out[f] = (-3.0 * q[f, 0] + 4.0 * q[f, 1] - q[f, 2]) / (2.0 * dz)
            else:
                out[f] = (3.0 * q[f, j] - 4.0 * q[f, j - 1] + q[f, j - 2]) / (2.0 * dz)

    @njit
    def generic_interior(q, half, new, dz, dt, p):
        nf, nn = q.shape
        mid, dq, r = np.empty(nf), np.empty(nf), np.empty(nf)
        for j in range(nn - 1):  # half step at midpoints
            for f in range(nf):
                mid[f] = 0.5 * (q[f, j] + q[f, j + 1])
                dq[f] = (q[f, j + 1] - q[f, j]) / dz
            rates_into(mid, dq, p, r)
            for f in range(nf):
                half[f, j] = mid[f] + 0.5 * dt * r[f]
        for j in range(1, nn - 1):  # full step, interior
            for f in range(nf):
                mid[f] = 0.5 * (half[f, j - 1] + half[f, j])
                dq[f] = (half[f, j] - half[f, j - 1]) / dz
            rates_into(mid, dq, p, r)
            for f in range(nf):
                new[f, j] = q[f, j] + dt * r[f]

    stages = interior if interior is not None else generic_interior

    @njit
    def step(q, half, new, dz, dt, p, lo_field, lo_value, hi_field, hi_value, buf):
        nf, nn = q.shape
        mid, dq, r, qt = buf[0], buf[1], buf[2], buf[3]
        stages(q, half, new, dz, dt, p)
        for side in range(2):  # boundary nodes on half cells
            j = 0 if side == 0 else nn - 1
            for f in range(nf):
                mid[f] = q[f, j]
            one_sided(q, j, side, dz, dq)
            rates_into(mid, dq, p, r)
            for f in range(nf):
                qt[f] = q[f, j] + 0.5 * dt * r[f]
            if side == 0:
                qt[lo_field] = lo_value
            else:
                qt[hi_field] = hi_value
            hj = 0 if side == 0 else nn - 2
            sign = 1.0 if side == 0 else -1.0
            for f in range(nf):
                mid[f] = 0.5 * (qt[f] + half[f, hj])
                dq[f] = sign * (half[f, hj] - qt[f]) / (0.5 * dz)
            rates_into(mid, dq, p, r)
            for f in range(nf):
                new[f, j] = q[f, j] + dt * r[f]
        new[lo_field, 0] = lo_value
        new[hi_field, nn - 1] = hi_value
        for f in range(nf):
            for j in range(nn):
                q[f, j] = new[f, j]

    @njit
    def integrate(
        q,
        dz,
        dt,
        n0,
        n_steps,
        p_on,
        p_off,
        sched,
        lo_field,
        lo_value,
        hi_field,
        hi_value,
        sample_every,
        watch,
        history,
        snap_steps,
        snaps,
        limit,
        kinds,
        budget,
    ):
        nf, nn = q.shape
        nb = budget.shape[0]
        before = np.zeros(nb)
        after = np.zeros(nb)
        tmp = np.zeros(nb)
        half = np.zeros((nf, nn - 1))
        new = np.zeros((nf, nn))
        buf = np.zeros((4, nf))
        p = np.zeros(p_on.shape[0])
        p_prev = np.full(p_on.shape[0], np.nan)
        q[lo_field, 0] = lo_value
        q[hi_field, nn - 1] = hi_value
        for n in range(n_steps + 1):
            if n % CHECK_EVERY == 0 or n == n_steps:
                for f in range(nf):
                    for j in range(nn):
                        v = q[f, j]
                        if not np.isfinite(v):
                            return NON_FINITE, n
                        if abs(v) > limit:
                            return RUNAWAY, n
            for k in range(snap_steps.shape[0]):
                if snap_steps[k] == n0 + n:
                    snaps[k, :, :] = q
            if (n0 + n) % sample_every == 0:
                i = (n0 + n) // sample_every
                m = q[watch, 0]
                for j in range(1, nn):
                    m = max(m, q[watch, j])
                history[0, i] = m
                history[1, i] = q[watch, 0]
                for f in range(history.shape[0] - 2):
                    history[2 + f, i] = q[f, nn - 1]
            if n == n_steps:
                break
            if n % CHECK_EVERY == 0:
                courant = 0.0
                for j in range(nn):
                    courant = max(courant, wave_speed(q[:, j], p_on) * dt / dz)
                if courant > CFL_LIMIT:
                    return CFL_EXCEEDED, n
            factor = schedule((n0 + n + 0.5) * dt, sched)
            changed = False
            for k in range(p.shape[0]):
                p[k] = p_off[k] + factor * (p_on[k] - p_off[k])
                changed = changed or p[k] != p_prev[k]
                p_prev[k] = p[k]
            if nb:
                if changed:  # densities depend on p: recompute when it changes
                    depth_integrals(q, p, dz, before, tmp)
                else:  # otherwise the previous step's "after" is this step's "before"
                    for b in range(nb):
                        before[b] = after[b]
            step(q, half, new, dz, dt, p, lo_field, lo_value, hi_field, hi_value, buf)
            if nb:
                depth_integrals(q, p, dz, after, tmp)
                for b in range(nb):
                    if kinds[b] == 1:
                        budget[b] += 0.5 * dt * (before[b] + after[b])
                    else:
                        budget[b] = after[b]
        return OK, n_steps

    return integrate


def make_ode_integrator(rates_into, schedule=step_schedule):
    """Compile a classical RK4 integrator for a 0-D generated kernel (no d/dzeta terms).

    Returns ``integrate_ode(q, dt, n_steps, p_on, p_off, sched, sample_every,
    history, limit) -> (status, steps_done)``: each step uses the parameters
    p_off + f(t_mid) (p_on - p_off) with f = ``schedule(t, sched)``, as the
    column integrator; q (fields) is updated in place and copied into
    ``history[:, k]`` every ``sample_every`` steps; the same clean stops.
    """

    @njit
    def integrate_ode(q, dt, n_steps, p_on, p_off, sched, sample_every, history, limit):
        nf = q.shape[0]
        dq = np.zeros(nf)  # a homogeneous scene has no gradients
        p = np.zeros(p_on.shape[0])
        stages = np.zeros((5, nf))
        k1, k2, k3, k4, tmp = stages[0], stages[1], stages[2], stages[3], stages[4]
        for n in range(n_steps + 1):
            if n % sample_every == 0:
                history[:, n // sample_every] = q
            if n == n_steps:
                break
            factor = schedule((n + 0.5) * dt, sched)
            for k in range(p.shape[0]):
                p[k] = p_off[k] + factor * (p_on[k] - p_off[k])
            rates_into(q, dq, p, k1)
            for f in range(nf):
                tmp[f] = q[f] + 0.5 * dt * k1[f]
            rates_into(tmp, dq, p, k2)
            for f in range(nf):
                tmp[f] = q[f] + 0.5 * dt * k2[f]
            rates_into(tmp, dq, p, k3)
            for f in range(nf):
                tmp[f] = q[f] + dt * k3[f]
            rates_into(tmp, dq, p, k4)
            for f in range(nf):
                q[f] += dt * (k1[f] + 2.0 * k2[f] + 2.0 * k3[f] + k4[f]) / 6.0
                if not np.isfinite(q[f]):
                    return NON_FINITE, n + 1
                if abs(q[f]) > limit:
                    return RUNAWAY, n + 1
        return OK, n_steps

    return integrate_ode
