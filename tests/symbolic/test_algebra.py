"""natmetric.symbolic.algebra: exact and numeric identity checks, plain determinants."""

import numpy as np
import sympy as sp

from natmetric.symbolic.algebra import (
    adjugate_plain,
    compare,
    det_plain,
    exact_zero,
    jet_symbols,
    numeric_zero,
)

x, y = sp.symbols("x y")
f = sp.Function("f")(x, y)


def test_exact_zero_closes_exp_and_cosh_identities():
    assert exact_zero(sp.exp(x) * sp.exp(-x) - 1)
    assert exact_zero(2 * (sp.cosh(x) - 1) - (sp.exp(x) + sp.exp(-x) - 2))
    assert not exact_zero(sp.exp(x) - 1)


def test_jet_symbols_replace_derivatives_before_functions():
    expr = f.diff(x) * f + f.diff(x, y)
    jets = jet_symbols([expr])
    replaced = expr.xreplace(jets)
    assert not replaced.atoms(sp.Derivative)
    assert len(replaced.free_symbols) == 3


def test_numeric_check_detects_a_tiny_relative_change():
    e = sp.sin(f.diff(x)) * sp.exp(f) + f.diff(y, 2)
    assert numeric_zero([e], [e]).equal
    assert not numeric_zero([e], [e * (1 + sp.Rational(1, 10**20))]).equal


def test_compare_reports_its_method():
    v = compare(sp.Matrix([x + y, x * y]), sp.Matrix([y + x, y * x]))
    assert v.equal and v.method.startswith("symbolic")
    v = compare(sp.sin(f) ** 2 + sp.cos(f) ** 2, 1, method="numeric")
    assert v.equal and v.method.startswith("numeric")
    assert not compare([x], [x, y]).equal  # shape mismatch


def test_det_and_adjugate_plain_match_numpy():
    rng = np.random.default_rng(1)
    for n in (1, 2, 3, 4, 5):
        m = rng.normal(size=(n, n))
        sm = sp.Matrix(m)
        assert abs(float(det_plain(sm)) - np.linalg.det(m)) < 1e-10
        adj = np.array(adjugate_plain(sm), dtype=float)
        assert np.allclose(adj @ m, np.linalg.det(m) * np.eye(n))
