"""Property tests on numbers (hypothesis): invariance, positivity, K, det along the flow.

The law is the one lambdified from the symbolic layer (natmetric.symbolic.pointwise).
Each property is a small function returning True/False, so the same function
is shown to *reject* a deliberately broken law: delta^ij in place of g^ij in
(d6) fails relabeling invariance, and a wrong K fails det(g_nat g^-1) = 1.
"""

from __future__ import annotations

import numpy as np
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from natmetric.symbolic.constitutive import stress
from natmetric.symbolic.pointwise import law, symbols_for

DIMS = st.sampled_from([1, 2, 3])
SETTINGS = settings(max_examples=60, deadline=None)


def _matrix(draw, n: int, scale: float) -> np.ndarray:
    vals = draw(st.lists(st.floats(-1, 1), min_size=n * n, max_size=n * n))
    return np.eye(n) + scale * np.array(vals).reshape(n, n)


@st.composite
def jacobians(draw, n: int):
    """A Jacobian dr/dxi with det bounded away from 0 (orientation-preserving)."""
    F = _matrix(draw, n, 0.6)
    if np.linalg.det(F) < 0.2:
        F = np.eye(n) + 0.2 * (F - np.eye(n))
    return F


@st.composite
def spd_unit(draw, n: int):
    """A random SPD matrix of determinant 1 (a natural metric g^nat_ij)."""
    B = _matrix(draw, n, 0.8)
    M = B @ B.T + 0.05 * np.eye(n)
    return M / np.linalg.det(M) ** (1 / n)


@st.composite
def relabelings(draw, n: int):
    """Jacobian J = d xi / d xibar of a relabeling: volume-preserving or not."""
    J = _matrix(draw, n, 0.7)
    if abs(np.linalg.det(J)) < 0.2:
        J = np.eye(n) + 0.2 * (J - np.eye(n))
    if draw(st.booleans()):
        J = J / abs(np.linalg.det(J)) ** (1 / n)
    return J


@st.composite
def states(draw):
    n = draw(DIMS)
    F = draw(jacobians(n))
    g = F.T @ F
    # inverse natural metric with det(g_nat g^-1) = 1: A = g_nat^-1, det(A g) = 1
    A = np.linalg.inv(draw(spd_unit(n)))
    A = A / (np.linalg.det(A) * np.linalg.det(g)) ** (1 / n)
    return n, F, A, draw(relabelings(n))


def transform(F: np.ndarray, A: np.ndarray, J: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Label components after xi = phi(xibar): F -> F J, g_nat^ij -> J^-1 A J^-T."""
    Ji = np.linalg.inv(J)
    return F @ J, Ji @ A @ Ji.T


def rel(a, b) -> float:
    a, b = np.asarray(a), np.asarray(b)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


def sigma_invariant(sigma_fn, F, A, J, tol=1e-10) -> bool:
    """Cartesian stress unchanged by the relabeling J."""
    Fb, Ab = transform(F, A, J)
    return rel(sigma_fn(Fb, Ab), sigma_fn(F, A)) < tol


def det_preserved(n, K_fn, F0, A0, W, nu=1.0, t_end=3.0, tol=1e-8) -> bool:
    """Integrate (r1) along the incompressible flow F(t) = expm(t W) F0 (tr W = 0) and
    check det(g_nat g^-1) stays at its initial value 1."""
    L = law(n)

    def F_at(t):
        return expm(t * W) @ F0

    def rhs(t, y):
        A = y.reshape(n, n)
        F = F_at(t)
        F_inv = np.linalg.inv(F)
        g_inv = F_inv @ F_inv.T
        K = K_fn(F, A)
        return (-nu * A + nu * K * g_inv).ravel()

    sol = solve_ivp(
        rhs,
        (0, t_end),
        A0.ravel(),
        rtol=1e-11,
        atol=1e-13,
        dense_output=False,
        t_eval=np.linspace(0, t_end, 7),
    )
    worst = 0.0
    for t, y in zip(sol.t, sol.y.T, strict=True):
        F = F_at(t)
        g = F.T @ F
        A = y.reshape(n, n)
        worst = max(worst, abs(np.linalg.det(np.linalg.inv(A)) / np.linalg.det(g) - 1))
    assert L.n_d == n
    return worst < tol


def broken_sigma(n: int):
    """sigma from (d6) with delta^ij in place of g^ij: P_C = F (p delta + S(delta - A)) F^T."""
    F, A = symbols_for(n)
    P = stress(sp.eye(n), A, 0, 1)
    args = [*F, *(A[i, j] for i in range(n) for j in range(i, n))]
    fn = sp.lambdify(args, F * P * F.T, "numpy")

    def sigma(Fv, Av):
        return np.array(fn(*Fv.ravel(), *(Av[i, j] for i in range(n) for j in range(i, n))))

    return sigma


@SETTINGS
@given(states())
def test_eps_and_sigma_are_relabeling_invariant(state):
    n, F, A, J = state
    L = law(n)
    Fb, Ab = transform(F, A, J)
    assert abs(L.eps(Fb, Ab) - L.eps(F, A)) <= 1e-10 * max(1.0, abs(L.eps(F, A)))
    assert sigma_invariant(L.sigma, F, A, J)
    assert abs(L.K(Fb, Ab) - L.K(F, A)) < 1e-10


@SETTINGS
@given(states())
def test_delta_in_place_of_g_breaks_invariance(state):
    n, F, A, J = state
    assume(not np.allclose(J.T @ J, np.eye(n), atol=1e-2))  # orthogonal: delta^ij survives
    assert not sigma_invariant(broken_sigma(n), F, A, J)


@SETTINGS
@given(states())
def test_eps_is_nonnegative_and_zero_exactly_at_g_nat_equal_g(state):
    n, F, A, _ = state
    L = law(n)
    g = F.T @ F
    eps = L.eps(F, A)
    assert eps >= -1e-12
    mismatch = np.max(np.abs(g @ A - np.eye(n)))
    if mismatch > 1e-3:
        assert eps > 0
    assert abs(L.eps(F, np.linalg.inv(g))) < 1e-11


@SETTINGS
@given(states())
def test_K_is_one_when_g_nat_equals_g(state):
    n, F, _, _ = state
    L = law(n)
    assert abs(L.K(F, np.linalg.inv(F.T @ F)) - 1) < 1e-12
    assert np.max(np.abs(L.rate(F, np.linalg.inv(F.T @ F), nu=2.0))) < 1e-11


@st.composite
def flows(draw):
    n = draw(st.sampled_from([2, 3]))
    F0 = draw(jacobians(n))
    W = _matrix(draw, n, 0.5) - np.eye(n)
    W -= np.trace(W) / n * np.eye(n)  # incompressible: det F(t) = det F0
    g0 = F0.T @ F0
    A0 = np.linalg.inv(draw(spd_unit(n)))
    A0 = A0 / (np.linalg.det(A0) * np.linalg.det(g0)) ** (1 / n)
    return n, F0, A0, W


@settings(max_examples=15, deadline=None)
@given(flows())
def test_det_g_nat_over_g_stays_one_along_the_relaxation_flow(flow):
    n, F0, A0, W = flow
    assert det_preserved(n, law(n).K, F0, A0, W)


@settings(max_examples=15, deadline=None)
@given(flows())
def test_a_wrong_K_lets_the_determinant_drift(flow):
    n, F0, A0, W = flow
    # K = 1 relaxes toward g^ij without the volume correction: det drifts unless the
    # state already sits at g_nat = g.
    assume(np.max(np.abs(F0.T @ F0 @ A0 - np.eye(n))) >= 0.05)  # not already at rest
    assert not det_preserved(n, lambda F, A: 1.0, F0, A0, W)
    if n == 3:  # the other contraction equals (r3) in 2-D but not in 3-D

        def other(F, A):
            return n / np.trace(F.T @ F @ A)

        assert not det_preserved(n, other, F0, A0, W, tol=1e-6)
