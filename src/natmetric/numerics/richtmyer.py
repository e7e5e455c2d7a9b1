"""Two-step Lax-Wendroff (Richtmyer) for a column of fields q(zeta, t) on 0 <= zeta <= H.

A template (see :mod:`natmetric.numerics`): each generated column module
carries a copy of everything below the marker, compiled against its own
``rates_into``, ``interior``, ``wave_speed`` and ``budget_into``; the scheme
never sees the equations themselves.  On nodes zeta_j = j dz, j = 0..N:

* half step, at midpoints j + 1/2 (j = 0..N-1):
  q_{j+1/2} = (q_j + q_{j+1})/2 + dt/2 R((q_j + q_{j+1})/2, (q_{j+1} - q_j)/dz);
* full step, interior nodes: q_j <- q_j + dt R((q_{j-1/2} + q_{j+1/2})/2,
  (q_{j+1/2} - q_{j-1/2})/dz).

Boundary nodes (the documented treatment): the half-cell next to each end is
used in place of the missing midpoint.  A predictor
q~_b = q_b + dt/2 R(q_b, D q_b) with the second-order one-sided difference D,
then q_b <- q_b + dt R((q~_b + q_{b+-1/2})/2, +-(q_{b+-1/2} - q~_b)/(dz/2)).
The boundary conditions, the generated ``apply_boundary(q, side, p)`` (for the
slope: U = 0 at zeta = 0 (BC1), sigma~ = 0 at zeta = H (BC2); any field given
by the others, such as a slip law), are imposed on the predictor and after
every step; the other fields at the ends follow from the kernel.  Tested by the steady state (z1),
(z3) and by resolution convergence.

Stops cleanly, never returning NaN: a non-finite value, a field beyond the
problem's ``limit`` (runaway) or a local Courant number above 1 ends the run
with a status code (natmetric.numerics.problem; checked every CHECK_EVERY
steps and at the end).  A run can be continued: ``n0`` is the number of steps
already done, so that the forcing schedule sees the right time (a sweep
integrates in chunks and stops a case once its observables have settled).
"""

from __future__ import annotations

import numpy as np

from natmetric.jit import njit
from natmetric.numerics.kernel_interface import (
    apply_boundary,
    budget_into,
    interior,
    rates_into,
    wave_speed,
)
from natmetric.numerics.problem import (
    CFL_EXCEEDED,
    CFL_LIMIT,
    CHECK_EVERY,
    NON_FINITE,
    OK,
    RUNAWAY,
)
from natmetric.numerics.schedules import schedule

# --- copied into generated modules below this line ---


@njit(cache=True)
def depth_integrals(q, p, dz, out, tmp):
    """The trapezoid depth integral of each energy density."""
    nb = out.shape[0]
    for b in range(nb):
        out[b] = 0.0
    nn = q.shape[1]
    for j in range(nn):
        budget_into(q[:, j], p, tmp)
        w = 0.5 if j == 0 or j == nn - 1 else 1.0
        for b in range(nb):
            out[b] += w * dz * tmp[b]


@njit(cache=True)
def one_sided(q, j, side, dz, out):
    """Second-order one-sided d/dzeta at the bottom (side 0) or top node j."""
    nf = q.shape[0]
    for f in range(nf):
        if side == 0:
            out[f] = (-3.0 * q[f, 0] + 4.0 * q[f, 1] - q[f, 2]) / (2.0 * dz)
        else:
            out[f] = (3.0 * q[f, j] - 4.0 * q[f, j - 1] + q[f, j - 2]) / (2.0 * dz)


@njit(cache=True)
def richtmyer_step(q, new, work, pr, p):
    """One step from q into new: interior stages, boundary half cells, Dirichlet values."""
    half, buf = work
    nf, nn = q.shape
    dz, dt = pr.dz, pr.dt
    mid, dq, r, qt = buf[0], buf[1], buf[2], buf[3]
    interior(q, half, new, dz, dt, p)
    for side in range(2):  # boundary nodes on half cells
        j = 0 if side == 0 else nn - 1
        for f in range(nf):
            mid[f] = q[f, j]
        one_sided(q, j, side, dz, dq)
        rates_into(mid, dq, p, r)
        for f in range(nf):
            qt[f] = q[f, j] + 0.5 * dt * r[f]
        apply_boundary(qt, side, p)
        hj = 0 if side == 0 else nn - 2
        sign = 1.0 if side == 0 else -1.0
        for f in range(nf):
            mid[f] = 0.5 * (qt[f] + half[f, hj])
            dq[f] = sign * (half[f, hj] - qt[f]) / (0.5 * dz)
        rates_into(mid, dq, p, r)
        for f in range(nf):
            new[f, j] = q[f, j] + dt * r[f]
    apply_boundary(new[:, 0], 0, p)
    apply_boundary(new[:, nn - 1], 1, p)


@njit(cache=True)
def column_check(q, limit):
    """OK, or the status of the first non-finite or runaway value in q[field, node]."""
    nf, nn = q.shape
    for f in range(nf):
        for j in range(nn):
            v = q[f, j]
            if not np.isfinite(v):
                return NON_FINITE
            if abs(v) > limit:
                return RUNAWAY
    return OK


@njit(cache=True)
def column_record(q, n, rec):
    """Snapshots and samples due at step n (counted from the start of the run)."""
    nn = q.shape[1]
    for k in range(rec.snap_steps.shape[0]):
        if rec.snap_steps[k] == n:
            rec.snaps[k, :, :] = q
    if n % rec.sample_every == 0:
        i = n // rec.sample_every
        history, watch = rec.history, rec.watch
        m = q[watch, 0]
        for j in range(1, nn):
            m = max(m, q[watch, j])
        history[0, i] = m
        history[1, i] = q[watch, 0]
        for f in range(history.shape[0] - 2):
            history[2 + f, i] = q[f, nn - 1]


@njit(cache=True)
def next_record(n, rec):
    """The first step after n at which column_record has something to do."""
    nxt = (n // rec.sample_every + 1) * rec.sample_every
    for k in range(rec.snap_steps.shape[0]):
        if n < rec.snap_steps[k] < nxt:
            nxt = rec.snap_steps[k]
    return nxt


@njit(cache=True)
def integrate_column(q, pr, n0, n_steps, rec):
    """Steps n0 .. n0 + n_steps of q[field, node] in place -> (status, steps done).

    The forcing at step n is taken at time (n0 + n + 1/2) dt; samples and
    snapshots count steps from n0 = 0 (see ColumnProblem and ColumnRecord)."""
    spare = np.empty_like(q)
    status, done, flipped = _steps(q, spare, pr, n0, n_steps, rec)
    if flipped:  # the last step wrote into the spare buffer
        q[:, :] = spare
    return status, done


@njit(cache=True)
def _steps(q, spare, pr, n0, n_steps, rec):
    """integrate_column's loop, stepping between q and spare without copying; returns
    (status, steps done, whether the result is in spare)."""
    nf, nn = q.shape
    budget, kinds = rec.budget, rec.kinds
    nb = budget.shape[0]
    before = np.zeros(nb)
    after = np.zeros(nb)
    tmp = np.zeros(nb)
    work = (np.zeros((nf, nn - 1)), np.zeros((4, nf)))
    p_on, p_off, dz, dt = pr.p_on, pr.p_off, pr.dz, pr.dt
    p = np.zeros(p_on.shape[0])
    p_prev = np.full(p_on.shape[0], np.nan)
    apply_boundary(q[:, 0], 0, p_on)
    apply_boundary(q[:, nn - 1], 1, p_on)
    cur, nxt, flipped = q, spare, False
    due = n0  # the next step column_record has work at
    for n in range(n_steps + 1):
        if n % CHECK_EVERY == 0 or n == n_steps:
            status = column_check(cur, pr.limit)
            if status != OK:
                return status, n, flipped
        if n0 + n == due:
            column_record(cur, due, rec)
            due = next_record(due, rec)
        if n == n_steps:
            break
        if n % CHECK_EVERY == 0:
            courant = 0.0
            for j in range(nn):
                courant = max(courant, wave_speed(cur[:, j], p_on) * dt / dz)
            if courant > CFL_LIMIT:
                return CFL_EXCEEDED, n, flipped
        factor = schedule(pr.schedule, (n0 + n + 0.5) * dt, pr.sched)
        changed = False
        for k in range(p.shape[0]):
            p[k] = p_off[k] + factor * (p_on[k] - p_off[k])
            changed = changed or p[k] != p_prev[k]
            p_prev[k] = p[k]
        if nb:
            if changed:  # densities depend on p: recompute when it changes
                depth_integrals(cur, p, dz, before, tmp)
            else:  # otherwise the previous step's "after" is this step's "before"
                for b in range(nb):
                    before[b] = after[b]
        richtmyer_step(cur, nxt, work, pr, p)
        cur, nxt, flipped = nxt, cur, not flipped
        if nb:
            depth_integrals(cur, p, dz, after, tmp)
            for b in range(nb):
                if kinds[b] == 1:
                    budget[b] += 0.5 * dt * (before[b] + after[b])
                else:
                    budget[b] = after[b]
    return OK, n_steps, flipped
