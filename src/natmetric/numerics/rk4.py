"""Classical RK4 for a homogeneous (0-D) generated kernel: no d/dzeta terms.

A template (see :mod:`natmetric.numerics`): each generated homogeneous module
carries a copy of everything below the marker, compiled against its own
``rates_into``.  Each step uses the parameters p_off + f(t_mid) (p_on - p_off)
with f the problem's schedule, as the column integrator does, and stops
cleanly (a status code, never a NaN) on a non-finite value or a runaway.
"""

from __future__ import annotations

import numpy as np

from natmetric.jit import njit
from natmetric.numerics.kernel_interface import rates_into
from natmetric.numerics.problem import NON_FINITE, OK, RUNAWAY
from natmetric.numerics.schedules import schedule

# --- copied into generated modules below this line ---


@njit(cache=True)
def integrate_ode(q, pr, n_steps, history):
    """n_steps RK4 steps of the fields q in place -> (status, steps done); q is
    copied into history[:, k] every pr.sample_every steps."""
    nf = q.shape[0]
    dt = pr.dt
    dq = np.zeros(nf)  # a homogeneous scene has no gradients
    p = np.zeros(pr.p_on.shape[0])
    stages = np.zeros((5, nf))
    k1, k2, k3, k4, tmp = stages[0], stages[1], stages[2], stages[3], stages[4]
    for n in range(n_steps + 1):
        if n % pr.sample_every == 0:
            history[:, n // pr.sample_every] = q
        if n == n_steps:
            break
        factor = schedule(pr.schedule, (n + 0.5) * dt, pr.sched)
        for k in range(p.shape[0]):
            p[k] = pr.p_off[k] + factor * (pr.p_on[k] - pr.p_off[k])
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
            if abs(q[f]) > pr.limit:
                return RUNAWAY, n + 1
    return OK, n_steps
