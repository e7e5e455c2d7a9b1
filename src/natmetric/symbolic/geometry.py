"""Geometry of a Lagrangian map r(xi, t), following Appendix A of the paper.

A :class:`LagrangianMap` takes the Cartesian components of r as sympy
expressions (explicit, or undefined functions of the labels and t) and gives
the local basis d_i r, the metric g_ij (k5), its inverse g^ij, the dual basis
grad xi^i (dual), contravariant/covariant components, Christoffel symbols
(from grad xi^k . d_i d_j r and from the metric), covariant derivatives of
vectors and contravariant 2-tensors, the divergence nabla_j P^ij, the
acceleration (acceleration) and Cartesian forms of tensors.

Inverses are adjugate / determinant: ``Matrix.inv()`` takes minutes on a
generic 3-D map, the adjugate milliseconds.  Nothing here simplifies: the
caller decides what to simplify (see :mod:`natmetric.symbolic.algebra`).
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from functools import cached_property

import sympy as sp

from natmetric.errors import LabelCountError, SingularMapError
from natmetric.symbolic.algebra import adjugate_plain, det_plain, jet_symbols, random_point
from natmetric.symbolic.safe_input import reject_strings

#: Label names by n_d, as in the paper: (xi, eta, zeta); in 2-D eta is omitted.
LABEL_NAMES = {1: ("xi",), 2: ("xi", "zeta"), 3: ("xi", "eta", "zeta")}
#: Cartesian names by n_d; in 2-D the motion is in the (x, z) plane.
CARTESIAN_NAMES = {1: ("x",), 2: ("x", "z"), 3: ("x", "y", "z")}

T = sp.Symbol("t", real=True)


def label_symbols(n_d: int) -> tuple[sp.Symbol, ...]:
    """The paper's label symbols for dimension ``n_d`` (1, 2 or 3)."""
    check_dimension(n_d)
    return tuple(sp.Symbol(s, real=True) for s in LABEL_NAMES[n_d])


def check_dimension(n_d: int) -> None:
    """Raise :class:`LabelCountError` unless ``n_d`` is the integer 1, 2 or 3."""
    if isinstance(n_d, bool) or not isinstance(n_d, int) or n_d not in (1, 2, 3):
        raise LabelCountError(f"n_d must be 1, 2 or 3, got {n_d!r}")


def generic_map(n_d: int, time: bool = True) -> LagrangianMap:
    """A generic map: r's components are undefined functions x(xi, ..., t)."""
    labels = label_symbols(n_d)
    args = (*labels, T) if time else labels
    r = [sp.Function(name)(*args) for name in CARTESIAN_NAMES[n_d]]
    return LagrangianMap(r, labels, T if time else None)


class LagrangianMap:
    """A configuration r(xi, t) of an n_d-dimensional continuum (k1).

    Parameters
    ----------
    r:
        Cartesian components of r, one per dimension.
    labels:
        The label variables xi^i; their number is n_d and must equal ``len(r)``
        (the embedding space has the labels' dimension, so that the dual basis
        is complete, (complete)).
    t:
        The time symbol, or None for a static configuration.
    """

    def __init__(
        self,
        r: Sequence[sp.Expr] | sp.MatrixBase,
        labels: Sequence[sp.Symbol],
        t: sp.Symbol | None = T,
    ) -> None:
        reject_strings(r if not isinstance(r, sp.MatrixBase) else [], "the map r(xi, t)")
        reject_strings(list(labels), "the labels")
        not_symbols = [x for x in labels if not isinstance(x, sp.Symbol)]
        if not_symbols:
            raise LabelCountError(
                f"labels must be sympy Symbols (e.g. sympy.symbols('xi zeta', real=True)), "
                f"got {not_symbols}"
            )
        self.labels = tuple(labels)
        self.n_d = len(self.labels)
        if self.n_d not in (1, 2, 3):
            raise LabelCountError(f"a map needs 1, 2 or 3 labels, got {self.n_d}")
        if len(set(self.labels)) != self.n_d:
            raise LabelCountError(f"labels must be distinct, got {self.labels}")
        self.r = sp.Matrix(list(r))
        if self.r.shape != (self.n_d, 1):
            raise LabelCountError(
                f"the map has {len(self.r)} Cartesian components but {self.n_d} labels: "
                f"natmetric needs n_d = number of labels = number of components"
            )
        self.t = t
        #: Jacobian: column i is the local basis vector d_i r.
        self.F = self.r.jacobian(self.labels)
        self.jacobian_det = det_plain(self.F)
        _require_nonsingular(self.jacobian_det, self.labels)

    # --- bases and metric ---------------------------------------------------
    @cached_property
    def basis(self) -> list[sp.Matrix]:
        """Local basis d_i r as Cartesian column vectors."""
        return [self.F[:, i] for i in range(self.n_d)]

    @cached_property
    def F_inv(self) -> sp.Matrix:
        """Inverse Jacobian (adjugate / det); row k is grad xi^k."""
        return adjugate_plain(self.F) / self.jacobian_det

    @cached_property
    def dual_basis(self) -> list[sp.Matrix]:
        """Dual basis grad xi^i as Cartesian column vectors, (dual)."""
        return [self.F_inv[i, :].T for i in range(self.n_d)]

    @cached_property
    def metric(self) -> sp.Matrix:
        """Euclidean metric g_ij = d_i r . d_j r, (k5)."""
        return self.F.T * self.F

    @cached_property
    def metric_det(self) -> sp.Expr:
        """det g = (det of the Jacobian)^2; depends on the labels (k6b)."""
        return self.jacobian_det**2

    @cached_property
    def inverse_metric(self) -> sp.Matrix:
        """g^ij, the contravariant components of the unit tensor (k7)."""
        return self.F_inv * self.F_inv.T

    # --- components ------------------------------------------------------------
    def contravariant(self, f: sp.MatrixBase) -> sp.Matrix:
        """f^i = f . grad xi^i of a Cartesian vector, (get-comp-contravariant)."""
        return self.F_inv * sp.Matrix(f)

    def covariant(self, f: sp.MatrixBase) -> sp.Matrix:
        """f_i = d_i r . f of a Cartesian vector."""
        return self.F.T * sp.Matrix(f)

    def to_cartesian(self, tensor: sp.MatrixBase, kind: str = "contravariant") -> sp.Matrix:
        """Cartesian matrix of a 2-tensor from its label components.

        ``kind="contravariant"``: T = T^ij d_i r (x) d_j r; ``"covariant"``:
        T = T_ij grad xi^i (x) grad xi^j.
        """
        m = sp.Matrix(tensor)
        if kind == "contravariant":
            return self.F * m * self.F.T
        if kind == "covariant":
            return self.F_inv.T * m * self.F_inv
        raise ValueError(f"kind must be 'contravariant' or 'covariant', got {kind!r}")

    def from_cartesian(self, tensor: sp.MatrixBase) -> sp.Matrix:
        """Contravariant label components T^ij of a Cartesian 2-tensor."""
        return self.F_inv * sp.Matrix(tensor) * self.F_inv.T

    def vector_from_contravariant(self, f: sp.MatrixBase) -> sp.Matrix:
        """Cartesian vector f^i d_i r, (contravariant)."""
        return self.F * sp.Matrix(f)

    # --- connection -----------------------------------------------------------
    @cached_property
    def christoffel(self) -> list[sp.Matrix]:
        """Gamma^k_ij = grad xi^k . d_i d_j r; entry [k][i, j]."""
        n = self.n_d
        second = [[self.r.diff(self.labels[i], self.labels[j]) for j in range(n)] for i in range(n)]
        return [
            sp.Matrix(n, n, lambda i, j, k=k: (self.F_inv[k, :] * second[i][j])[0])
            for k in range(n)
        ]

    @cached_property
    def christoffel_from_metric(self) -> list[sp.Matrix]:
        """Levi-Civita connection 1/2 g^kl (d_i g_jl + d_j g_il - d_l g_ij)."""
        n, g, gi, x = self.n_d, self.metric, self.inverse_metric, self.labels
        dg = [g.diff(x[m]) for m in range(n)]  # dg[m][i, j] = d_m g_ij
        lower = [
            sp.Matrix(n, n, lambda i, j, el=el: (dg[i][j, el] + dg[j][i, el] - dg[el][i, j]) / 2)
            for el in range(n)
        ]
        return [
            sp.Matrix(n, n, lambda i, j, k=k: sum(gi[k, el] * lower[el][i, j] for el in range(n)))
            for k in range(n)
        ]

    def covariant_derivative_vector(self, f: sp.MatrixBase) -> sp.Matrix:
        """nabla_j f^i = d_j f^i + Gamma^i_jk f^k; entry [i, j], (covariant-derivative)."""
        n, G, f = self.n_d, self.christoffel, sp.Matrix(f)
        return sp.Matrix(
            n, n, lambda i, j: f[i].diff(self.labels[j]) + sum(G[i][j, k] * f[k] for k in range(n))
        )

    def covariant_derivative_covector(self, f: sp.MatrixBase) -> sp.Matrix:
        """nabla_i f_j = d_i f_j - Gamma^k_ij f_k; entry [i, j]."""
        n, G, f = self.n_d, self.christoffel, sp.Matrix(f)
        return sp.Matrix(
            n, n, lambda i, j: f[j].diff(self.labels[i]) - sum(G[k][i, j] * f[k] for k in range(n))
        )

    def covariant_derivative_tensor(self, P: sp.MatrixBase) -> list[sp.Matrix]:
        """nabla_k P^ij = d_k P^ij + Gamma^i_kl P^lj + Gamma^j_kl P^il; entry [k][i, j]."""
        n, G, P = self.n_d, self.christoffel, sp.Matrix(P)
        return [
            sp.Matrix(
                n,
                n,
                lambda i, j, k=k: (
                    P[i, j].diff(self.labels[k])
                    + sum(G[i][k, el] * P[el, j] + G[j][k, el] * P[i, el] for el in range(n))
                ),
            )
            for k in range(n)
        ]

    def divergence(self, P: sp.MatrixBase) -> sp.Matrix:
        """Contravariant components nabla_j P^ij of div P."""
        n, DP = self.n_d, self.covariant_derivative_tensor(P)
        return sp.Matrix(n, 1, lambda i, _: sum(DP[j][i, j] for j in range(n)))

    def divergence_cartesian(self, P: sp.MatrixBase) -> sp.Matrix:
        """Cartesian div P = (grad xi^k) . d_k (P^ij d_i r (x) d_j r), via the embedding."""
        PC = self.to_cartesian(P)
        out = sp.zeros(self.n_d, 1)
        for k in range(self.n_d):
            out += PC.diff(self.labels[k]).T * self.dual_basis[k]
        return out

    # --- kinematics -------------------------------------------------------------
    def _require_time(self) -> sp.Symbol:
        if self.t is None:
            raise ValueError("this map has no time variable")
        return self.t

    @cached_property
    def velocity(self) -> sp.Matrix:
        """Cartesian velocity v = d_t r at fixed labels, (k2a)."""
        return self.r.diff(self._require_time())

    @cached_property
    def velocity_contravariant(self) -> sp.Matrix:
        """v^i with v = v^i d_i r, (k2b)."""
        return self.contravariant(self.velocity)

    @cached_property
    def acceleration(self) -> sp.Matrix:
        """Contravariant acceleration d_t v^i + v^j nabla_j v^i, (acceleration)."""
        t = self._require_time()
        v = self.velocity_contravariant
        grad_v = self.covariant_derivative_vector(v)
        return v.diff(t) + grad_v * v


def _require_nonsingular(jac: sp.Expr, labels: Sequence[sp.Symbol]) -> None:
    """Raise :class:`SingularMapError` when det(d r / d xi) vanishes identically."""
    if sp.expand(jac) == 0:
        raise SingularMapError(
            f"the Jacobian det(dr/dxi) of the map vanishes identically in {tuple(labels)}: "
            "a Lagrangian map must be locally invertible"
        )
    if jac.is_number:
        return
    jets = jet_symbols([jac])
    j = jac.xreplace(jets)
    syms = sorted(j.free_symbols, key=sp.default_sort_key)
    rng = random.Random(7)
    for _ in range(3):
        if abs(complex(j.evalf(30, subs=random_point(syms, rng, -2.0, 2.0)))) > 1e-20:
            return
    raise SingularMapError(
        f"the Jacobian det(dr/dxi) of the map vanishes at random points in {tuple(labels)}: "
        "the map is singular (not locally invertible)"
    )
